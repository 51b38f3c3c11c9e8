#pragma once
// What a right-half-plane zero allows, whatever the controller: for a stable linear
// loop whose plant has a real zero at s = z > 0, the step response y (from 0 to 1) obeys
// integral_0^inf e^{-z t} y(t) dt = 0, since the closed loop from r to y keeps the zero.
// If y stays within the band [1 - delta, 1 + delta] from ts on, it must have dipped first
// to at least
//     undershoot >= (1 - delta) / (e^{z ts} - 1)
// (Middleton 1991; Goodwin, Graebe and Salgado, Control System Design, ch. 8). Any
// two-degree-of-freedom design too: the reference path cannot remove a zero of the plant.
// The bound is for continuous time; a loop sampled at ts << 1/z sees it unchanged.
#include "ident/transfer_function.h"

#include <limits>

namespace piezo::control {

// The smallest positive real zero of g (rad/s): the one that sets the tightest bound.
// NaN when g has none (minimum phase, or only complex right-half-plane zeros).
double smallestRhpRealZero(const ident::TransferFunction& g);

// The least undershoot (a fraction of the step, like delta) of any step response that
// settles within the band delta by ts, for a real right-half-plane zero at z rad/s.
// 0 when there is no zero (z NaN or <= 0); infinity for ts <= 0.
double undershootBound(double z, double ts, double delta = 0.02);

// The inverse: the earliest 2 % (delta) settling time possible with an undershoot of at
// most `undershoot` (a fraction). 0 when there is no zero; infinity when undershoot <= 0.
double settlingTimeBound(double z, double undershoot, double delta = 0.02);

// The limit of a model at a given undershoot: its zero and the earliest settling.
struct SettlingLimit {
    static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    double zeroRadS = nan;         // smallest positive real zero, NaN: none
    double undershootPercent = 0;  // the undershoot the limit is taken at
    double settlingTime = 0;       // s; 0 when there is no zero (no bound)
};
SettlingLimit settlingLimit(const ident::TransferFunction& g, double undershootPercent,
                            double delta = 0.02);

}  // namespace piezo::control
