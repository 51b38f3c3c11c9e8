#include "control/closed_loop.h"

#include <QCoreApplication>
#include <QString>

#include <algorithm>
#include <cmath>
#include <random>

namespace piezo::control {

namespace {
// Saturation in the window's language (lupdate reads this file).
struct SaturationText {
    Q_DECLARE_TR_FUNCTIONS(SaturationText)  // the context lupdate gives it
};
}  // namespace

namespace {
constexpr double kTwoPi = 6.28318530717958647692;
}  // namespace

double Reference::value(double t) const {
    if (t < start)
        return offset;
    const double tau = t - start;
    switch (shape) {
        case ReferenceShape::Step:
            return offset + amplitude;
        case ReferenceShape::Ramp:
            return offset + amplitude * tau;
        case ReferenceShape::Triangle: {
            const double p = std::fmod(tau, period) / period;
            return offset + amplitude * (p < 0.5 ? 2.0 * p : 2.0 - 2.0 * p);
        }
        case ReferenceShape::Sine:
            return offset + amplitude * std::sin(kTwoPi * tau / period);
    }
    return offset;
}

std::string loopResponseCsv(const LoopResponse& r) {
    std::string csv = "t,r,y,u\n";
    for (Eigen::Index k = 0; k < r.t.size(); ++k)
        for (const Eigen::VectorXd* column : {&r.t, &r.r, &r.y, &r.u}) {
            csv += ident::formatNumber((*column)(k), 12);
            csv += column == &r.u ? '\n' : ',';
        }
    return csv;
}

LoopResponse simulateClosedLoop(const ident::TransferFunction& g, const PidGains& gains,
                                const LoopOptions& options, const Feedforward& ff) {
    LinearPlant plant(g, options.ts);
    return simulateClosedLoop(plant, gains, options, ff);
}

LoopResponse simulateClosedLoop(LoopPlant& plant, const PidGains& gains, const LoopOptions& options,
                                const Feedforward& ff) {
    LoopResponse out;
    simulateClosedLoop(plant, gains, options, &out, ff);
    return out;
}

void simulateClosedLoop(const ident::TransferFunction& g, const PidGains& gains,
                        const LoopOptions& options, LoopResponse* out, const Feedforward& ff) {
    LinearPlant plant(g, options.ts);
    simulateClosedLoop(plant, gains, options, out, ff);
}

void simulateClosedLoop(LoopPlant& plant, const PidGains& gains, const LoopOptions& options,
                        LoopResponse* response, const Feedforward& ff) {
    const double ts = options.ts;
    const auto n = static_cast<Eigen::Index>(std::floor(options.duration / ts + 1e-9)) + 1;
    LoopResponse& out = *response;
    out.ts = ts;
    out.clearSaturation();
    out.t.resize(n);
    out.r.resize(n);
    out.y.resize(n);
    out.u.resize(n);
    out.ym.resize(n);

    plant.reset(options.initialInput);
    Pid pid(gains, options.limits, ts, options.antiWindup);
    ReferenceShaper shaper(options.referenceFilter, ts);
    const bool compensated = options.hysteresis.operators() > 0;
    HysteresisFeedforward hysteresis;
    if (compensated)
        hysteresis = HysteresisFeedforward(options.hysteresis, options.initialInput,
                                           options.limits.uMin, options.limits.uMax);
    // At rest the PID's share of the input is what the feedforward does not supply.
    const double rRest = options.reference.value(-LoopOptions::inf);
    const double ffRest = compensated ? hysteresis.inputFor(rRest) : ff ? ff(-ts, rRest) : 0.0;
    pid.initialize(rRest, plant.output(), options.initialInput - ffRest);
    shaper.reset(rRest);

    std::mt19937_64 rng(options.seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    const bool noisy = options.noiseStd > 0;

    for (Eigen::Index k = 0; k < n; ++k) {
        const double t = static_cast<double>(k) * ts;
        double y = plant.output();
        if (options.outputDisturbance != 0.0 && t >= options.outputDisturbanceTime)
            y += options.outputDisturbance;
        const double ym = noisy ? y + options.noiseStd * noise(rng) : y;
        const double r = options.reference.value(t);
        const double u = compensated ? servoUpdate(pid, shaper, hysteresis, r, ym)
                                     : servoUpdate(pid, shaper, r, ym, ff ? ff(t, r) : 0.0);
        if (pid.saturated())
            out.markSaturated(k, u >= options.limits.uMax, u <= options.limits.uMin);
        out.t(k) = t;
        out.r(k) = r;
        out.y(k) = y;
        out.ym(k) = ym;
        out.u(k) = u;
        double uPlant = u;
        if (options.inputDisturbance != 0.0 && t >= options.inputDisturbanceTime)
            uPlant += options.inputDisturbance;
        plant.step(uPlant);
    }
}

StepMetrics stepMetrics(const LoopResponse& resp, double stepTime, double finalValue, double band) {
    StepMetrics m;
    const Eigen::Index n = resp.t.size();
    if (n < 2)
        return m;
    Eigen::Index k0 = 0;
    while (k0 < n && resp.t(k0) < stepTime - 1e-12)
        ++k0;
    if (k0 >= n - 1)
        return m;
    const double y0 = resp.y(k0);
    const double yF = std::isnan(finalValue) ? resp.r(n - 1) : finalValue;
    const double delta = yF - y0;

    m.peakU = resp.u.cwiseAbs().maxCoeff();
    m.timeInSaturation = resp.saturatedSamples * resp.ts;
    m.timeAtUpperLimit = resp.upperSamples * resp.ts;
    m.timeAtLowerLimit = resp.lowerSamples * resp.ts;
    if (resp.firstSaturated >= 0 && resp.firstSaturated < n && resp.lastSaturated < n) {
        m.saturationStart = resp.t(resp.firstSaturated) - resp.t(k0);
        m.saturationEnd = resp.t(resp.lastSaturated) - resp.t(k0);
    }
    const Eigen::Index tail = std::max<Eigen::Index>(1, n / 100);
    m.steadyStateError = (resp.r.tail(tail) - resp.y.tail(tail)).mean();

    for (Eigen::Index k = k0; k + 1 < n; ++k) {
        const double e0 = resp.r(k) - resp.y(k), e1 = resp.r(k + 1) - resp.y(k + 1);
        const double h = resp.t(k + 1) - resp.t(k);
        const double t0 = resp.t(k) - resp.t(k0), t1 = resp.t(k + 1) - resp.t(k0);
        m.iae += 0.5 * h * (std::abs(e0) + std::abs(e1));
        m.ise += 0.5 * h * (e0 * e0 + e1 * e1);
        m.itae += 0.5 * h * (t0 * std::abs(e0) + t1 * std::abs(e1));
    }
    if (delta == 0.0)
        return m;

    auto x = [&](Eigen::Index k) { return (resp.y(k) - y0) / delta; };
    auto crossing = [&](Eigen::Index k, double level) {
        // Linear interpolation between samples k-1 and k for x crossing level upwards.
        const double a = x(k - 1), b = x(k);
        const double th = b != a ? (level - a) / (b - a) : 1.0;
        return resp.t(k - 1) + th * (resp.t(k) - resp.t(k - 1));
    };
    double t10 = StepMetrics::nan;
    for (Eigen::Index k = k0 + 1; k < n; ++k) {
        if (std::isnan(t10) && x(k) >= 0.1)
            t10 = crossing(k, 0.1);
        if (!std::isnan(t10) && x(k) >= 0.9) {
            m.riseTime = crossing(k, 0.9) - t10;
            break;
        }
    }
    double peak = 0, dip = 0;
    for (Eigen::Index k = k0; k < n; ++k) {
        peak = std::max(peak, x(k) - 1.0);
        dip = std::max(dip, -x(k));
    }
    m.overshootPercent = 100.0 * peak;
    m.undershootPercent = 100.0 * dip;

    Eigen::Index last = -1;
    for (Eigen::Index k = n - 1; k >= k0; --k)
        if (std::abs(x(k) - 1.0) > band) {
            last = k;
            break;
        }
    if (last < 0) {
        m.settlingTime = 0.0;
    } else if (last < n - 1) {
        const double a = x(last), b = x(last + 1);
        const double edge = a > 1.0 ? 1.0 + band : 1.0 - band;
        const double th = b != a ? (edge - a) / (b - a) : 0.0;
        m.settlingTime = resp.t(last) + th * (resp.t(last + 1) - resp.t(last)) - resp.t(k0);
    }
    return m;
}

std::string saturationText(const StepMetrics& m) {
    if (!m.saturates())
        return {};
    const bool upper = m.timeAtUpperLimit > 0, lower = m.timeAtLowerLimit > 0;
    const QString where = upper && lower ? SaturationText::tr("saturates at both limits")
                          : upper        ? SaturationText::tr("saturates at the upper limit")
                          : lower        ? SaturationText::tr("saturates at the lower limit")
                                         : SaturationText::tr("saturates in the slew limit");
    auto num = [](double v) { return QString::fromStdString(ident::formatNumber(v, 4)); };
    const QString text =
        std::isfinite(m.saturationStart)
            ? SaturationText::tr("%1 from %2 s to %3 s (%4 s in all)")
                  .arg(where, num(m.saturationStart), num(m.saturationEnd), num(m.timeInSaturation))
            : SaturationText::tr("%1 (%2 s in all)").arg(where, num(m.timeInSaturation));
    return text.toStdString();
}

TrackingError trackingError(const LoopResponse& resp, double from, double to, double range) {
    TrackingError e;
    double sum = 0;
    int count = 0;
    for (Eigen::Index k = 0; k < resp.t.size(); ++k) {
        if (resp.t(k) < from || resp.t(k) > to)
            continue;
        const double d = resp.r(k) - resp.y(k);
        sum += d * d;
        e.maxPercent = std::max(e.maxPercent, std::abs(d));
        ++count;
    }
    if (count == 0 || !(range > 0))
        return {};
    e.rmsPercent = 100.0 * std::sqrt(sum / count) / range;
    e.maxPercent = 100.0 * e.maxPercent / range;
    return e;
}

}  // namespace piezo::control
