#include "pages/tuning/model_box.h"

#include "experiment/procedures.h"
#include "ident/table_io.h"
#include "protocol/contract.h"
#include "widgets/page_parts.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

namespace piezo::ui {

ModelBox::ModelBox(QWidget* parent) : QGroupBox(tr("Model (DAC codes → sensor counts)"), parent) {
    auto* mf = new QFormLayout(this);
    mf->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    label_ = new QLabel;
    label_->setObjectName(QStringLiteral("tuningModelLabel"));
    label_->setWordWrap(true);
    label_->setTextFormat(Qt::RichText);
    label_->setMinimumWidth(10);
    mf->addRow(label_);
    edit_ = new QLineEdit;
    edit_->setObjectName(QStringLiteral("tuningModelEdit"));
    edit_->setToolTip(
        tr("NUM/DEN[:DELAY], coefficients highest power of s first, e.g. "
           "-0.024,5.7117e-4/1,0.0277,4.3183e-4 (Enter uses it)"));
    edit_->setAccessibleName(tr("Model as NUM/DEN"));
    mf->addRow(tr("G(&s)"), edit_);
    auto* modelButtons = new QHBoxLayout;
    auto* activeButton = pushButton(tr("Active model"), {},
                                    tr("The channel's model chosen on the identification page"));
    auto* paperButton = pushButton(tr("Eq. (1)"), {}, tr("The paper's identified model, eq. (1)"));
    modelButtons->addWidget(activeButton);
    modelButtons->addWidget(paperButton);
    mf->addRow(modelButtons);
    ts_ = new QDoubleSpinBox;
    ts_->setDecimals(4);
    ts_->setRange(0.0001, 1);
    ts_->setValue(0.01);
    ts_->setSuffix(tr(" s"));
    ts_->setToolTip(
        tr("The sample time the prediction's discrete PID runs at (the paper's "
           "10 ms; the virtual PC/104's servo runs at 1 ms, which changes the "
           "figures of eq. (1)'s slow loop by less than 1%)"));
    mf->addRow(tr("Sample &time"), ts_);
    restVolts_ = new QDoubleSpinBox;
    restVolts_->setObjectName(QStringLiteral("restOutput"));
    restVolts_->setRange(0, protocol::kVoltMax);
    restVolts_->setDecimals(1);
    restVolts_->setValue(30);
    restVolts_->setSuffix(tr(" V"));
    restVolts_->setToolTip(
        tr("The output before the step: with 0-150 V it sets how far the PID "
           "can push up and down (the device's output limits)"));
    mf->addRow(tr("Rest &output"), restVolts_);
    throughInverse_ = new QCheckBox(tr("Run through the PI inverse"));
    throughInverse_->setObjectName(QStringLiteral("runThroughInverse"));
    throughInverse_->setToolTip(
        tr("Apply and the closed-loop step with the controller's hysteresis inverse on (the PI "
           "model of the session's last up-down sweep; Apply switches it on or off with the "
           "design); the model should then come from a step test through it"));
    mf->addRow(throughInverse_);
    stepNm_ = new QDoubleSpinBox;
    stepNm_->setRange(-1e5, 1e5);
    stepNm_->setDecimals(0);
    stepNm_->setValue(experiment::ClosedLoopParams{}.stepNm);
    stepNm_->setSuffix(tr(" nm"));
    stepNm_->setToolTip(tr("The setpoint step predicted and run by \"Run closed-loop step\""));
    mf->addRow(tr("Ste&p"), stepNm_);

    connect(edit_, &QLineEdit::returnPressed, this, [this] {
        std::string why;
        const auto g = ident::parseTransferFunction(edit_->text().toStdString(), &why);
        if (!g)
            return Q_EMIT modelRefused(tr("model: %1").arg(QString::fromStdString(why)));
        if (g->zeros() >= g->poles())
            return Q_EMIT modelRefused(tr("model: it must have fewer zeros than poles"));
        Q_EMIT modelTyped(*g);
    });
    connect(activeButton, &QPushButton::clicked, this, &ModelBox::activeModelRequested);
    connect(paperButton, &QPushButton::clicked, this, &ModelBox::paperModelRequested);
    for (QDoubleSpinBox* s : {ts_, restVolts_, stepNm_})
        connect(s, &QDoubleSpinBox::valueChanged, this, &ModelBox::conditionsChanged);
}

void ModelBox::showModel(const ident::TransferFunction& g, const QString& label) {
    edit_->setText(QString::fromStdString(ident::modelArgument(g)));
    label_->setText(tr("<b>%1</b>: %2<br>DC gain %3 counts/code")
                        .arg(label.toHtmlEscaped(), QString::fromStdString(g.toHtml(4)))
                        .arg(g.dcGain(), 0, 'g', 4));
}

double ModelBox::sampleTime() const {
    return ts_->value();
}

double ModelBox::restVolts() const {
    return restVolts_->value();
}

double ModelBox::stepNm() const {
    return stepNm_->value();
}

control::PredictionOptions ModelBox::predictionConditions() const {
    control::PredictionOptions o;
    o.ts = sampleTime();
    o.amplitude = stepNm() / experiment::ClosedLoopParams{}.nominalNmPerCount;
    const double u0 = protocol::voltsToCode(restVolts());
    o.limits = {-u0, double(protocol::kDacMax) - u0, 0.0};
    return o;
}

void ModelBox::setTuningConditions(control::TuningOptions* o) const {
    o->ts = sampleTime();
    o->restOutput = protocol::voltsToCode(restVolts());
    o->step = stepNm() / experiment::ClosedLoopParams{}.nominalNmPerCount;
    o->uMin = 0;
    o->uMax = protocol::kDacMax;
}

bool ModelBox::throughInverse() const {
    return throughInverse_->isChecked();
}

void ModelBox::setRestVolts(double volts) {
    restVolts_->setValue(volts);
}

}  // namespace piezo::ui
