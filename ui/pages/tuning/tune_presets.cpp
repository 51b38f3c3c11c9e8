#include "pages/tuning/tune_presets.h"

#include "data/background.h"
#include "widgets/page_parts.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>

namespace piezo::ui {

TunePresets::TunePresets(QWidget* parent) : QGroupBox(tr("Automatic tuning"), parent) {
    auto* pf = new QFormLayout(this);
    method_ = new QComboBox;
    method_->setObjectName(QStringLiteral("tuningMethod"));
    method_->addItem(tr("The paper's gains"), QStringLiteral("paper"));
    method_->addItem(tr("Phase margin (pm)"), QStringLiteral("pm"));
    method_->addItem(tr("Least ITAE (itae)"), QStringLiteral("itae"));
    method_->addItem(tr("SIMC PI (simc)"), QStringLiteral("simc"));
    method_->addItem(tr("Two degrees of freedom (2dof)"), QStringLiteral("2dof"));
    method_->setCurrentIndex(2);
    pf->addRow(tr("&Method"), method_);
    auto spin = [](double lo, double hi, double v, const QString& suffix, const QString& tip) {
        auto* s = new QDoubleSpinBox;
        s->setRange(lo, hi);
        s->setDecimals(2);
        s->setValue(v);
        s->setSuffix(suffix);
        s->setToolTip(tip);
        s->setMinimumWidth(10);
        return s;
    };
    const control::TuningOptions defaults;
    pm_ = spin(10, 89, defaults.phaseMarginDeg, tr(" °"), tr("pm: the phase margin to meet"));
    maxOvershoot_ = spin(0, 100, defaults.maxOvershootPercent, tr(" %"),
                         tr("itae, 2dof: the largest overshoot allowed"));
    maxMs_ = spin(1.0, 10, 1.0, QString(),
                  tr("pm, itae, 2dof: the largest sensitivity peak allowed (1.0 = the method's "
                     "own default: 1.8 for pm, 1.6 for itae and 2dof)"));
    maxMs_->setSpecialValueText(tr("auto"));
    maxUndershoot_ = spin(0, 100, defaults.maxUndershootPercent, tr(" %"),
                          tr("itae, 2dof: the largest inverse response (the RHP zero's dip) "
                             "allowed"));
    auto* constraints = new QGridLayout;
    constraints->addWidget(new QLabel(tr("PM ≥")), 0, 0);
    constraints->addWidget(pm_, 0, 1);
    constraints->addWidget(new QLabel(tr("OS ≤")), 0, 2);
    constraints->addWidget(maxOvershoot_, 0, 3);
    constraints->addWidget(new QLabel(tr("Ms ≤")), 1, 0);
    constraints->addWidget(maxMs_, 1, 1);
    constraints->addWidget(new QLabel(tr("US ≤")), 1, 2);
    constraints->addWidget(maxUndershoot_, 1, 3);
    pf->addRow(constraints);
    tune_ = pushButton(tr("&Tune"), QStringLiteral("tuneButton"),
                       tr("Fill the gains with the method's design for the model (Ctrl+T)"),
                       QKeySequence(Qt::CTRL | Qt::Key_T));
    pf->addRow(tune_);
}

bool TunePresets::method(control::TuningMethod* method) const {
    return control::parseTuningMethod(method_->currentData().toString().toStdString(), method);
}

QString TunePresets::methodTitle() const {
    return method_->currentText();
}

control::TuningOptions TunePresets::options() const {
    control::TuningOptions o;
    o.phaseMarginDeg = pm_->value();
    o.maxOvershootPercent = maxOvershoot_->value();
    o.maxUndershootPercent = maxUndershoot_->value();
    if (maxMs_->value() > 1.0)
        o.maxMs = maxMs_->value();
    return o;
}

bool TunePresets::start(const ident::TransferFunction& g, const control::TuningOptions& options) {
    control::TuningMethod m;
    if (running_ || !method(&m))
        return false;
    setRunning(true);
    data::runInBackground(
        this, [g, m, options] { return control::tunePid(g, m, options); },
        [this](control::TuningResult r) {
            setRunning(false);
            Q_EMIT finished(r);
        },
        [this](const QString& why) {
            setRunning(false);
            Q_EMIT failed(why);
        });
    return true;
}

void TunePresets::setRunning(bool running) {
    running_ = running;
    tune_->setEnabled(!running);
}

}  // namespace piezo::ui
