#include "control/loop_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace piezo::control {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::complex<double> loopResponse(const ident::TransferFunction& g, const PidGains& c,
                                  double omega) {
    return pidFrequencyResponse(c, omega) * g.frequencyResponse(omega);
}

double logSpaced(const FrequencyRange& r, int i, int n) {
    return r.min * std::pow(r.max / r.min, static_cast<double>(i) / (n - 1));
}

// Bisection in log omega on a sign change of f between a and b.
template <class F>
double bisectLog(F f, double a, double b) {
    double fa = f(a);
    for (int it = 0; it < 60; ++it) {
        const double m = std::sqrt(a * b);
        const double fm = f(m);
        if ((fm < 0) == (fa < 0)) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    return std::sqrt(a * b);
}

double wrapDeg(double deg) {
    double w = std::fmod(deg + 180.0, 360.0);
    if (w <= 0)
        w += 360.0;
    return w - 180.0;
}

}  // namespace

std::complex<double> pidFrequencyResponse(const PidGains& g, double omega) {
    // In real arithmetic: a complex division goes through libgcc's __divdc3, which a
    // search over gains would otherwise spend most of its time in.
    double re = g.kp, im = 0;
    if (g.ki != 0)
        im -= g.ki / omega;  // ki / (j w)
    if (g.kd != 0) {
        // kd j w / (1 + j a), a = w / n: kd w (a + j) / (1 + a^2)
        const double a = omega / g.n;
        const double k = g.kd * omega / (1.0 + a * a);
        re += k * a;
        im += k;
    }
    return {re, im};
}

PidPolynomials pidPolynomials(const PidGains& g) {
    // Over the common denominator s^i (1 + s/n)^d, scaled by n: d = kd != 0, i = ki != 0.
    const bool hasI = g.ki != 0;
    const bool hasD = g.kd != 0;
    const math::Poly filter = hasD ? math::Poly{1.0, g.n} : math::Poly{1.0};  // s + n
    const math::Poly integ = hasI ? math::Poly{1.0, 0.0} : math::Poly{1.0};   // s
    PidPolynomials p;
    p.den = math::poly::multiply(integ, filter);
    auto build = [&](double pWeight, double dWeight) {
        math::Poly num = math::poly::scale(p.den, g.kp * pWeight);
        if (hasI)
            num = math::poly::add(num, math::poly::scale(filter, g.ki));
        if (hasD)
            num = math::poly::add(num, math::poly::scale(math::poly::multiply(integ, {1.0, 0.0}),
                                                         g.kd * g.n * dWeight));
        return num;
    };
    p.numY = build(1.0, 1.0);
    p.numR = build(g.b, g.c);
    return p;
}

FrequencyRange automaticFrequencyRange(const ident::TransferFunction& g, const PidGains& c) {
    std::vector<double> corners;
    for (const auto& p : g.poleValues())
        corners.push_back(std::abs(p));
    for (const auto& z : g.zeroValues())
        corners.push_back(std::abs(z));
    if (c.kp > 0 && c.ki > 0)
        corners.push_back(c.ki / c.kp);
    if (c.kp > 0 && c.kd > 0)
        corners.push_back(c.kp / c.kd);
    if (c.kd > 0)
        corners.push_back(c.n);
    if (g.delay > 0)
        corners.push_back(1.0 / g.delay);
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (double w : corners)
        if (w > 0 && std::isfinite(w)) {
            lo = std::min(lo, w);
            hi = std::max(hi, w);
        }
    if (!(hi > 0))
        return {1e-3, 1e3};
    return {lo / 100.0, hi * 100.0};
}

LoopMargins loopMargins(const ident::TransferFunction& g, const PidGains& c) {
    return LoopMarginsEvaluator(g, automaticFrequencyRange(g, c)).margins(c);
}

LoopMarginsEvaluator::LoopMarginsEvaluator(const ident::TransferFunction& g, FrequencyRange range,
                                           int points)
    : g_(g) {
    const int n = std::max(points, 2);
    w_.resize(static_cast<std::size_t>(n));
    gw_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        w_[static_cast<std::size_t>(i)] = logSpaced(range, i, n);
        gw_[static_cast<std::size_t>(i)] = g.frequencyResponse(w_[static_cast<std::size_t>(i)]);
    }
}

double LoopMarginsEvaluator::sensitivityPeak(const PidGains& c, double* omega) const {
    // Grid peak of |S| (|1 + L| is compared squared: no square root per point), then a
    // golden-section refinement between the grid neighbours on the exact L.
    const std::size_t n = w_.size();
    std::size_t peak = 0;
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        const double d = std::norm(1.0 + pidFrequencyResponse(c, w_[i]) * gw_[i]);
        if (d < smallest) {
            smallest = d;
            peak = i;
        }
    }
    const double msGrid = 1.0 / std::sqrt(smallest);
    auto sens = [&](double om) { return 1.0 / std::abs(1.0 + loopResponse(g_, c, om)); };
    double a = w_[peak == 0 ? 0 : peak - 1], b = w_[std::min(peak + 1, n - 1)];
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
    double f1 = sens(x1), f2 = sens(x2);
    for (int it = 0; it < 80; ++it) {
        if (f1 > f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - phi * (b - a);
            f1 = sens(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + phi * (b - a);
            f2 = sens(x2);
        }
    }
    const double wPeak = 0.5 * (a + b);
    const double msRefined = sens(wPeak);
    if (omega)
        *omega = msRefined >= msGrid ? wPeak : w_[peak];
    return std::max(msGrid, msRefined);
}

