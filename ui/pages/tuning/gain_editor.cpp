#include "pages/tuning/gain_editor.h"

#include "widgets/log_slider.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QToolButton>

#include <utility>

namespace piezo::ui {

GainEditor::GainEditor(QWidget* parent) : QGroupBox(tr("Gains (codes per count, s)"), parent) {
    auto* gg = new QGridLayout(this);
    const char* names[GainCount] = {QT_TR_NOOP("K&p"), QT_TR_NOOP("K&i"), QT_TR_NOOP("K&d"),
                                    QT_TR_NOOP("&N")};
    const char* tips[GainCount] = {
        QT_TR_NOOP("Proportional gain, codes per count"),
        QT_TR_NOOP("Integral gain, codes per count and second"),
        QT_TR_NOOP("Derivative gain, codes s per count"),
        QT_TR_NOOP("Derivative filter corner, rad/s: D(s) = Kd s / (1 + s/N)")};
    for (int i = 0; i < GainCount; ++i) {
        auto* label = new QLabel(tr(names[i]));
        auto* spin = new QDoubleSpinBox;
        spin->setObjectName(QStringLiteral("gain_%1").arg(i));
        spin->setDecimals(6);
        spin->setRange(i == N ? 1e-4 : 0.0, 1e6);
        spin->setKeyboardTracking(false);
        spin->setToolTip(tr(tips[i]));
        spin->setAccessibleName(tr(tips[i]));
        label->setBuddy(spin);
        auto* slider = new LogSlider;
        slider->setObjectName(QStringLiteral("slider_%1").arg(i));
        slider->setAccessibleName(tr("%1, logarithmic").arg(tr(tips[i])));
        slider->setFloor(i == Ki ? 1e-5 : 1e-3);
        spins_[i] = spin;
        sliders_[i] = slider;
        gg->addWidget(label, i, 0);
        gg->addWidget(spin, i, 1);
        gg->addWidget(slider, i, 2);
        connect(slider, &LogSlider::valueMoved, this, [this, spin](double v) {
            const bool blocked = spin->blockSignals(true);
            spin->setValue(v);
            spin->blockSignals(blocked);
            Q_EMIT edited();
        });
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, slider](double v) {
            slider->setCenter(v);
            Q_EMIT edited();
        });
    }
    gg->setColumnStretch(2, 1);
    // Advanced: setpoint weights and anti-windup.
    auto* advancedToggle = new QToolButton;
    advancedToggle->setText(tr("Advanced"));
    advancedToggle->setCheckable(true);
    advancedToggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    advancedToggle->setArrowType(Qt::RightArrow);
    advancedToggle->setAutoRaise(true);
    gg->addWidget(advancedToggle, GainCount, 0, 1, 3);
    auto* advanced = new QWidget;
    auto* af = new QFormLayout(advanced);
    af->setContentsMargins(12, 0, 0, 0);
    b_ = new QDoubleSpinBox;
    c_ = new QDoubleSpinBox;
    for (QDoubleSpinBox* w : {b_, c_}) {
        w->setRange(0, 1);
        w->setDecimals(2);
        w->setSingleStep(0.1);
        w->setKeyboardTracking(false);
        connect(w, &QDoubleSpinBox::valueChanged, this, &GainEditor::edited);
    }
    b_->setToolTip(tr("Setpoint weight of P: kp (b r - y); 1 = the error"));
    c_->setToolTip(
        tr("Setpoint weight of D: 1 = the error (the paper's C(s)), 0 = the "
           "derivative of the measurement only (no kick on a setpoint step)"));
    af->addRow(tr("&b (P weight)"), b_);
    af->addRow(tr("&c (D weight)"), c_);
    antiWindup_ = new QComboBox;
    antiWindup_->addItem(tr("back-calculation (the device's)"),
                         int(control::AntiWindup::BackCalculation));
    antiWindup_->addItem(tr("clamping (prediction only)"), int(control::AntiWindup::Clamping));
    antiWindup_->addItem(tr("none (prediction only)"), int(control::AntiWindup::None));
    antiWindup_->setToolTip(
        tr("The device's servo integrates with back-calculation; the other "
           "choices show what it buys"));
    connect(antiWindup_, &QComboBox::currentIndexChanged, this, &GainEditor::edited);
    af->addRow(tr("Anti-&windup"), antiWindup_);
    advanced->setVisible(false);
    gg->addWidget(advanced, GainCount + 1, 0, 1, 3);
    connect(advancedToggle, &QToolButton::toggled, this, [advanced, advancedToggle](bool on) {
        advanced->setVisible(on);
        advancedToggle->setArrowType(on ? Qt::DownArrow : Qt::RightArrow);
    });
}

control::PidGains GainEditor::gains() const {
    control::PidGains g;
    g.kp = spins_[Kp]->value();
    g.ki = spins_[Ki]->value();
    g.kd = spins_[Kd]->value();
    g.n = spins_[N]->value();
    g.b = b_->value();
    g.c = c_->value();
    return g;
}

void GainEditor::setGains(const control::PidGains& g) {
    const double v[GainCount] = {g.kp, g.ki, g.kd, g.n};
    for (int i = 0; i < GainCount; ++i) {
        const bool blocked = spins_[i]->blockSignals(true);
        spins_[i]->setValue(v[i]);
        spins_[i]->blockSignals(blocked);
        sliders_[i]->setCenter(v[i]);
    }
    for (auto [spin, value] : {std::pair{b_, g.b}, std::pair{c_, g.c}}) {
        const bool blocked = spin->blockSignals(true);
        spin->setValue(value);
        spin->blockSignals(blocked);
    }
}

control::AntiWindup GainEditor::antiWindup() const {
    return static_cast<control::AntiWindup>(antiWindup_->currentData().toInt());
}

void GainEditor::markEdited(bool edited) {
    for (QDoubleSpinBox* s : {spins_[Kp], spins_[Ki], spins_[Kd], spins_[N], b_, c_})
        s->setStyleSheet(
            edited ? QStringLiteral("QDoubleSpinBox { background: #fff4d6; color: #222; }")
                   : QString());
}

}  // namespace piezo::ui
