#include "control/performance_limits.h"

#include <cmath>

namespace piezo::control {

double smallestRhpRealZero(const ident::TransferFunction& g) {
    double best = std::numeric_limits<double>::quiet_NaN();
    for (const auto& zero : g.zeroValues()) {
        // A root-finder's real zero has an imaginary part of rounding size.
        if (!(zero.real() > 0) || std::abs(zero.imag()) > 1e-9 * std::abs(zero))
            continue;
        if (std::isnan(best) || zero.real() < best)
            best = zero.real();
    }
    return best;
}

double undershootBound(double z, double ts, double delta) {
    if (!(z > 0) || !std::isfinite(z))
        return 0.0;
    if (!(ts > 0))
        return std::numeric_limits<double>::infinity();
    // expm1 keeps the small-z ts limit (1 - delta) / (z ts) accurate.
    return (1.0 - delta) / std::expm1(z * ts);
}

double settlingTimeBound(double z, double undershoot, double delta) {
    if (!(z > 0) || !std::isfinite(z))
        return 0.0;
    if (!(undershoot > 0))
        return std::numeric_limits<double>::infinity();
    return std::log1p((1.0 - delta) / undershoot) / z;
}

SettlingLimit settlingLimit(const ident::TransferFunction& g, double undershootPercent,
                            double delta) {
    SettlingLimit l;
    l.zeroRadS = smallestRhpRealZero(g);
    l.undershootPercent = undershootPercent;
    l.settlingTime = settlingTimeBound(l.zeroRadS, undershootPercent / 100.0, delta);
    return l;
}

}  // namespace piezo::control
