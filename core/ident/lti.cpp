#include "ident/lti.h"

#include "ident/estimation_detail.h"
#include "math/polynomial.h"

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace piezo::ident {

namespace {

std::size_t sz(int i) {
    return static_cast<std::size_t>(i);
}

// Characteristic polynomial det(sI - M), highest power first.
std::vector<double> charPoly(const Eigen::MatrixXd& m) {
    Eigen::EigenSolver<Eigen::MatrixXd> es(m, false);
    std::vector<std::complex<double>> roots;
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
        roots.push_back(es.eigenvalues()(i));
    return math::polynomialFromRoots(roots);
}

// C adj(sI - A) B = det(sI - A + B C) - det(sI - A) for single input and output.
std::vector<double> numeratorOf(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                const Eigen::RowVectorXd& c) {
    const std::vector<double> d0 = charPoly(a);
    const std::vector<double> d1 = charPoly(a - b * c);
    std::vector<double> num(d0.size());
    for (std::size_t i = 0; i < d0.size(); ++i)
        num[i] = d1[i] - d0[i];
    return num;  // num[0] is zero: degree n-1 at most
}

// Companion realization of a strictly proper g (monic den), state (s^{n-1} w, ..., w).
void realize(const TransferFunction& g, Eigen::MatrixXd* a, Eigen::VectorXd* b,
             Eigen::RowVectorXd* c) {
    const int n = g.poles();
    *a = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
        (*a)(0, i) = -g.den[sz(i + 1)] / g.den[0];
    for (int i = 1; i < n; ++i)
        (*a)(i, i - 1) = 1.0;
    *b = Eigen::VectorXd::Zero(n);
    (*b)(0) = 1.0;
    *c = Eigen::RowVectorXd::Zero(n);
    const int nn = static_cast<int>(g.num.size()) - 1;
    for (int i = 0; i <= nn; ++i) {
        const int power = nn - i;
        if (power < n)
            (*c)(n - 1 - power) = g.num[sz(i)] / g.den[0];
    }
}

}  // namespace

Eigen::VectorXd stepResponse(const TransferFunction& g, double ts, int n) {
    return simulate(g, Eigen::VectorXd::Ones(std::max(0, n)), ts, 0.0);
}

Eigen::VectorXd impulseResponse(const TransferFunction& g, double ts, int n) {
    ZohSimulator check(g, ts);  // validates g and ts
    (void)check;
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    Eigen::RowVectorXd c;
    realize(g, &a, &b, &c);
    Eigen::VectorXd h = Eigen::VectorXd::Zero(std::max(0, n));
    const double first = std::ceil(g.delay / ts - 1e-12);
    if (first >= n)
        return h;
    const Eigen::MatrixXd phi = (a * ts).exp();
    Eigen::VectorXd x = (a * (first * ts - g.delay)).exp() * b;  // state at the first sample
    for (int k = static_cast<int>(first); k < n; ++k) {
        h(k) = c * x;
        x = phi * x;
    }
    return h;
}

std::vector<BodePoint> bode(const TransferFunction& g, const std::vector<double>& omegas) {
    std::vector<BodePoint> out;
    double previous = 0.0;
    for (std::size_t i = 0; i < omegas.size(); ++i) {
        const std::complex<double> h = g.frequencyResponse(omegas[i]);
        BodePoint p;
        p.omega = omegas[i];
        p.magnitudeDb = 20.0 * std::log10(std::abs(h));
        double phase = std::arg(h) * 180.0 / M_PI;
        if (i > 0)
            phase += 360.0 * std::round((previous - phase) / 360.0);
        p.phaseDeg = phase;
        previous = phase;
        out.push_back(p);
    }
    return out;
}

std::vector<double> logFrequencies(double lo, double hi, int n) {
    std::vector<double> w;
    for (int i = 0; i < n; ++i)
        w.push_back(n == 1 ? lo : lo * std::pow(hi / lo, double(i) / (n - 1)));
    return w;
}

std::vector<double> modelFrequencies(const std::vector<const TransferFunction*>& models, int n) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (const TransferFunction* g : models)
        for (const auto& p : g->poleValues()) {
            const double w = std::abs(p);
            if (w > 0) {
                lo = std::min(lo, w);
                hi = std::max(hi, w);
            }
        }
    return hi > 0 ? logFrequencies(lo / 100, hi * 100, n) : logFrequencies(1e-4, 10.0, n);
}

double stepHorizon(const TransferFunction& g) {
    double slow = std::numeric_limits<double>::infinity();
    for (const auto& p : g.poleValues())
        if (p.real() < 0)
            slow = std::min(slow, -p.real());
    return (std::isfinite(slow) ? 10.0 / slow : 100.0) + g.delay;
}

DiscreteTransferFunction c2d(const TransferFunction& g, double ts) {
    ZohSimulator check(g, ts);
    (void)check;
    std::vector<double> den(g.den);
    for (double& v : den)
        v /= g.den[0];
    const CompanionZoh z = discretizeCompanion(den, ts, g.delay);
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    Eigen::RowVectorXd c;
    realize(g, &a, &b, &c);
    const int n = g.poles();
    const std::vector<double> dz = charPoly(z.phi);  // z^n + ..., i.e. 1 + d1 z^-1 + ...
    const std::vector<double> nNew = numeratorOf(z.phi, z.gNew, c);
    const std::vector<double> nOld = numeratorOf(z.phi, z.gOld, c);
    DiscreteTransferFunction h;
    h.ts = ts;
    h.den = dz;
    // (nNew(z) + nOld(z) z^-1) z^-d / D(z), all divided by z^n.
    h.num.assign(sz(n + 2 + z.wholeSamples), 0.0);
    for (int i = 0; i <= n; ++i) {
        h.num[sz(i + z.wholeSamples)] += nNew[sz(i)];
        h.num[sz(i + 1 + z.wholeSamples)] += nOld[sz(i)];
    }
    while (h.num.size() > 1 && h.num.back() == 0.0)
        h.num.pop_back();
    return h;
}

