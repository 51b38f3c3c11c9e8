#pragma once
// Continuous-time SISO transfer functions with an input delay, and their exact
// zero-order-hold sampled response. Time is in seconds throughout.
#include <Eigen/Core>

#include <complex>
#include <optional>
#include <string>
#include <vector>

namespace piezo::ident {

// A continuous-time SISO transfer function B(s)/A(s) e^{-s delay}; time in seconds.
struct TransferFunction {
    std::vector<double> num;  // highest power of s first
    std::vector<double> den;  // monic, highest power first; den.size()-1 = poles
    double delay = 0.0;       // input delay in seconds, >= 0, any real value

    int poles() const;
    int zeros() const;      // degree of num, leading zero coefficients ignored
    double dcGain() const;  // num(0)/den(0) (inf when den(0)=0)
    std::vector<std::complex<double>> poleValues() const;
    std::vector<std::complex<double>> zeroValues() const;
    bool isStable() const;                                              // all poles Re < 0
    bool isMinimumPhase() const;                                        // no zero with Re > 0
    std::complex<double> frequencyResponse(double omegaRadPerS) const;  // includes the delay
    // e.g. "(-0.024 s + 0.00057117) / (s^2 + 0.0277 s + 0.00043183)", with " e^(-0.01 s)"
    // appended when there is a delay.
    std::string toString() const;
    // The same as HTML for rich-text views, `digits` significant digits: "(&minus;0.024 s +
    // 5.71&times;10<sup>&minus;4</sup>) / (s<sup>2</sup> + ...)".
    std::string toHtml(int digits = 3) const;
    // The same model with time measured in samples of ts seconds (the unit the paper's
    // readers sometimes assume): s_sample = s ts, delay_samples = delay / ts.
    TransferFunction inSampleUnits(double ts) const;
};

// Parses "NUM/DEN[:DELAY]" with comma-separated coefficients, highest power first,
// e.g. "-0.024,5.7117e-4/1,0.0277,4.3183e-4" or "1/1,1:0.05". Normalizes den to monic.
// Returns std::nullopt and sets *error to one clear sentence for bad text (non-numeric,
// empty, improper num (more zeros than poles), leading zero den coefficient, negative delay).
std::optional<TransferFunction> parseTransferFunction(const std::string& text, std::string* error);

// A finite decimal number (blanks around it and a leading '+' allowed), read without the
// locale (strtod is not, once Qt has called setlocale); false for anything else.
bool parseNumber(const std::string& text, double* value);
// Locale-independent shortest-round-trip-ish text of a double with `digits` significant
// digits (printf's %g is locale dependent once Qt has called setlocale).
std::string formatNumber(double value, int digits = 6);
// Locale-independent fixed-point text with `decimals` digits after the point.
std::string formatFixed(double value, int decimals);

// Exact ZOH discretization of the companion realization of 1/A(s) (A monic) with an input
// delay: x[k+1] = phi x[k] + gOld u[k-d-1] + gNew u[k-d], where delay = (d + f) ts and the
// hold interval is split at f ts. State order: x = (s^{n-1} w, ..., s w, w), w = u/A(s).
// Shared by the simulator and the estimator's sensitivity equations.
struct CompanionZoh {
    Eigen::MatrixXd phi;
    Eigen::VectorXd gOld;  // zero when the delay is a whole number of samples
    Eigen::VectorXd gNew;
    int wholeSamples = 0;   // d
    double fraction = 0.0;  // f in [0, 1)
};
// den: monic, highest power first, at least degree 1. Throws std::invalid_argument on
// ts <= 0, a negative or non-finite delay, or a degree-0 den.
CompanionZoh discretizeCompanion(const std::vector<double>& den, double ts, double delay);

// Exact zero-order-hold sampled model of a TransferFunction (matrix exponential), with a
// fractional input delay handled exactly by splitting the hold interval (not rounded).
// Convention: u is held constant on [k Ts, (k+1) Ts); output() is y(k Ts).
// step() does no allocation: matrices are computed once in the constructor.
class ZohSimulator {
public:
    // Throws std::invalid_argument on ts<=0 or improper/biproper g.
    ZohSimulator(const TransferFunction& g, double ts);
    // State at rest in steady state for constant input u0 (zero state if DC gain infinite);
    // delay line filled with u0.
    void reset(double u0 = 0.0);
    double output() const { return output_; }  // y at the current sample
    double step(double u);  // holds u over the next interval, advances, returns output()
    double ts() const { return ts_; }

private:
    int n_ = 0;
    double ts_ = 0.0;
    std::vector<double> phi_;  // n x n, row major
    std::vector<double> gOld_, gNew_, c_;
    std::vector<double> x_, xNext_;
    std::vector<double> line_;  // past inputs, ring buffer of wholeSamples + 2
    std::size_t head_ = 0;      // index of the newest input in line_
    int whole_ = 0;
    bool split_ = false;
    double lastDen_ = 0.0;  // a_n of the realization, for the steady state
    double output_ = 0.0;
};

// y[k], k = 0..N-1, for u[k] held on [k Ts, (k+1) Ts), starting at rest in steady state for u0.
Eigen::VectorXd simulate(const TransferFunction& g, const Eigen::VectorXd& u, double ts,
                         double u0 = 0.0);

}  // namespace piezo::ident
