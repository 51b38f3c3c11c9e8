#include "plant/stick_slip.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace piezo::plant {

std::string validateStickSlipParams(const StickSlipParams& p) {
    if (!std::isfinite(p.stepNm) || p.stepNm <= 0)
        return "the step at the reference amplitude must be > 0 nm";
    if (!std::isfinite(p.thresholdVolts) || p.thresholdVolts < 0)
        return "the stick threshold must be >= 0 V";
    if (!std::isfinite(p.referenceVolts) || p.referenceVolts <= p.thresholdVolts)
        return "the reference amplitude must lie above the stick threshold";
    if (!std::isfinite(p.backwardRatio) || p.backwardRatio <= 0 || p.backwardRatio > 2)
        return "the backward/forward step ratio must lie in (0, 2]";
    if (!std::isfinite(p.relativeSpread) || p.relativeSpread < 0 || p.relativeSpread > 0.5)
        return "the relative step spread must lie in 0..0.5";
    if (!std::isfinite(p.travelNm) || p.travelNm <= 0)
        return "the travel must be > 0 nm";
    if (!std::isfinite(p.endStopZoneNm) || p.endStopZoneNm < 0 || p.endStopZoneNm > p.travelNm / 2)
        return "the end-stop load zone must lie in 0..travel/2";
    if (!std::isfinite(p.startNm) || std::abs(p.startNm) > p.travelNm / 2)
        return "the start position must lie between the end stops";
    return {};
}

StickSlipAxis::StickSlipAxis(const StickSlipParams& params, std::uint64_t seed)
    : params_(params), noise_(seed), position_(params.startNm) {
    if (const std::string why = validateStickSlipParams(params_); !why.empty())
        throw std::invalid_argument("stick-slip positioner: " + why);
}

double StickSlipAxis::meanStepNm(int direction, double volts) const {
    if (!(volts > params_.thresholdVolts))
        return 0.0;
    const double forward = params_.stepNm * (volts - params_.thresholdVolts) /
                           (params_.referenceVolts - params_.thresholdVolts);
    return direction >= 0 ? forward : forward * params_.backwardRatio;
}

double StickSlipAxis::step(int direction, double volts) {
    const double mean = meanStepNm(direction, volts);
    if (mean <= 0.0)
        return 0.0;
    // A few per cent from step to step (friction, surface, the slip's timing).
    double length = std::max(0.0, mean * (1.0 + params_.relativeSpread * noise_.next()));
    // The end stop's load: the step shrinks with the distance left, to nothing at the stop.
    const double left = direction >= 0 ? upperStopNm() - position_ : position_ - lowerStopNm();
    if (params_.endStopZoneNm > 0 && left < params_.endStopZoneNm)
        length *= std::max(0.0, left) / params_.endStopZoneNm;
    length = std::min(length, std::max(0.0, left));
    const double before = position_;
    position_ =
        std::clamp(position_ + (direction >= 0 ? length : -length), lowerStopNm(), upperStopNm());
    return position_ - before;
}

}  // namespace piezo::plant