TransferFunction d2c(const DiscreteTransferFunction& h) {
    if (!(h.ts > 0.0))
        throw std::invalid_argument("d2c: the sample time must be > 0");
    if (h.den.size() < 2 || h.den[0] == 0.0)
        throw std::invalid_argument("d2c: the denominator needs at least one pole");
    std::size_t lead = 0;
    while (lead < h.num.size() && h.num[lead] == 0.0)
        ++lead;
    if (lead == 0)
        throw std::invalid_argument("d2c: H(z) has a direct term; it must be strictly proper");
    if (lead == h.num.size())
        throw std::invalid_argument("d2c: the numerator is zero");
    const int n = static_cast<int>(h.den.size()) - 1;
    const int delay = static_cast<int>(lead) - 1;
    std::vector<double> num(h.num.begin() + static_cast<long>(lead), h.num.end());
    if (static_cast<int>(num.size()) > n)
        throw std::invalid_argument(
            "d2c: the numerator after the delay is longer than the denominator (a fractional "
            "delay has no exact rational continuous equivalent)");
    // Controllable form of H(z) z^delay: x+ = Phi x + e1 u, y = c x.
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n + 1, n + 1);
    for (int i = 0; i < n; ++i)
        m(0, i) = -h.den[sz(i + 1)] / h.den[0];
    for (int i = 1; i < n; ++i)
        m(i, i - 1) = 1.0;
    m(0, n) = 1.0;
    m(n, n) = 1.0;
    Eigen::RowVectorXd c = Eigen::RowVectorXd::Zero(n);
    for (std::size_t i = 0; i < num.size(); ++i)
        c(static_cast<Eigen::Index>(i)) = num[i] / h.den[0];
    Eigen::EigenSolver<Eigen::MatrixXd> es(m.topLeftCorner(n, n), false);
    for (Eigen::Index i = 0; i < n; ++i) {
        const std::complex<double> p = es.eigenvalues()(i);
        if (std::abs(p) < 1e-12 || (std::fabs(p.imag()) < 1e-12 && p.real() < 0.0))
            throw std::invalid_argument(
                "d2c: a pole at zero or on the negative real axis has no real continuous "
                "equivalent");
    }
    const Eigen::MatrixXd l = m.log() / h.ts;  // [[A, B], [0, 0]]
    TransferFunction g;
    const Eigen::MatrixXd a = l.topLeftCorner(n, n);
    const Eigen::VectorXd b = l.topRightCorner(n, 1);
    g.den = charPoly(a);
    // numeratorOf's leading term is zero by construction; further leading terms that are
    // rounding residue of the logarithm (not real zeros) are dropped too.
    const std::vector<double> full = numeratorOf(a, b, c);
    double biggest = 0.0;
    for (double v : full)
        biggest = std::max(biggest, std::fabs(v));
    std::size_t first = 1;
    while (first + 1 < full.size() && std::fabs(full[first]) < 1e-9 * biggest)
        ++first;
    g.num.assign(full.begin() + static_cast<long>(first), full.end());
    g.delay = delay * h.ts;
    return g;
}

Eigen::VectorXd initialResponse(const TransferFunction& g, const std::vector<double>& state,
                                double ts, int n) {
    const int np = g.poles();
    if (np < 1 || g.den.empty() || !(ts > 0.0) || n < 0)
        throw std::invalid_argument("initialResponse: needs a model with poles and ts > 0");
    if (static_cast<int>(state.size()) != np)
        throw std::invalid_argument("initialResponse: the state has " +
                                    std::to_string(state.size()) + " entries, the model " +
                                    std::to_string(np) + " poles");
    // In the time unit where A's roots have unit geometric-mean magnitude (conditioning).
    std::vector<double> den = g.den;
    for (double& c : den)
        c /= g.den[0];
    std::vector<double> num = g.num;
    for (double& c : num)
        c /= g.den[0];
    const double t = detail::timeUnitOf(den);
    std::vector<double> an, bn;
    detail::scaleTime(den, num, t, &an, &bn);
    const Eigen::MatrixXd ac = detail::companionMatrix(an);
    Eigen::VectorXd x(np);
    for (int j = 0; j < np; ++j)  // companion order holds s^j w at index np-1-j
        x(np - 1 - j) = state[sz(j)] * std::pow(t, j - np);
    x = Eigen::MatrixXd(-ac * (g.delay / t)).exp() * x;
    const Eigen::MatrixXd phi = Eigen::MatrixXd(ac * (ts / t)).exp();
    Eigen::RowVectorXd c = Eigen::RowVectorXd::Zero(np);
    const int m = static_cast<int>(bn.size()) - 1;
    for (int idx = 0; idx <= m; ++idx)
        if (np - 1 - (m - idx) >= 0)
            c(np - 1 - (m - idx)) = bn[sz(idx)];
    Eigen::VectorXd y(n), next(np);
    for (int k = 0; k < n; ++k) {
        y(k) = c.dot(x);
        next.noalias() = phi * x;
        x.swap(next);
    }
    return y;
}

}  // namespace piezo::ident
