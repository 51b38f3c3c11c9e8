#include "math/polynomial.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace piezo::math {

std::vector<std::complex<double>> polynomialRoots(const Poly& coefficients) {
    if (coefficients.empty())
        return {};
    std::size_t first = 0;
    while (first + 1 < coefficients.size() && coefficients[first] == 0.0)
        ++first;
    const int deg = static_cast<int>(coefficients.size() - 1 - first);
    if (deg <= 0 || coefficients[first] == 0.0)
        return {};
    const double lead = coefficients[first];
    Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(deg, deg);
    for (int i = 0; i < deg; ++i)
        companion(0, i) = -coefficients[first + 1 + static_cast<std::size_t>(i)] / lead;
    for (int i = 1; i < deg; ++i)
        companion(i, i - 1) = 1.0;
    Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, false);
    std::vector<std::complex<double>> roots(static_cast<std::size_t>(deg));
    for (int i = 0; i < deg; ++i)
        roots[static_cast<std::size_t>(i)] = solver.eigenvalues()(i);
    // A stable order (by real part, then imaginary) keeps printed and serialized output
    // reproducible across runs.
    std::sort(roots.begin(), roots.end(), [](const auto& a, const auto& b) {
        return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
    });
    return roots;
}

Poly polynomialFromRoots(const std::vector<std::complex<double>>& roots) {
    std::vector<std::complex<double>> p{1.0};
    for (const auto& r : roots) {
        p.push_back(0.0);
        for (std::size_t i = p.size() - 1; i > 0; --i)
            p[i] -= r * p[i - 1];
    }
    Poly out(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        out[i] = p[i].real();
    return out;
}

namespace poly {

Poly multiply(const Poly& a, const Poly& b) {
    if (a.empty() || b.empty())
        return {};
    Poly c(a.size() + b.size() - 1, 0.0);
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t j = 0; j < b.size(); ++j)
            c[i + j] += a[i] * b[j];
    return c;
}

Poly add(const Poly& a, const Poly& b) {
    Poly c(std::max(a.size(), b.size()), 0.0);
    const std::size_t n = c.size();
    for (std::size_t i = 0; i < a.size(); ++i)
        c[n - a.size() + i] += a[i];
    for (std::size_t i = 0; i < b.size(); ++i)
        c[n - b.size() + i] += b[i];
    return c;
}

Poly scale(const Poly& a, double k) {
    Poly c(a);
    for (double& x : c)
        x *= k;
    return c;
}

Poly trimLeadingZeros(const Poly& a) {
    std::size_t i = 0;
    while (i + 1 < a.size() && a[i] == 0.0)
        ++i;
    return a.empty() ? Poly{0.0} : Poly(a.begin() + static_cast<std::ptrdiff_t>(i), a.end());
}

std::complex<double> evaluate(const Poly& p, std::complex<double> s) {
    std::complex<double> acc = 0.0;
    for (double c : p)
        acc = acc * s + c;
    return acc;
}

std::vector<std::complex<double>> roots(const Poly& p) {
    Poly q = trimLeadingZeros(p);
    // Roots at the origin first: they would make the geometric mean zero.
    std::size_t zeros = 0;
    while (q.size() > 1 && q.back() == 0.0) {
        q.pop_back();
        ++zeros;
    }
    std::vector<std::complex<double>> out(zeros, 0.0);
    const std::size_t n = q.size() - 1;
    if (n == 0)
        return out;
    const double w0 = std::pow(std::abs(q.back() / q.front()), 1.0 / static_cast<double>(n));
    // Coefficient of s^k scales by w0^k; divide by w0^n overall to keep it monic-sized.
    Poly scaled(q.size());
    for (std::size_t i = 0; i <= n; ++i)
        scaled[i] = q[i] / q.front() * std::pow(w0, -static_cast<double>(i));
    for (const auto& r : polynomialRoots(scaled))
        out.push_back(r * w0);
    return out;
}

void padeDelay(double delay, int order, Poly* num, Poly* den) {
    // c_k = (2m-k)! m! / ((2m)! k! (m-k)!), by the ratio c_k / c_{k-1}.
    const int m = std::max(order, 1);
    std::vector<double> c(static_cast<std::size_t>(m) + 1);
    c[0] = 1.0;
    for (int k = 1; k <= m; ++k)
        c[static_cast<std::size_t>(k)] = c[static_cast<std::size_t>(k - 1)] * (m - k + 1) /
                                         (static_cast<double>(k) * (2 * m - k + 1));
    num->assign(static_cast<std::size_t>(m) + 1, 0.0);
    den->assign(static_cast<std::size_t>(m) + 1, 0.0);
    double tauPower = 1.0;
    for (int k = 0; k <= m; ++k) {
        const double ck = c[static_cast<std::size_t>(k)] * tauPower;
        (*den)[static_cast<std::size_t>(m - k)] = ck;
        (*num)[static_cast<std::size_t>(m - k)] = (k % 2 == 0) ? ck : -ck;
        tauPower *= delay;
    }
}

}  // namespace poly
}  // namespace piezo::math
