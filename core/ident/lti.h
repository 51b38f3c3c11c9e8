#pragma once
// Analysis of a TransferFunction: step and impulse responses, Bode data, and the exact ZOH
// conversions to and from discrete time (c2d, d2c).
#include "ident/transfer_function.h"

#include <Eigen/Core>

#include <vector>

namespace piezo::ident {

// y(k ts), k = 0..n-1, for a unit step applied at t = 0 from rest.
Eigen::VectorXd stepResponse(const TransferFunction& g, double ts, int n);
// The impulse response g(t) sampled at t = k ts (zero before the delay).
Eigen::VectorXd impulseResponse(const TransferFunction& g, double ts, int n);

// The free response y(k ts), k = 0..n-1, of g from an initial state: state = (w, w', ...,
// w^(np-1)) of w = u/A(s) at t = g.delay (the instant the input reaches the dynamics),
// time in seconds, so y = B(s) w with the input held at zero. Before t = delay the
// response is the same solution of A(s) w = 0 continued backwards.
Eigen::VectorXd initialResponse(const TransferFunction& g, const std::vector<double>& state,
                                double ts, int n);

// One frequency of a Bode plot.
struct BodePoint {
    double omega = 0.0;        // rad/s
    double magnitudeDb = 0.0;  // 20 log10 |G(j omega)|
    double phaseDeg = 0.0;     // unwrapped along the list, delay included
};
// Bode data at the given frequencies (ascending), phase unwrapped from the first point.
std::vector<BodePoint> bode(const TransferFunction& g, const std::vector<double>& omegas);
// n frequencies spaced logarithmically from lo to hi rad/s.
std::vector<double> logFrequencies(double lo, double hi, int n);
// One frequency grid for the Bode plots of several models: n frequencies from two decades
// below the smallest to two decades above the largest |pole| of any of them (1e-4 to 10
// rad/s when none has a non-zero pole).
std::vector<double> modelFrequencies(const std::vector<const TransferFunction*>& models, int n);
// How long a step response of g is drawn: ten of its slowest stable time constants (1 /
// the least decay rate of a pole in the left half-plane), 100 s without one, plus the
// delay.
double stepHorizon(const TransferFunction& g);

// H(z) = num(z^-1) / den(z^-1), both in ascending powers of z^-1, den[0] = 1; a delay of d
// whole samples appears as d leading zeros of num.
struct DiscreteTransferFunction {
    std::vector<double> num;
    std::vector<double> den;
    double ts = 0.0;
};
// The exact ZOH equivalent, fractional delays included (they add one numerator term).
// Throws std::invalid_argument like ZohSimulator.
DiscreteTransferFunction c2d(const TransferFunction& g, double ts);
// The continuous model whose ZOH equivalent is h: the inverse of c2d for delays that are
// whole samples. Throws std::invalid_argument when a pole of h is on the negative real axis
// or at zero (no real continuous equivalent) or h is not strictly proper.
TransferFunction d2c(const DiscreteTransferFunction& h);

}  // namespace piezo::ident
