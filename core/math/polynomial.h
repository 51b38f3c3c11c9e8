#pragma once
// Real polynomials (coefficients highest power first, as in ident::TransferFunction)
// and their roots: the bottom of the numeric code, used by identification (denominators,
// stabilizing starts) and by control (loop and closed-loop transfer functions). Knows
// nothing of either: Eigen only.
#include <complex>
#include <vector>

namespace piezo::math {

using Poly = std::vector<double>;

// Roots of a polynomial given highest power first (leading zeros ignored), by the
// eigenvalues of the companion matrix, sorted by real part then imaginary part.
std::vector<std::complex<double>> polynomialRoots(const Poly& coefficients);
// Monic real polynomial (highest power first) with the given roots; complex roots must
// come in conjugate pairs.
Poly polynomialFromRoots(const std::vector<std::complex<double>>& roots);

namespace poly {

Poly multiply(const Poly& a, const Poly& b);
Poly add(const Poly& a, const Poly& b);  // aligned at the constant term
Poly scale(const Poly& a, double k);
Poly trimLeadingZeros(const Poly& a);  // keeps at least one coefficient
std::complex<double> evaluate(const Poly& p, std::complex<double> s);
// Roots through polynomialRoots after the substitution s = w0 s', w0 the geometric
// mean of the root magnitudes: a loop with a short delay's Pade poles at 1e5 rad/s and a
// plant at 1e-2 rad/s otherwise overflows the monic companion matrix.
std::vector<std::complex<double>> roots(const Poly& p);
// [m/m] Pade approximant of exp(-delay s): numerator and denominator, highest power
// first. Used only where a rational loop is needed (closed-loop poles); frequency
// responses use the exact delay.
void padeDelay(double delay, int order, Poly* num, Poly* den);

}  // namespace poly
}  // namespace piezo::math
