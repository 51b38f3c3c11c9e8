#pragma once
// Frequency-domain and pole analysis of the loop L(s) = C(s) G(s) formed by the
// continuous form of Pid (see pid.h) and a core/ident model: margins, sensitivity peak,
// Bode data, closed-loop poles and the closed-loop transfer function. The discrete
// controller converges to this continuous form as ts -> 0 (tests/control shows it);
// at the paper's 10 ms sampling the difference on eq. (1) is below 0.1 %.
#include "control/closed_loop.h"
#include "control/pid.h"
#include "ident/transfer_function.h"
#include "math/polynomial.h"

#include <complex>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace piezo::control {

// C(j omega) of the feedback path, kp + ki/(j omega) + kd j omega / (1 + j omega / n).
std::complex<double> pidFrequencyResponse(const PidGains& g, double omega);

// The controller as polynomials over one denominator: u = (numR r - numY y) / den, with
// the setpoint weights b and c in numR. Terms whose gain is zero are left out, so a PI
// has den = s and a P controller den = 1 (no spurious pole-zero pair at the origin).
struct PidPolynomials {
    math::Poly numY, numR, den;
};
PidPolynomials pidPolynomials(const PidGains& g);

struct LoopMargins {
    static constexpr double inf = std::numeric_limits<double>::infinity();
    static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    double gainMarginDb = inf;  // smallest 1/|L| where L crosses the negative real axis
    double phaseCrossoverRadS = nan;
    double phaseMarginDeg = inf;  // smallest 180 + arg L over every gain crossover
    double crossoverRadS = nan;   // the gain crossover that has that phase margin
    double ms = nan;              // max |1 / (1 + L)|
    double msRadS = nan;
    bool stable = false;  // every closed-loop pole in the open left half plane
};

struct FrequencyRange {
    double min = 1e-3, max = 1e3;  // rad/s
};
// Two decades below the slowest and above the fastest pole, zero or controller corner
// (and 1/delay): every crossing and the sensitivity peak lie inside.
FrequencyRange automaticFrequencyRange(const ident::TransferFunction& g, const PidGains& c);

LoopMargins loopMargins(const ident::TransferFunction& g, const PidGains& c);

// loopMargins for many controllers on one plant: G(j omega) is computed once on a fixed
// log grid, so each controller costs only C(j omega) on it, plus the exact refinements.
// A tuning search calls it thousands of times; recomputing G (a complex division and a
// delay's sincos per point) was four fifths of `tune --method itae`. loopMargins(g, c) is
// this with the grid automaticFrequencyRange(g, c), so both give the same figures when
// the features of L lie inside both grids.
class LoopMarginsEvaluator {
public:
    LoopMarginsEvaluator(const ident::TransferFunction& g, FrequencyRange range, int points = 4000);
    LoopMargins margins(const PidGains& c) const;
    // Ms alone (stability not checked), for a search that needs no crossings.
    double sensitivityPeak(const PidGains& c, double* omega = nullptr) const;
    const ident::TransferFunction& plant() const { return g_; }

private:
    ident::TransferFunction g_;
    std::vector<double> w_;
    std::vector<std::complex<double>> gw_;
};

struct BodePoint {
    double omega;                           // rad/s
    double magnitudeDb, phaseDeg;           // of L, phase unwrapped from the lowest frequency
    double sensitivityDb, complementaryDb;  // |S| = |1/(1+L)|, |T| = |L/(1+L)|
};
// points log-spaced over range (automatic when range.min >= range.max).
std::vector<BodePoint> loopBode(const ident::TransferFunction& g, const PidGains& c,
                                int points = 400, FrequencyRange range = {0, 0});

// Setpoint-to-output transfer function of the continuous loop, G C_r / (1 + G C_y). A
// plant delay is replaced by its [padeOrder/padeOrder] Pade approximant (the result is
// rational); with no delay the result is exact.
ident::TransferFunction closedLoopTransferFunction(const ident::TransferFunction& g,
                                                   const PidGains& c, int padeOrder = 4);
std::vector<std::complex<double>> closedLoopPoles(const ident::TransferFunction& g,
                                                  const PidGains& c);
bool closedLoopStable(const ident::TransferFunction& g, const PidGains& c);

// A step-response horizon long enough for the slowest closed-loop mode to decay by
// e^-10 (plus the delay); for an unstable loop, 20 time constants of the plant.
double suggestedStepDuration(const ident::TransferFunction& g, const PidGains& c);

// The named figures of a loop, in the order and with the keys piezoctl prints and a stored
// trial keeps: rise_time_s, overshoot_percent, undershoot_percent, settling_time_s,
// steady_state_error, iae, ise, itae, peak_u, gain_margin_db, phase_margin_deg,
// crossover_rad_s, ms; NaN or infinity where a figure does not exist (piezoctl writes
// null). "stable" is margins.stable.
std::vector<std::pair<std::string, double>> loopFigures(const StepMetrics& step,
                                                        const LoopMargins& margins);

}  // namespace piezo::control
