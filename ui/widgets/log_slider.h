#pragma once
// A slider over a decade either side of a centre value on a logarithmic scale, for a
// gain beside its spin box: dragging moves the value through [centre/10, centre*10];
// releasing re-centres on the value reached, so the next drag again spans two decades
// around it (after MATLAB's PID Tuner).
#include <QSlider>

namespace piezo::ui {

class LogSlider : public QSlider {
    Q_OBJECT
public:
    explicit LogSlider(QWidget* parent = nullptr);
    /// Centres the slider on `value` (> 0; 0 or less centres on `floor`).
    void setCenter(double value);
    /// The value at the slider's position.
    double valueAt(int position) const;
    /// The position that shows `value` (clamped to the slider's decade).
    int positionOf(double value) const;
    void setFloor(double floor) { floor_ = floor; }

Q_SIGNALS:
    /// The operator moved the slider to this value.
    void valueMoved(double value);

private:
    static constexpr int kSteps = 1000;  // two decades
    double center_ = 1.0;
    double floor_ = 1e-6;
};

}  // namespace piezo::ui
