// Continuous-time building blocks of the estimator: time-unit scaling, root mirroring,
// scaled solves, the streaming ZOH/FOH filters, and the normalized record.
#include "ident/estimation_detail.h"
#include "math/polynomial.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <complex>

namespace piezo::ident::detail {

void checkCancel(const EstimationOptions& o) {
    if (o.cancel && o.cancel->load(std::memory_order_relaxed))
        throw Cancelled();
}

double timeUnitOf(const Poly& a) {
    const int n = static_cast<int>(a.size()) - 1;
    for (int i = n; i >= 1; --i) {
        const double c = std::fabs(a[sz(i)]);
        if (c > 0.0 && std::isfinite(c)) {
            const double t = std::pow(c, -1.0 / i);
            if (std::isfinite(t) && t > 0.0)
                return t;
        }
    }
    return 1.0;
}

void scaleTime(const Poly& a, const Poly& b, double t, Poly* as, Poly* bs) {
    const int n = static_cast<int>(a.size()) - 1;
    const int m = static_cast<int>(b.size()) - 1;
    as->resize(a.size());
    bs->resize(b.size());
    for (int i = 0; i <= n; ++i)
        (*as)[sz(i)] = a[sz(i)] * std::pow(t, i);
    for (int idx = 0; idx <= m; ++idx)
        (*bs)[sz(idx)] = b[sz(idx)] * std::pow(t, n - (m - idx));
}

Poly stabilized(const Poly& a) {
    auto roots = math::polynomialRoots(a);
    double scale = 0.0;
    int count = 0;
    for (const auto& r : roots)
        if (std::abs(r) > 0.0) {
            scale += std::log(std::abs(r));
            ++count;
        }
    scale = count ? std::exp(scale / count) : 1.0;
    bool changed = false;
    for (auto& r : roots) {
        if (r.real() < 0.0)
            continue;
        const double re = std::max(std::fabs(r.real()), 1e-3 * std::max(std::abs(r), scale));
        r = {-re, r.imag()};
        changed = true;
    }
    return changed ? math::polynomialFromRoots(roots) : a;
}

bool allRootsStable(const Poly& a) {
    for (const auto& r : math::polynomialRoots(a))
        if (!(r.real() < 0.0))
            return false;
    return true;
}

Vec solveScaled(const Mat& r, const Vec& rhs) {
    const Eigen::Index p = r.rows();
    Vec d(p);
    for (Eigen::Index i = 0; i < p; ++i) {
        const double v = std::fabs(r(i, i));
        d(i) = v > 0.0 && std::isfinite(v) ? 1.0 / std::sqrt(v) : 1.0;
    }
    const Mat rs = d.asDiagonal() * r * d.asDiagonal();
    const Vec x = rs.colPivHouseholderQr().solve(d.asDiagonal() * rhs);
    return d.asDiagonal() * x;
}

Mat companionMatrix(const Poly& a) {
    const int n = static_cast<int>(a.size()) - 1;
    Mat m = Mat::Zero(n, n);
    for (int i = 0; i < n; ++i)
        m(0, i) = -a[sz(i + 1)] / a[0];
    for (int i = 1; i < n; ++i)
        m(i, i - 1) = 1.0;
    return m;
}

Mat polyOfMatrix(const Poly& b, const Mat& m) {
    const Eigen::Index n = m.rows();
    Mat acc = Mat::Zero(n, n);
    // Horner: b[0] M^deg + ... + b[deg].
    for (double c : b)
        acc = acc * m + c * Mat::Identity(n, n);
    return acc;
}

bool sameRoots(const Poly& a, const Poly& b, double relTol) {
    if (a.size() != b.size())
        return false;
    auto sorted = [](const Poly& p) {
        auto r = math::polynomialRoots(p);
        std::sort(r.begin(), r.end(), [](const auto& x, const auto& y) {
            return std::abs(x) != std::abs(y) ? std::abs(x) < std::abs(y) : x.imag() < y.imag();
        });
        return r;
    };
    const auto ra = sorted(a), rb = sorted(b);
    for (std::size_t i = 0; i < ra.size(); ++i)
        if (std::abs(ra[i] - rb[i]) > relTol * std::max(std::abs(ra[i]), 1e-300))
            return false;
    return true;
}

namespace {

// A compile-time q lets the compiler unroll the recursion, which is the one sequential
// loop of every pass.
template <int Q>
void recurse(int q, const double* phi, const double* x, const double* g1, double v1,
             const double* g2, double v2, double* xn) {
    const int n = Q > 0 ? Q : q;
    for (int r = 0; r < n; ++r) {
        const double* pr = phi + r * n;
        double acc = g1[r] * v1 + g2[r] * v2;
        for (int c = 0; c < n; ++c)
            acc += pr[c] * x[c];
        xn[r] = acc;
    }
}

}  // namespace

RecurseFn recurseFor(int q) {
    switch (q) {
        case 1:
            return recurse<1>;
        case 2:
            return recurse<2>;
        case 3:
            return recurse<3>;
        case 4:
            return recurse<4>;
        case 5:
            return recurse<5>;
        case 6:
            return recurse<6>;
        case 7:
            return recurse<7>;
        case 8:
            return recurse<8>;
        case 9:
            return recurse<9>;
        case 10:
            return recurse<10>;
        case 11:
            return recurse<11>;
        case 12:
            return recurse<12>;
        default:
            return recurse<0>;
    }
}

ZohRunner::ZohRunner(const CompanionZoh& z, const Vec& v)
    : q_(static_cast<int>(z.phi.rows())),
      v_(v),
      phi_(z.phi),
      gNew_(z.gNew),
      gOld_(z.gOld),
      x_(sz(q_), 0.0),
      xn_(sz(q_), 0.0),
      d_(z.wholeSamples),
      split_(z.fraction > 0.0),
      fn_(recurseFor(q_)) {
    load();
}

void ZohRunner::setState(const Vec& x) {
    for (int i = 0; i < q_ && i < x.size(); ++i)
        x_[sz(i)] = x(i);
}

FohRunner::FohRunner(const Poly& den, double ts, const Vec& v, double offset)
    : q_(static_cast<int>(den.size()) - 1),
      den_(den),
      v_(v),
      offset_(offset),
      x_(sz(q_), 0.0),
      xn_(sz(q_), 0.0),
      fn_(recurseFor(q_)) {
    Mat m = Mat::Zero(q_ + 2, q_ + 2);
    for (int i = 0; i < q_; ++i)
        m(0, i) = -den[sz(i + 1)];
    for (int i = 1; i < q_; ++i)
        m(i, i - 1) = 1.0;
    m(0, q_) = 1.0;
    m(q_, q_ + 1) = 1.0;
    const Mat e = (m * ts).exp();
    phi_ = e.topLeftCorner(q_, q_);
    g0_ = e.block(0, q_, q_, 1);
    g1_ = e.block(0, q_ + 1, q_, 1) / ts;
}

Prepared decimated(const Prepared& p, int stride) {
    Prepared d;
    d.uRest = p.uRest;
    d.yRest = p.yRest;
    d.su = p.su;
    d.sy = p.sy;
    d.estimateOffset = p.estimateOffset;
    d.initial = p.initial;
    d.maxDelay = p.maxDelay;
    const Eigen::Index n = p.y.size() / stride;
    d.u.resize(n);
    d.y.resize(n);
    for (Eigen::Index j = 0; j < n; ++j) {
        d.u(j) = p.u.segment(j * stride, stride).mean();
        d.y(j) = p.y(j * stride);
    }
    d.ts = p.ts * stride;
    d.yCentered2 = (d.y.array() - d.y.mean()).matrix().squaredNorm();
    d.y2 = d.y.squaredNorm();
    return d;
}

Prepared prepare(const IdentData& data, const Structure& s, const EstimationOptions& opt,
                 InitialCondition initial) {
    const Eigen::Index n = data.u.size();
    if (data.y.size() != n)
        throw std::invalid_argument("u and y have different lengths (" + std::to_string(n) +
                                    " and " + std::to_string(data.y.size()) + " samples)");
    if (!(data.ts > 0.0) || !std::isfinite(data.ts))
        throw std::invalid_argument("the sample time must be a positive number of seconds");
    if (s.poles < 1 || s.poles > 6 || s.zeros < 0 || s.zeros >= s.poles)
        throw std::invalid_argument("structure " + s.spec() +
                                    " is not supported: 1 to 6 poles and fewer zeros than poles");
    const int params = s.parameterCount() + (opt.offset == OffsetMode::Estimate ? 1 : 0) +
                       (initial == InitialCondition::Estimate ? s.poles : 0);
    if (n < params + 2)
        throw std::invalid_argument(std::to_string(n) + " samples are too few for the " +
                                    std::to_string(params) + " parameters of structure " +
                                    s.spec());
    if (!data.u.allFinite() || !data.y.allFinite())
        throw std::invalid_argument("u or y contains NaN or Inf");
    Prepared p;
    p.ts = data.ts;
    p.initial = initial;
    // At rest with u = 0 before the record (Zero), the output at rest is y[0] (a strictly
    // proper model does not move at t = 0); otherwise the rest level is that of u[0].
    const bool zero = initial == InitialCondition::Zero;
    p.uRest = zero ? 0.0 : data.u(0);
    const int window = preStepSamples(data.u);
    p.yRest = zero ? data.y(0) : data.y.head(window).mean();
    p.su = (data.u.array() - p.uRest).abs().maxCoeff();
    if (!((data.u.array() - data.u(0)).abs().maxCoeff() > 0.0) && !(zero && p.su > 0.0))
        throw std::invalid_argument("the input never changes: there is nothing to identify");
    p.sy = (data.y.array() - p.yRest).abs().maxCoeff();
    if (!(p.sy > 0.0))
        p.sy = 1.0;
    p.u = (data.u.array() - p.uRest) / p.su;
    p.y = (data.y.array() - p.yRest) / p.sy;
    p.yCentered2 = (p.y.array() - p.y.mean()).matrix().squaredNorm();
    p.y2 = p.y.squaredNorm();
    p.estimateOffset = opt.offset == OffsetMode::Estimate;
    p.maxDelay = opt.maxDelaySeconds >= 0.0 ? opt.maxDelaySeconds : 0.1 * double(n) * data.ts;
    return p;
}

// Maps the 2n states Z_j = s^j/A^2 u_d to x_j = s^j/A u_d (j = 0..n-1) and x_n, whose
// u_d coefficient is 1 and not in the matrix.
Mat statesOfA(const Poly& a) {
    const int n = static_cast<int>(a.size()) - 1;
    Mat xmap = Mat::Zero(n + 1, 2 * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i <= n; ++i)
            xmap(j, n - i + j) += a[sz(i)];
    for (int i = 1; i <= n; ++i)
        xmap.row(n) -= a[sz(i)] * xmap.row(n - i);
    return xmap;
}

}  // namespace piezo::ident::detail
