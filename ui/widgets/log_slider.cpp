#include "widgets/log_slider.h"

#include <algorithm>
#include <cmath>

namespace piezo::ui {

LogSlider::LogSlider(QWidget* parent) : QSlider(Qt::Horizontal, parent) {
    setRange(0, kSteps);
    setValue(kSteps / 2);
    setPageStep(kSteps / 20);
    setSingleStep(kSteps / 200);
    connect(this, &QSlider::valueChanged, this, [this](int p) {
        if (!signalsBlocked())
            Q_EMIT valueMoved(valueAt(p));
    });
    connect(this, &QSlider::sliderReleased, this, [this] { setCenter(valueAt(value())); });
}

void LogSlider::setCenter(double v) {
    center_ = v > 0 && std::isfinite(v) ? v : floor_;
    const bool blocked = blockSignals(true);
    setValue(kSteps / 2);
    blockSignals(blocked);
    setToolTip(tr("%1 … %2 (released: centred on the value)")
                   .arg(center_ / 10, 0, 'g', 3)
                   .arg(center_ * 10, 0, 'g', 3));
}

double LogSlider::valueAt(int position) const {
    return center_ * std::pow(10.0, (position - kSteps / 2) / double(kSteps / 2));
}

int LogSlider::positionOf(double v) const {
    if (!(v > 0))
        return 0;
    const double p = kSteps / 2 + std::log10(v / center_) * (kSteps / 2);
    return std::clamp(static_cast<int>(std::lround(p)), 0, kSteps);
}

}  // namespace piezo::ui
