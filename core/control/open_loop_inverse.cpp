#include "control/open_loop_inverse.h"

#include <algorithm>
#include <cmath>

namespace piezo::control {

namespace {

double evalPoly(const std::vector<double>& c, double u) {
    double acc = 0;
    for (double x : c)
        acc = acc * u + x;
    return acc;
}

double derivative(const std::vector<double>& c, double u) {
    double acc = 0;
    const std::size_t d = c.size() - 1;
    for (std::size_t i = 0; i < d; ++i)
        acc = acc * u + c[i] * static_cast<double>(d - i);
    return acc;
}

}  // namespace

OpenLoopInverse OpenLoopInverse::fromLine(double slope, double intercept, double uMin,
                                          double uMax) {
    OpenLoopInverse inv = fromPolynomial({slope, intercept}, uMin, uMax);
    if (inv.valid() && slope == 0)
        inv.error_ = "the slope is zero: the output does not depend on the input";
    return inv;
}

OpenLoopInverse OpenLoopInverse::fromPolynomial(std::vector<double> coefficients, double uMin,
                                                double uMax) {
    OpenLoopInverse inv;
    while (coefficients.size() > 1 && coefficients.front() == 0.0)
        coefficients.erase(coefficients.begin());
    inv.coefficients_ = std::move(coefficients);
    inv.uMin_ = uMin;
    inv.uMax_ = uMax;
    const auto& c = inv.coefficients_;
    if (c.size() < 2 ||
        !std::all_of(c.begin(), c.end(), [](double x) { return std::isfinite(x); })) {
        inv.error_ = "the steady-state fit needs finite coefficients of degree >= 1";
        return inv;
    }
    if (!(uMin < uMax)) {
        inv.error_ = "the input range is empty";
        return inv;
    }
    if (c.size() == 2) {
        inv.increasing_ = c[0] > 0;
        return inv;
    }
    // A polynomial of degree > 1 is inverted only on a finite range where its derivative
    // keeps one sign (checked on a fine grid, which is what a fitted sweep curve needs).
    if (!std::isfinite(uMin) || !std::isfinite(uMax) || uMax - uMin > 1e200) {
        inv.error_ = "a polynomial of degree > 1 needs a finite input range";
        return inv;
    }
    const int n = 1000;
    int sign = 0;
    for (int i = 0; i <= n; ++i) {
        const double d = derivative(c, uMin + (uMax - uMin) * i / n);
        const int s = d > 0 ? 1 : (d < 0 ? -1 : 0);
        if (s != 0 && sign != 0 && s != sign) {
            inv.error_ = "the steady-state fit is not monotonic on the input range";
            return inv;
        }
        if (s != 0)
            sign = s;
    }
    if (sign == 0)
        inv.error_ = "the steady-state fit is flat";
    inv.increasing_ = sign > 0;
    return inv;
}

OpenLoopInverse OpenLoopInverse::fromDcGain(const ident::TransferFunction& g, double outputOffset,
                                            double uMin, double uMax) {
    const double k = g.dcGain();
    if (!std::isfinite(k) || k == 0) {
        OpenLoopInverse inv;
        inv.error_ = "the model's DC gain is zero or infinite";
        return inv;
    }
    return fromLine(k, outputOffset, uMin, uMax);
}

double OpenLoopInverse::outputFor(double input) const {
    return evalPoly(coefficients_, input);
}

std::optional<double> OpenLoopInverse::inputFor(double target) const {
    if (!valid() || !std::isfinite(target))
        return std::nullopt;
    const auto& c = coefficients_;
    if (c.size() == 2) {
        const double u = (target - c[1]) / c[0];
        if (u < uMin_ || u > uMax_)
            return std::nullopt;
        return u;
    }
    double lo = uMin_, hi = uMax_;
    double flo = outputFor(lo) - target, fhi = outputFor(hi) - target;
    if ((flo > 0) == (fhi > 0) && flo != 0 && fhi != 0)
        return std::nullopt;
    // Bisection (the map is monotonic), then Newton polish.
    for (int it = 0; it < 200 && hi - lo > 1e-13 * (std::abs(lo) + std::abs(hi) + 1); ++it) {
        const double mid = 0.5 * (lo + hi);
        const double fm = outputFor(mid) - target;
        if ((fm > 0) == (flo > 0)) {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
    }
    double u = 0.5 * (lo + hi);
    for (int it = 0; it < 3; ++it) {
        const double d = derivative(c, u);
        if (d == 0)
            break;
        u = std::clamp(u - (outputFor(u) - target) / d, uMin_, uMax_);
    }
    return u;
}

double OpenLoopInverse::clampedInputFor(double target) const {
    if (const auto u = inputFor(target))
        return *u;
    if (!valid() || !std::isfinite(target))
        return std::max(uMin_, std::min(uMax_, 0.0));
    const bool above = (target > outputFor(uMax_)) == increasing_;
    return above ? uMax_ : uMin_;
}

std::vector<VerificationPoint> verifyOpenLoop(
    const OpenLoopInverse& inverse, const std::vector<double>& targets,
    const std::function<double(double input)>& measureAverage, double outputRange) {
    std::vector<VerificationPoint> rows;
    rows.reserve(targets.size());
    for (double target : targets) {
        VerificationPoint p;
        p.target = target;
        const auto u = inverse.inputFor(target);
        p.reachable = u.has_value();
        if (p.reachable) {
            p.input = *u;
            p.measured = measureAverage(p.input);
            p.error = p.measured - target;
            p.errorPercentOfRange = outputRange > 0 ? 100.0 * std::abs(p.error) / outputRange : 0;
        }
        rows.push_back(p);
    }
    return rows;
}

}  // namespace piezo::control
