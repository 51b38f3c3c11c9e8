#include "pages/tuning/device_bar.h"

#include "widgets/page_parts.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace piezo::ui {

DeviceBar::DeviceBar(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    auto* bar = new QWidget;
    auto* dl = new QHBoxLayout(bar);
    dl->setContentsMargins(0, 0, 0, 2);
    baseline_ = new QComboBox;
    baseline_->setObjectName(QStringLiteral("baselineCombo"));
    baseline_->addItem(tr("Baseline: the paper's gains"), int(Baseline::Paper));
    baseline_->addItem(tr("Baseline: the applied gains"), int(Baseline::Applied));
    baseline_->setToolTip(tr("What the prediction is compared with"));
    apply_ = pushButton(tr("&Apply to device"), QStringLiteral("applyGains"),
                        tr("Send the gains to the channel's servo, bumpless (Ctrl+Shift+A)"),
                        QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
    revert_ = pushButton(tr("Re&vert"), {}, tr("Back to the gains the device runs"));
    run_ = pushButton(tr("&Run closed-loop step"), QStringLiteral("runClosedLoop"),
                      tr("The closed-loop test with these gains; the measured response is drawn "
                         "over the prediction (Ctrl+R)"),
                      QKeySequence(Qt::CTRL | Qt::Key_R));
    dl->addWidget(baseline_);
    dl->addWidget(apply_);
    dl->addWidget(revert_);
    dl->addWidget(run_);
    standing_ = new QLabel;
    standing_->setWordWrap(true);
    layout->addWidget(bar);
    layout->addWidget(standing_);
}

DeviceBar::Baseline DeviceBar::baseline() const {
    return static_cast<Baseline>(baseline_->currentData().toInt());
}

void DeviceBar::showStanding(const Standing& s) {
    const QString red = QStringLiteral("<span style='color:%1'>%2</span>")
                            .arg(errorColor(standing_), QStringLiteral("%1"));
    if (!s.predicted)
        standing_->setText(red.arg(tr("No prediction: %1").arg(s.predictionError.toHtmlEscaped())));
    else if (!s.stable)
        standing_->setText(red.arg(tr("<b>Unstable loop</b>: these gains cannot be applied")));
    else if (!s.known)
        standing_->setText(tr("The device's gains are not known yet (not connected)"));
    else if (s.gainsEdited)
        standing_->setText(tr("<b>Edited</b>: not applied yet (highlighted)"));
    else if (s.pathEdited && !s.withPath)
        standing_->setText(
            tr("The device runs these gains with a reference path: Apply "
               "runs them without it"));
    else if (s.pathEdited)
        standing_->setText(
            tr("The device runs these gains without this reference path: "
               "Apply sends it (highlighted)"));
    else if (s.withPath)
        standing_->setText(tr("The device runs these gains and this reference path"));
    else
        standing_->setText(tr("The device runs these gains"));
}

}  // namespace piezo::ui
