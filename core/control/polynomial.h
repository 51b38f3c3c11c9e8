#pragma once
// Real polynomial arithmetic (coefficients highest power first, as in
// ident::TransferFunction) for building loop and closed-loop transfer functions. Roots
// come from ident::polynomialRoots; this file only multiplies and adds.
#include <complex>
#include <vector>

namespace piezo::control::poly {

using Poly = std::vector<double>;

Poly multiply(const Poly& a, const Poly& b);
Poly add(const Poly& a, const Poly& b);  // aligned at the constant term
Poly scale(const Poly& a, double k);
Poly trimLeadingZeros(const Poly& a);  // keeps at least one coefficient
std::complex<double> evaluate(const Poly& p, std::complex<double> s);
// Roots through ident::polynomialRoots after the substitution s = w0 s', w0 the geometric
// mean of the root magnitudes: a loop with a short delay's Pade poles at 1e5 rad/s and a
// plant at 1e-2 rad/s otherwise overflows the monic companion matrix.
std::vector<std::complex<double>> roots(const Poly& p);
// [m/m] Pade approximant of exp(-delay s): numerator and denominator, highest power
// first. Used only where a rational loop is needed (closed-loop poles); frequency
// responses use the exact delay.
void padeDelay(double delay, int order, Poly* num, Poly* den);

}  // namespace piezo::control::poly
