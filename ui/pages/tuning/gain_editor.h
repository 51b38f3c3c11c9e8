#pragma once
// The gains of the PID being tuned: Kp, Ki, Kd and N each as a spin box with a logarithmic
// slider around its value, and, behind "Advanced", the setpoint weights b and c and the
// anti-windup the prediction uses. It holds the fields, says when they change, and marks
// them as edited when the page says the device runs something else.
#include "control/pid.h"

#include <QGroupBox>

class QComboBox;
class QDoubleSpinBox;

namespace piezo::ui {

class LogSlider;

class GainEditor : public QGroupBox {
    Q_OBJECT
public:
    enum Gain { Kp, Ki, Kd, N, GainCount };
    explicit GainEditor(QWidget* parent = nullptr);

    /// kp, ki, kd, n, b, c as the fields hold them.
    control::PidGains gains() const;
    /// Fills the fields without edited().
    void setGains(const control::PidGains& g);
    control::AntiWindup antiWindup() const;
    /// Tints the fields as edited (the device runs other gains).
    void markEdited(bool edited);

    QDoubleSpinBox* spin(Gain g) const { return spins_[g]; }
    LogSlider* slider(Gain g) const { return sliders_[g]; }
    QDoubleSpinBox* bSpin() const { return b_; }
    QDoubleSpinBox* cSpin() const { return c_; }

Q_SIGNALS:
    /// A field changed (typed, slid or chosen).
    void edited();

private:
    QDoubleSpinBox* spins_[GainCount] = {};
    LogSlider* sliders_[GainCount] = {};
    QDoubleSpinBox* b_ = nullptr;
    QDoubleSpinBox* c_ = nullptr;
    QComboBox* antiWindup_ = nullptr;
};

}  // namespace piezo::ui
