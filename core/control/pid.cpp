#include "control/pid.h"

#include <algorithm>
#include <cmath>

namespace piezo::control {

namespace {
bool finite(double x) {
    return std::isfinite(x);
}
}  // namespace

std::string validatePidGains(const PidGains& g) {
    const struct {
        const char* name;
        double value;
    } gains[] = {{"kp", g.kp}, {"ki", g.ki}, {"kd", g.kd}};
    for (const auto& [name, value] : gains) {
        if (!finite(value))
            return std::string(name) + " is not a finite number";
        if (value < 0)
            return std::string(name) + " = " + std::to_string(value) +
                   " is negative (gains must be >= 0 for a direct-acting plant)";
    }
    if (!finite(g.n) || g.n <= 0)
        return "n (derivative filter) must be a finite number > 0 rad/s";
    if (!finite(g.b) || !finite(g.c))
        return "setpoint weights b and c must be finite";
    if (!finite(g.tt) || g.tt < 0)
        return "tt (tracking time) must be >= 0 s";
    return {};
}

std::string validatePidLimits(const PidLimits& l) {
    if (std::isnan(l.uMin) || std::isnan(l.uMax) || !(l.uMin < l.uMax))
        return "output limits need uMin < uMax";
    if (!finite(l.slewPerSecond) || l.slewPerSecond < 0)
        return "slew limit must be a finite number >= 0 (0 = none)";
    return {};
}

Pid::Pid(const PidGains& g, const PidLimits& l, double ts, AntiWindup aw)
    : gains_(g), limits_(l), ts_(ts), antiWindup_(aw) {
    updateCoefficients();
    u_ = clampOutput(0.0);
}

void Pid::updateCoefficients() {
    if (!(ts_ > 0) || !finite(ts_)) {
        filterPole_ = 0;
        trackingGain_ = 0;
        return;
    }
    filterPole_ = std::exp(-gains_.n * ts_);
    double tt = gains_.tt;
    if (tt <= 0) {
        // Astrom and Hagglund's rule: Tt = sqrt(Ti Td), Ti for a PI; a pure integrator
        // is reset within one sample.
        if (gains_.ki <= 0)
            tt = 0;
        else if (gains_.kd > 0)
            tt = std::sqrt(gains_.kd / gains_.ki);
        else if (gains_.kp > 0)
            tt = gains_.kp / gains_.ki;
        else
            tt = ts_;
    }
    trackingGain_ = tt > 0 ? std::min(1.0, ts_ / tt) : 0.0;
}

double Pid::clampOutput(double v) const {
    return std::clamp(v, limits_.uMin, limits_.uMax);
}

double Pid::update(double setpoint, double measurement, double feedforward) {
    if (!finite(setpoint) || !finite(measurement) || !finite(feedforward) || !(ts_ > 0))
        return u_;

    const double eP = gains_.b * setpoint - measurement;
    const double eI = setpoint - measurement;
    const double eD = gains_.c * setpoint - measurement;

    if (!haveHistory_) {
        // No derivative kick on the first sample.
        lastDerivativeInput_ = eD;
        derivative_ = 0;
    } else if (pendingTransfer_) {
        lastDerivativeInput_ = gains_.c * setpoint - lastMeasurement_;
    }
    derivative_ =
        filterPole_ * derivative_ + (1.0 - filterPole_) * (eD - lastDerivativeInput_) / ts_;
    lastDerivativeInput_ = eD;

    const double pd = gains_.kp * eP + gains_.kd * derivative_;
    if (pendingTransfer_) {
        integral_ = u_ - feedforward - pd;
        pendingTransfer_ = false;
    }
    const double v = pd + integral_ + feedforward;

    double u = clampOutput(v);
    if (limits_.slewPerSecond > 0) {
        const double step = limits_.slewPerSecond * ts_;
        u = clampOutput(std::clamp(u, u_ - step, u_ + step));
    }
    saturated_ = (u != v);

    const double integrate = gains_.ki * ts_ * eI;
    switch (antiWindup_) {
        case AntiWindup::None:
            integral_ += integrate;
            break;
        case AntiWindup::Clamping:
            // Conditional integration: stop only when integrating would push further
            // into the limit, so the integrator still unwinds as soon as it can.
            if (!(saturated_ && (v - u) * integrate > 0))
                integral_ += integrate;
            break;
        case AntiWindup::BackCalculation:
            integral_ += integrate + trackingGain_ * (u - v);
            break;
    }

    lastSetpoint_ = setpoint;
    lastMeasurement_ = measurement;
    haveHistory_ = true;
    u_ = u;
    return u;
}

void Pid::setGains(const PidGains& g) {
    if (haveHistory_ && !pendingTransfer_) {
        // Move the integrator by the change of the P and D terms at the last inputs, so
        // the next output continues from the present one.
        const double oldPd =
            gains_.kp * (gains_.b * lastSetpoint_ - lastMeasurement_) + gains_.kd * derivative_;
        const double newPd = g.kp * (g.b * lastSetpoint_ - lastMeasurement_) + g.kd * derivative_;
        integral_ += oldPd - newPd;
        lastDerivativeInput_ += (g.c - gains_.c) * lastSetpoint_;
    }
    gains_ = g;
    updateCoefficients();
}

void Pid::setLimits(const PidLimits& l) {
    limits_ = l;
}

void Pid::reset(double currentOutput, double measurement) {
    u_ = finite(currentOutput) ? currentOutput : clampOutput(0.0);
    lastMeasurement_ = measurement;
    derivative_ = 0;
    integral_ = 0;
    saturated_ = false;
    haveHistory_ = finite(measurement);
    pendingTransfer_ = true;
}

void Pid::initialize(double setpoint, double measurement, double output) {
    u_ = output;
    integral_ = output - gains_.kp * (gains_.b * setpoint - measurement);
    derivative_ = 0;
    lastDerivativeInput_ = gains_.c * setpoint - measurement;
    lastSetpoint_ = setpoint;
    lastMeasurement_ = measurement;
    saturated_ = false;
    pendingTransfer_ = false;
    haveHistory_ = finite(setpoint) && finite(measurement) && finite(output);
    if (!haveHistory_)
        reset(output, measurement);
}

bool samePidGains(const PidGains& a, const PidGains& b) {
    // SERV:PID? and SERV:PID:WEIG? answer 6 decimals (docs/protocol.md): a gain sent with
    // all its digits reads back rounded to them, and that is the same gain.
    const auto answered = [](double x, double y) {
        return std::abs(x - y) <= 0.5e-6 * (1 + 1e-9) + 1e-9 * std::max(std::abs(x), std::abs(y));
    };
    return answered(a.kp, b.kp) && answered(a.ki, b.ki) && answered(a.kd, b.kd) &&
           answered(a.n, b.n) && answered(a.b, b.b) && answered(a.c, b.c);
}

}  // namespace piezo::control
