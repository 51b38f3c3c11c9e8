#pragma once
// Open-loop positioning (paper section IV-B, eqs. 3-9): a target displacement -> the
// input (DAC code or volts) through the steady-state fit (eq. 7: u = (y - b) / a for
// y = a u + b, or any monotonic polynomial) or through a model's DC gain, and the
// verification that applies those inputs and compares target with measured average.
#include "ident/transfer_function.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace piezo::control {

// A monotonic static map y = f(u) on [uMin, uMax] and its inverse.
class OpenLoopInverse {
public:
    // Eq. (2)/(7): y = slope u + intercept.
    static OpenLoopInverse fromLine(double slope, double intercept, double uMin = -1e300,
                                    double uMax = 1e300);
    // y = c0 u^d + ... + cd (highest power first, as core/ident writes polynomials),
    // inverted numerically on [uMin, uMax], where it must be monotonic.
    static OpenLoopInverse fromPolynomial(std::vector<double> coefficients, double uMin,
                                          double uMax);
    // Eqs. (5)-(7): y = dcGain(g) u + outputOffset (the final value theorem).
    static OpenLoopInverse fromDcGain(const ident::TransferFunction& g, double outputOffset,
                                      double uMin = -1e300, double uMax = 1e300);

    bool valid() const { return error_.empty(); }
    const std::string& error() const { return error_; }
    double outputFor(double input) const;
    // The input whose steady state is target; nullopt when target lies outside
    // [f(uMin), f(uMax)].
    std::optional<double> inputFor(double target) const;
    // inputFor clamped to [uMin, uMax], for feedforward that must never leave the range.
    double clampedInputFor(double target) const;
    const std::vector<double>& coefficients() const { return coefficients_; }

private:
    std::vector<double> coefficients_;  // highest power first
    double uMin_ = -1e300, uMax_ = 1e300;
    bool increasing_ = true;
    std::string error_;
};

// One row of the verification (eqs. 8-9).
struct VerificationPoint {
    double target = 0, input = 0, measured = 0;
    double error = 0;                // measured - target
    double errorPercentOfRange = 0;  // |error| in % of outputRange
    bool reachable = true;
};

// For each target: input = inverse.inputFor(target), measured = measureAverage(input)
// (apply it, wait for steady state, average; the device or a simulation does that).
std::vector<VerificationPoint> verifyOpenLoop(
    const OpenLoopInverse& inverse, const std::vector<double>& targets,
    const std::function<double(double input)>& measureAverage, double outputRange);

}  // namespace piezo::control