LoopMargins LoopMarginsEvaluator::margins(const PidGains& c) const {
    LoopMargins m;
    m.stable = closedLoopStable(g_, c);
    const std::size_t n = w_.size();
    auto logMag = [&](double om) { return std::log(std::abs(loopResponse(g_, c, om))); };
    auto imag = [&](double om) { return loopResponse(g_, c, om).imag(); };

    std::complex<double> l1 = pidFrequencyResponse(c, w_[0]) * gw_[0];
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const std::complex<double> l0 = l1;
        l1 = pidFrequencyResponse(c, w_[i + 1]) * gw_[i + 1];
        const double a0 = std::abs(l0) - 1.0, a1 = std::abs(l1) - 1.0;
        if ((a0 < 0) != (a1 < 0)) {
            const double wc = bisectLog(logMag, w_[i], w_[i + 1]);
            const double pm = wrapDeg(std::arg(loopResponse(g_, c, wc)) * 180.0 / kPi + 180.0);
            if (pm < m.phaseMarginDeg) {
                m.phaseMarginDeg = pm;
                m.crossoverRadS = wc;
            }
        }
        const double i0 = l0.imag(), i1 = l1.imag();
        if ((i0 < 0) != (i1 < 0) && (l0.real() < 0 || l1.real() < 0)) {
            const double w180 = bisectLog(imag, w_[i], w_[i + 1]);
            const std::complex<double> l180 = loopResponse(g_, c, w180);
            if (l180.real() < 0 && std::abs(l180) < 1.0) {
                const double gm = -20.0 * std::log10(std::abs(l180));
                if (gm < m.gainMarginDb) {
                    m.gainMarginDb = gm;
                    m.phaseCrossoverRadS = w180;
                }
            }
        }
    }
    m.ms = sensitivityPeak(c, &m.msRadS);
    return m;
}

std::vector<BodePoint> loopBode(const ident::TransferFunction& g, const PidGains& c, int points,
                                FrequencyRange range) {
    if (!(range.min > 0) || !(range.max > range.min))
        range = automaticFrequencyRange(g, c);
    points = std::max(points, 2);
    std::vector<BodePoint> out(static_cast<std::size_t>(points));
    double unwrapped = 0, previous = 0;
    for (int i = 0; i < points; ++i) {
        const double om = logSpaced(range, i, points);
        const std::complex<double> l = loopResponse(g, c, om);
        const double ph = std::arg(l) * 180.0 / kPi;
        if (i == 0) {
            unwrapped = ph;
        } else {
            double d = ph - previous;
            d -= 360.0 * std::round(d / 360.0);
            unwrapped += d;
        }
        previous = ph;
        const std::complex<double> s = 1.0 / (1.0 + l);
        out[static_cast<std::size_t>(i)] = {om, 20.0 * std::log10(std::abs(l)), unwrapped,
                                            20.0 * std::log10(std::abs(s)),
                                            20.0 * std::log10(std::abs(l * s))};
    }
    return out;
}

ident::TransferFunction closedLoopTransferFunction(const ident::TransferFunction& g,
                                                   const PidGains& c, int padeOrder) {
    const PidPolynomials k = pidPolynomials(c);
    math::Poly b = g.num, a = g.den;
    if (g.delay > 0) {
        math::Poly pn, pd;
        math::poly::padeDelay(g.delay, padeOrder, &pn, &pd);
        b = math::poly::multiply(b, pn);
        a = math::poly::multiply(a, pd);
    }
    ident::TransferFunction t;
    t.num = math::poly::trimLeadingZeros(math::poly::multiply(b, k.numR));
    t.den = math::poly::trimLeadingZeros(
        math::poly::add(math::poly::multiply(a, k.den), math::poly::multiply(b, k.numY)));
    const double lead = t.den.front();
    if (lead != 0) {
        for (double& x : t.den)
            x /= lead;
        for (double& x : t.num)
            x /= lead;
    }
    t.num = math::poly::trimLeadingZeros(t.num);
    return t;
}

std::vector<std::complex<double>> closedLoopPoles(const ident::TransferFunction& g,
                                                  const PidGains& c) {
    return math::poly::roots(closedLoopTransferFunction(g, c).den);
}

bool closedLoopStable(const ident::TransferFunction& g, const PidGains& c) {
    const auto poles = closedLoopPoles(g, c);
    if (poles.empty())
        return false;
    return std::all_of(poles.begin(), poles.end(), [](const auto& p) { return p.real() < 0; });
}

double suggestedStepDuration(const ident::TransferFunction& g, const PidGains& c) {
    double slowest = std::numeric_limits<double>::infinity();
    if (closedLoopStable(g, c)) {
        for (const auto& p : closedLoopPoles(g, c))
            slowest = std::min(slowest, -p.real());
        return 10.0 / slowest + g.delay;
    }
    for (const auto& p : g.poleValues())
        if (std::abs(p) > 0)
            slowest = std::min(slowest, std::abs(p));
    return std::isfinite(slowest) ? 20.0 / slowest + g.delay : 10.0 + g.delay;
}

std::vector<std::pair<std::string, double>> loopFigures(const StepMetrics& s,
                                                        const LoopMargins& m) {
    return {{"rise_time_s", s.riseTime},
            {"overshoot_percent", s.overshootPercent},
            {"undershoot_percent", s.undershootPercent},
            {"settling_time_s", s.settlingTime},
            {"steady_state_error", s.steadyStateError},
            {"iae", s.iae},
            {"ise", s.ise},
            {"itae", s.itae},
            {"peak_u", s.peakU},
            {"gain_margin_db", m.gainMarginDb},
            {"phase_margin_deg", m.phaseMarginDeg},
            {"crossover_rad_s", m.crossoverRadS},
            {"ms", m.ms}};
}

}  // namespace piezo::control
