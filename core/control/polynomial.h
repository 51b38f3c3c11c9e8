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
// [m/m] Pade approximant of exp(-delay s): numerator and denominator, highest power
// first. Used only where a rational loop is needed (closed-loop poles); frequency
// responses use the exact delay.
void padeDelay(double delay, int order, Poly* num, Poly* den);

}  // namespace piezo::control::poly
