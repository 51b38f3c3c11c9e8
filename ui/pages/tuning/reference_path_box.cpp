#include "pages/tuning/reference_path_box.h"

#include "widgets/page_parts.h"

#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace piezo::ui {

ReferencePathBox::ReferencePathBox(QWidget* parent)
    : QGroupBox(tr("Reference path (2dof)"), parent) {
    auto* refLayout = new QVBoxLayout(this);
    summary_ = new QLabel;
    summary_->setObjectName(QStringLiteral("referenceSummary"));
    summary_->setWordWrap(true);
    summary_->setMinimumWidth(10);
    refLayout->addWidget(summary_);
    fields_ = new QWidget;
    auto* rf = new QFormLayout(fields_);
    rf->setContentsMargins(0, 0, 0, 0);
    rf->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    auto readOnly = [](const char* name, const QString& tip) {
        auto* e = new QLineEdit;
        e->setObjectName(QString::fromLatin1(name));
        e->setReadOnly(true);
        e->setToolTip(tip);
        e->setAccessibleName(tip);
        e->setMinimumWidth(10);
        return e;
    };
    setpoint_ = readOnly("referenceSetpoint",
                         tr("Setpoint filter Fr(s) = G(s)/K: the PID's setpoint follows the "
                            "model's own response"));
    feedforward_ =
        readOnly("referenceFeedforward",
                 tr("Feedforward Fu(s) = 1/K, DAC codes per count, added to the PID's output"));
    impulses_ = readOnly("referenceImpulses",
                         tr("Impulse shaper T:A,... (s, amplitude): the setpoint enters in "
                            "these parts"));
    rf->addRow(tr("Fr(s)"), setpoint_);
    rf->addRow(tr("Fu(s)"), feedforward_);
    rf->addRow(tr("Shaper"), impulses_);
    refLayout->addWidget(fields_);
    remove_ = pushButton(tr("Remove path"), QStringLiteral("removeReference"),
                         tr("Predict, apply and run the PID alone"));
    refLayout->addWidget(remove_);
    connect(remove_, &QPushButton::clicked, this, &ReferencePathBox::removeRequested);
    showPath({});
}

void ReferencePathBox::showPath(const control::ReferenceFilter& path) {
    const bool on = !path.empty();
    fields_->setVisible(on);
    remove_->setEnabled(on);
    if (!on) {
        summary_->setText(
            tr("None: the PID alone follows the setpoint (the 2dof method "
               "designs one)."));
        for (QLineEdit* e : {setpoint_, feedforward_, impulses_})
            e->clear();
        return;
    }
    summary_->setText(tr("%n impulse(s) over %1 s, then Fr and Fu; the PID corrects what the "
                         "model misses.",
                         nullptr, static_cast<int>(path.impulses.size()))
                          .arg(control::lastImpulseTime(path), 0, 'f', 1));
    setpoint_->setText(QString::fromStdString(control::referenceFilterText(path.setpoint)));
    feedforward_->setText(QString::fromStdString(control::referenceFilterText(path.feedforward)));
    impulses_->setText(QString::fromStdString(control::shaperImpulsesText(path.impulses)));
    for (QLineEdit* e : {setpoint_, feedforward_, impulses_})
        e->setCursorPosition(0);
}

void ReferencePathBox::markEdited(bool edited) {
    for (QLineEdit* e : {setpoint_, feedforward_, impulses_})
        e->setStyleSheet(edited ? QStringLiteral("QLineEdit { background: #fff4d6; color: #222; }")
                                : QString());
}

}  // namespace piezo::ui
