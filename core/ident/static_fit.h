#pragma once
// The steady-state characteristic of section IV-A, eq. (2): a polynomial y = f(u) by least
// squares, separate ascending and descending branches of an up-down sweep, the hysteresis
// width, and the inverse u = f^-1(y) used for open-loop positioning (eq. 7).
#include <Eigen/Core>

#include <optional>
#include <vector>

namespace piezo::ident {

// A least-squares polynomial y = f(u) over the input range it was fitted on.
struct PolynomialFit {
    std::vector<double> coefficients;  // highest power first: eq. (2) is {1.3, -2634.6}
    double rSquared = 0.0;
    double rmse = 0.0;
    Eigen::VectorXd residuals;  // y - f(u), in the order of the samples
    double uMin = 0.0, uMax = 0.0;
    int samples = 0;

    double evaluate(double u) const;
    // The u in [uMin, uMax] with f(u) = y; when f is not monotonic there, the solution
    // nearest the line through the end points. std::nullopt when y is outside f's range.
    std::optional<double> inverse(double y) const;
};

// Throws std::invalid_argument for degree outside 1..5, sizes that differ, non-finite
// values, fewer distinct inputs than degree + 1.
PolynomialFit fitPolynomial(const Eigen::VectorXd& u, const Eigen::VectorXd& y, int degree);

// The steady-state fit of a sweep, with branches when it goes both up and down.
struct StaticFit {
    PolynomialFit all;
    bool hasBranches = false;  // both an ascending and a descending part with enough points
    PolynomialFit ascending;
    PolynomialFit descending;
    // max |f_desc(u) - f_asc(u)| over the common input range, in % of the output range.
    double hysteresisPercent = 0.0;
    double hysteresisAtU = 0.0;  // where the branches are farthest apart
};

StaticFit fitSteadyState(const Eigen::VectorXd& u, const Eigen::VectorXd& y, int degree);

}  // namespace piezo::ident
