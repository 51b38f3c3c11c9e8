#include "ident/estimator.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

namespace piezo::ident {

std::string Structure::label() const {
    return std::to_string(poles) + "p" + std::to_string(zeros) + "z" + (delay ? "+d" : "");
}

std::string Structure::spec() const {
    return std::to_string(poles) + ":" + std::to_string(zeros) + (delay ? ":d" : "");
}

namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Poly = std::vector<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();

void checkCancel(const EstimationOptions& o) {
    if (o.cancel && o.cancel->load(std::memory_order_relaxed))
        throw Cancelled();
}

std::size_t sz(int i) {
    return static_cast<std::size_t>(i);
}

Poly polyMul(const Poly& a, const Poly& b) {
    Poly c(a.size() + b.size() - 1, 0.0);
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t j = 0; j < b.size(); ++j)
            c[i + j] += a[i] * b[j];
    return c;
}

// The time unit in which A's roots have unit geometric-mean magnitude: there the
// coefficients of A, A^2 and the companion states are all of order one.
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

// Coefficients for time measured in units of T seconds (s = s'/T); T -> 1/T undoes it.
// b holds the coefficient of s^(m - idx) at idx, A has degree n.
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

// Mirrors right-half-plane roots into the left half plane, so that a linear estimate can
// serve as a prefilter and as a starting point of the output-error search.
Poly stabilized(const Poly& a) {
    auto roots = polynomialRoots(a);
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
    return changed ? polynomialFromRoots(roots) : a;
}

bool allRootsStable(const Poly& a) {
    for (const auto& r : polynomialRoots(a))
        if (!(r.real() < 0.0))
            return false;
    return true;
}

// Solves R x = r after scaling columns and rows to unit diagonal (regressors of very
// different magnitude); rank-revealing so a redundant regressor cannot blow up.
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

// Samples per block of the streaming passes: the block buffers stay in cache and are
// allocated once per pass, where whole-record matrices cost a page fault per 4 KiB.
constexpr Eigen::Index kBlock = 1024;

// xn = phi x + g1 v1 + g2 v2 for a q x q row-major phi. A compile-time q lets the compiler
// unroll the recursion, which is the one sequential loop of every pass.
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

using RecurseFn = void (*)(int, const double*, const double*, const double*, double, const double*,
                           double, double*);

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

// Runs the ZOH companion of 1/D driven by v (zero before k = 0) one sample at a time.
class ZohRunner {
public:
    ZohRunner(const CompanionZoh& z, const Vec& v)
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
    int order() const { return q_; }
    // The state at the current sample in power order: out[j] = s^j w.
    void state(double* out) const {
        for (int j = 0; j < q_; ++j)
            out[j] = x_[sz(q_ - 1 - j)];
    }
    // u(k ts - delay); at a whole-sample delay the delayed input jumps exactly at the sample
    // and its two one-sided values are averaged.
    double delayedInput() const { return split_ ? uOld_ : 0.5 * (uOld_ + uNew_); }
    void advance() {
        fn_(q_, phi_.data(), x_.data(), gNew_.data(), uNew_, gOld_.data(), split_ ? uOld_ : 0.0,
            xn_.data());
        x_.swap(xn_);
        ++k_;
        load();
    }

private:
    void load() {
        uNew_ = k_ - d_ >= 0 && k_ - d_ < v_.size() ? v_(k_ - d_) : 0.0;
        uOld_ = k_ - d_ - 1 >= 0 && k_ - d_ - 1 < v_.size() ? v_(k_ - d_ - 1) : 0.0;
    }
    int q_;
    const Vec& v_;
    RowMat phi_;
    Vec gNew_, gOld_;
    std::vector<double> x_, xn_;
    Eigen::Index k_ = 0;
    Eigen::Index d_;
    bool split_;
    RecurseFn fn_;
    double uNew_ = 0.0, uOld_ = 0.0;
};

// Filters a sampled continuous signal (y, not held) through s^i / D(s), i = 0..q, assuming
// it is linear between samples (first-order hold).
class FohRunner {
public:
    // Filters v - offset (a shifted copy of a whole record would cost a page fault per 4 KiB).
    FohRunner(const Poly& den, double ts, const Vec& v, double offset = 0.0)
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
    // out[i] = s^i/D v at the current sample, i = 0..q.
    void state(double* out) const {
        double top = v_(k_) - offset_;
        for (int j = 0; j < q_; ++j) {
            out[j] = x_[sz(q_ - 1 - j)];
            top -= den_[sz(q_ - j)] * out[j];
        }
        out[q_] = top;
    }
    void advance() {
        if (k_ + 1 >= v_.size()) {
            ++k_;
            return;
        }
        fn_(q_, phi_.data(), x_.data(), g0_.data(), v_(k_) - offset_, g1_.data(),
            v_(k_ + 1) - v_(k_), xn_.data());
        x_.swap(xn_);
        ++k_;
    }

private:
    int q_;
    Poly den_;
    const Vec& v_;
    double offset_;
    RowMat phi_;
    Vec g0_, g1_;
    std::vector<double> x_, xn_;
    RecurseFn fn_;
    Eigen::Index k_ = 0;
};

// Amplitude-normalized record shared by every stage: u and y relative to their rest levels
// and divided by their largest excursion, so counts in the tens of thousands and unit
// inputs condition the same.
struct Prepared {
    Vec u, y;
    double ts = 0.0;
    double uRest = 0.0, yRest = 0.0, su = 1.0, sy = 1.0;
    double yCentered2 = 0.0;  // |y - mean(y)|^2 in normalized units
    double y2 = 0.0;          // |y|^2 in normalized units
    bool estimateOffset = true;
    double maxDelay = 0.0;  // seconds
};

// A model in normalized amplitude, time in seconds: y = c + B/A e^{-s tau} u.
struct Model {
    Poly a;  // monic, degree n
    Poly b;  // degree m
    double tau = 0.0;
    double c = 0.0;
    double cost = kInf;  // |y - yhat|^2
};

// Given A and the delay, B and the offset enter linearly: their least-squares values are the
// exact output-error optimum for that denominator (variable projection).
Model projectNumerator(const Prepared& p, const Structure& s, const Poly& aSec, double tau) {
    const int n = s.poles, m = s.zeros;
    Model out;
    out.a = aSec;
    out.tau = tau;
    const double t = timeUnitOf(aSec);
    Poly an, bn, dummy(sz(m + 1), 1.0);
    scaleTime(aSec, dummy, t, &an, &bn);
    ZohRunner run(discretizeCompanion(an, p.ts / t, tau / t), p.u);
    const int k = m + 1 + (p.estimateOffset ? 1 : 0);
    Mat r = Mat::Zero(k, k);
    Vec rhs = Vec::Zero(k);
    Mat phi(kBlock, k);
    std::vector<double> st(sz(n));
    const Eigen::Index total = p.y.size();
    for (Eigen::Index k0 = 0; k0 < total; k0 += kBlock) {
        const Eigen::Index rows = std::min(kBlock, total - k0);
        for (Eigen::Index i = 0; i < rows; ++i) {
            run.state(st.data());
            run.advance();
            for (int idx = 0; idx <= m; ++idx)
                phi(i, idx) = st[sz(m - idx)];
            if (p.estimateOffset)
                phi(i, m + 1) = 1.0;
        }
        r.noalias() += phi.topRows(rows).transpose() * phi.topRows(rows);
        rhs.noalias() += phi.topRows(rows).transpose() * p.y.segment(k0, rows);
    }
    const Vec theta = solveScaled(r, rhs);
    if (!theta.allFinite())
        return out;
    Poly bUnit(sz(m + 1));
    for (int idx = 0; idx <= m; ++idx)
        bUnit[sz(idx)] = theta(idx);
    Poly aBack;
    scaleTime(an, bUnit, 1.0 / t, &aBack, &out.b);
    out.c = p.estimateOffset ? theta(m + 1) : 0.0;
    // |y - phi theta|^2 from the normal equations: good to rounding of |y|^2, enough to rank
    // candidates; the final figures come from a fresh simulation.
    out.cost = std::max(0.0, p.y2 - 2.0 * theta.dot(rhs) + theta.dot(r * theta));
    return out;
}

// State-variable-filter least squares with the filter 1/(s + lambda)^n: the linear
// equation-error estimate that starts the search.
std::optional<Poly> svfDenominator(const Prepared& p, const Structure& s, double lambda) {
    const int n = s.poles, m = s.zeros;
    const double t = 1.0 / lambda;
    Poly e{1.0};
    for (int i = 0; i < n; ++i)
        e = polyMul(e, Poly{1.0, 1.0});
    FohRunner yRun(e, p.ts / t, p.y);
    ZohRunner uRun(discretizeCompanion(e, p.ts / t, 0.0), p.u);
    const int k = n + m + 1;
    Mat r = Mat::Zero(k, k);
    Vec rhs = Vec::Zero(k);
    Mat phi(kBlock, k);
    Vec target(kBlock);
    std::vector<double> ys(sz(n + 1)), us(sz(n));
    const Eigen::Index total = p.y.size();
    for (Eigen::Index k0 = 0; k0 < total; k0 += kBlock) {
        const Eigen::Index rows = std::min(kBlock, total - k0);
        for (Eigen::Index i = 0; i < rows; ++i) {
            yRun.state(ys.data());
            uRun.state(us.data());
            yRun.advance();
            uRun.advance();
            for (int a = 1; a <= n; ++a)
                phi(i, a - 1) = -ys[sz(n - a)];
            for (int idx = 0; idx <= m; ++idx)
                phi(i, n + idx) = us[sz(m - idx)];
            target(i) = ys[sz(n)];
        }
        r.noalias() += phi.topRows(rows).transpose() * phi.topRows(rows);
        rhs.noalias() += phi.topRows(rows).transpose() * target.head(rows);
    }
    const Vec theta = solveScaled(r, rhs);
    if (!theta.allFinite())
        return std::nullopt;
    Poly aUnit(sz(n + 1), 1.0), bUnit(sz(m + 1)), a, b;
    for (int i = 1; i <= n; ++i)
        aUnit[sz(i)] = theta(i - 1);
    for (int idx = 0; idx <= m; ++idx)
        bUnit[sz(idx)] = theta(n + idx);
    scaleTime(aUnit, bUnit, 1.0 / t, &a, &b);
    return stabilized(a);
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

// Simplified refined instrumental variables for continuous time (Young): prefilter 1/A,
// instruments from the noise-free model output. Returns the iterate of lowest
// output-error cost, re-projected for its numerator.
Model srivc(const Prepared& p, const Structure& s, Model start, int maxIter,
            const EstimationOptions& opt, int* iterations) {
    const int n = s.poles, m = s.zeros;
    Model best = start;
    Model cur = start;
    double prevCost = kInf;
    for (int it = 0; it < maxIter; ++it) {
        checkCancel(opt);
        const double t = timeUnitOf(cur.a);
        Poly an, bn;
        scaleTime(cur.a, cur.b, t, &an, &bn);
        const double tsn = p.ts / t;
        ZohRunner zRun(discretizeCompanion(polyMul(an, an), tsn, cur.tau / t), p.u);
        FohRunner yRun(an, tsn, p.y, cur.c);
        const Mat xmap = statesOfA(an);
        // Model output xhat = B/A u_d and its filtered derivatives s^i B/A^2 u_d.
        Mat xhatMap = Mat::Zero(n, 2 * n);
        Vec yhatRow = Vec::Zero(2 * n);
        for (int idx = 0; idx <= m; ++idx) {
            const int j = m - idx;
            yhatRow += bn[sz(idx)] * xmap.row(j).transpose();
            for (int i = 0; i < n; ++i)
                xhatMap(i, i + j) += bn[sz(idx)];
        }
        const int k = n + m + 1;
        Mat map(k, 2 * n);
        for (int i = 1; i <= n; ++i)
            map.row(i - 1) = -xhatMap.row(n - i);
        for (int idx = 0; idx <= m; ++idx)
            map.row(n + idx) = xmap.row(m - idx);
        Mat r = Mat::Zero(k, k);
        Vec rhs = Vec::Zero(k);
        RowMat zBlk(kBlock, 2 * n);
        Mat yBlk(kBlock, n + 1);
        std::vector<double> ys(sz(n + 1));
        double cost = 0.0;
        const Eigen::Index total = p.y.size();
        for (Eigen::Index k0 = 0; k0 < total; k0 += kBlock) {
            const Eigen::Index rows = std::min(kBlock, total - k0);
            for (Eigen::Index i = 0; i < rows; ++i) {
                zRun.state(zBlk.row(i).data());
                yRun.state(ys.data());
                zRun.advance();
                yRun.advance();
                for (int c = 0; c <= n; ++c)
                    yBlk(i, c) = ys[sz(c)];
            }
            const auto z = zBlk.topRows(rows);
            const Mat zeta = z * map.transpose();
            Mat phi = zeta;
            for (int i = 1; i <= n; ++i)
                phi.col(i - 1) = -yBlk.col(n - i).head(rows);
            r.noalias() += zeta.transpose() * phi;
            rhs.noalias() += zeta.transpose() * yBlk.col(n).head(rows);
            cost +=
                (p.y.segment(k0, rows) - z * yhatRow - Vec::Constant(rows, cur.c)).squaredNorm();
        }
        cur.cost = cost;
        if (cost < best.cost)
            best = cur;
        // SRIVC only has to bring the search into the optimum's basin; LM finishes it.
        if (it > 0 && cost > prevCost * (1.0 - 1e-5))
            break;
        prevCost = cost;
        const Vec theta = solveScaled(r, rhs);
        if (iterations)
            ++*iterations;
        if (!theta.allFinite())
            break;
        Poly aUnit(sz(n + 1), 1.0), bUnit(sz(m + 1));
        for (int i = 1; i <= n; ++i)
            aUnit[sz(i)] = theta(i - 1);
        for (int idx = 0; idx <= m; ++idx)
            bUnit[sz(idx)] = theta(n + idx);
        double change = 0.0;
        for (int i = 1; i <= n; ++i)
            change = std::max(change,
                              std::fabs(aUnit[sz(i)] - an[sz(i)]) / (std::fabs(an[sz(i)]) + 1e-12));
        Model next = cur;
        scaleTime(aUnit, bUnit, 1.0 / t, &next.a, &next.b);
        next.a = stabilized(next.a);
        cur = next;
        if (change < 1e-7)
            break;
    }
    // The last iterate was never simulated; its projected numerator is the best it can do.
    Model last = projectNumerator(p, s, cur.a, cur.tau);
    if (last.cost < best.cost)
        best = last;
    return best;
}

// What the output-error refinement returns: the model, its iterations and deviations.
struct LmOutcome {
    Model model;
    int iterations = 0;
    std::vector<double> stdev;  // physical, seconds: num, den[1..], delay
    double offsetStd = 0.0;     // normalized amplitude
};

// The output-error problem over B, A, the delay and the offset, in a fixed time unit (the
// starting denominator's); the Jacobian comes from the exact ZOH sensitivity system 1/A^2.
class OutputErrorProblem {
public:
    OutputErrorProblem(const Prepared& p, const Structure& s, double timeUnit)
        : p_(p), s_(s), t_(timeUnit), tsn_(p.ts / timeUnit) {
        count_ = s.zeros + 1 + s.poles + (s.delay ? 1 : 0) + (p.estimateOffset ? 1 : 0);
    }
    int count() const { return count_; }

    Vec pack(const Model& m) const {
        Poly an, bn;
        scaleTime(m.a, m.b, t_, &an, &bn);
        Vec th(count_);
        int k = 0;
        for (double v : bn)
            th(k++) = v;
        for (int i = 1; i <= s_.poles; ++i)
            th(k++) = an[sz(i)];
        if (s_.delay)
            th(k++) = m.tau / t_;
        if (p_.estimateOffset)
            th(k++) = m.c;
        return th;
    }

    Model unpack(const Vec& th) const {
        Poly an(sz(s_.poles + 1), 1.0), bn(sz(s_.zeros + 1));
        int k = 0;
        for (auto& v : bn)
            v = th(k++);
        for (int i = 1; i <= s_.poles; ++i)
            an[sz(i)] = th(k++);
        Model m;
        m.tau = s_.delay ? th(k++) * t_ : 0.0;
        m.c = p_.estimateOffset ? th(k++) : 0.0;
        scaleTime(an, bn, 1.0 / t_, &m.a, &m.b);
        return m;
    }

    // Keeps the delay within [0, maxDelay].
    void project(Vec* th) const {
        if (!s_.delay)
            return;
        const int k = s_.zeros + 1 + s_.poles;
        (*th)(k) = std::clamp((*th)(k), 0.0, p_.maxDelay / t_);
    }

    bool stable(const Vec& th) const {
        Poly an(sz(s_.poles + 1), 1.0);
        for (int i = 1; i <= s_.poles; ++i)
            an[sz(i)] = th(s_.zeros + i);
        return allRootsStable(an);
    }

    double cost(const Vec& th) const {
        Poly an(sz(s_.poles + 1), 1.0);
        const int m = s_.zeros, n = s_.poles;
        for (int i = 1; i <= n; ++i)
            an[sz(i)] = th(m + i);
        const double tau = s_.delay ? th(m + 1 + n) : 0.0;
        const double c = p_.estimateOffset ? th(count_ - 1) : 0.0;
        if (!th.allFinite())
            return kInf;
        ZohRunner run(discretizeCompanion(an, tsn_, tau), p_.u);
        Vec w = Vec::Zero(n);
        for (int idx = 0; idx <= m; ++idx)
            w(m - idx) = th(idx);
        std::vector<double> st(sz(n));
        double sse = 0.0;
        const Eigen::Index total = p_.y.size();
        for (Eigen::Index k = 0; k < total; ++k) {
            run.state(st.data());
            run.advance();
            double yhat = c;
            for (int j = 0; j < n; ++j)
                yhat += w(j) * st[sz(j)];
            const double e = p_.y(k) - yhat;
            sse += e * e;
        }
        return std::isfinite(sse) ? sse : kInf;
    }

    // Gauss-Newton normal equations at th: h = J'J, g = J'r, returns |r|^2.
    double linearize(const Vec& th, Mat* h, Vec* g) const {
        const int m = s_.zeros, n = s_.poles;
        Poly an(sz(n + 1), 1.0);
        for (int i = 1; i <= n; ++i)
            an[sz(i)] = th(m + i);
        const double tau = s_.delay ? th(m + 1 + n) : 0.0;
        const double c = p_.estimateOffset ? th(count_ - 1) : 0.0;
        ZohRunner run(discretizeCompanion(polyMul(an, an), tsn_, tau), p_.u);
        const Mat xmap = statesOfA(an);
        Mat map = Mat::Zero(count_, 2 * n);
        Vec yRow = Vec::Zero(2 * n);
        double udInDelayColumn = 0.0;
        for (int idx = 0; idx <= m; ++idx) {
            const int j = m - idx;
            const double bj = th(idx);
            map.row(idx) = xmap.row(j);
            yRow += bj * xmap.row(j).transpose();
            for (int i = 1; i <= n; ++i)
                map(m + i, n - i + j) -= bj;
            if (s_.delay) {
                map.row(m + 1 + n) -= bj * xmap.row(j + 1);
                if (j + 1 == n)
                    udInDelayColumn = -bj;
            }
        }
        // Every Jacobian column and the residual are linear in a_k = (Z_k, u_d, 1, y_k), so
        // one Gram matrix of a_k carries J'J, J'r and |r|^2: the pass costs (2n+3)^2/2 per
        // sample whatever the number of parameters.
        const int q = 2 * n + 3;
        Mat jmap = Mat::Zero(q, count_);
        jmap.topRows(2 * n) = map.transpose();
        if (s_.delay)
            jmap(2 * n, m + 1 + n) = udInDelayColumn;
        if (p_.estimateOffset)
            jmap(2 * n + 1, count_ - 1) = 1.0;
        Vec wr = Vec::Zero(q);
        wr.head(2 * n) = -yRow;
        wr(2 * n + 1) = -c;
        wr(2 * n + 2) = 1.0;
        Mat gram = Mat::Zero(q, q);
        RowMat aBlk(kBlock, q);
        const Eigen::Index total = p_.y.size();
        for (Eigen::Index k0 = 0; k0 < total; k0 += kBlock) {
            const Eigen::Index rows = std::min(kBlock, total - k0);
            for (Eigen::Index i = 0; i < rows; ++i) {
                double* row = aBlk.row(i).data();
                run.state(row);
                row[2 * n] = run.delayedInput();
                row[2 * n + 1] = 1.0;
                row[2 * n + 2] = p_.y(k0 + i);
                run.advance();
            }
            gram.selfadjointView<Eigen::Lower>().rankUpdate(aBlk.topRows(rows).transpose());
        }
        gram = gram.selfadjointView<Eigen::Lower>();
        const Vec gw = gram * wr;
        h->noalias() = jmap.transpose() * gram * jmap;
        g->noalias() = jmap.transpose() * gw;
        return std::max(0.0, wr.dot(gw));
    }

    // Standard deviations in physical units (amplitude still normalized) from J'J.
    void deviations(const Mat& h, double sse, std::vector<double>* stdev, double* offsetStd) const {
        const Eigen::Index nSamples = p_.y.size();
        const double sigma2 = sse / std::max<double>(1.0, double(nSamples - count_));
        Vec d(count_);
        for (int i = 0; i < count_; ++i)
            d(i) = h(i, i) > 0.0 ? 1.0 / std::sqrt(h(i, i)) : 0.0;
        const Mat hs = d.asDiagonal() * h * d.asDiagonal();
        Eigen::JacobiSVD<Mat> svd(hs, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Vec sv = svd.singularValues();
        const double tol = sv(0) * 1e-15 * count_;
        Vec inv(sv.size());
        bool singular = false;
        for (Eigen::Index i = 0; i < sv.size(); ++i) {
            inv(i) = sv(i) > tol ? 1.0 / sv(i) : 0.0;
            singular = singular || sv(i) <= tol;
        }
        const Mat cov = d.asDiagonal() *
                        (svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose()) *
                        d.asDiagonal() * sigma2;
        const int m = s_.zeros, n = s_.poles;
        stdev->clear();
        auto sd = [&](int i) {
            return singular && d(i) == 0.0 ? std::numeric_limits<double>::infinity()
                                           : std::sqrt(std::max(0.0, cov(i, i)));
        };
        for (int idx = 0; idx <= m; ++idx)
            stdev->push_back(sd(idx) * std::pow(t_, (m - idx) - n));
        for (int i = 1; i <= n; ++i)
            stdev->push_back(sd(m + i) * std::pow(t_, -i));
        if (s_.delay)
            stdev->push_back(sd(m + 1 + n) * t_);
        *offsetStd = p_.estimateOffset ? sd(count_ - 1) : 0.0;
    }

private:
    const Prepared& p_;
    Structure s_;
    double t_;
    double tsn_;
    int count_ = 0;
};

LmOutcome levenbergMarquardt(const Prepared& p, const Structure& s, const Model& start,
                             const EstimationOptions& opt) {
    OutputErrorProblem prob(p, s, timeUnitOf(start.a));
    Vec th = prob.pack(start);
    prob.project(&th);
    const int k = prob.count();
    Mat h(k, k);
    Vec g(k);
    prob.linearize(th, &h, &g);
    // Costs are compared only with costs from the same simulation: the sensitivity pass
    // rounds differently and would let noise-level "improvements" through.
    double f = prob.cost(th);
    LmOutcome out;
    if (!std::isfinite(f)) {
        out.model = start;
        return out;
    }
    // A fit this close to exact (fit % = 100 - 1e-9) is at the rounding floor of the
    // simulation.
    const double floor = 1e-22 * std::max(p.yCentered2, 1e-300);
    double mu = 1e-4;
    int it = 0;
    double recent[3] = {kInf, kInf, kInf};  // the last three relative drops
    const double oneSigma = 1.0 / double(p.y.size());
    for (; it < opt.maxIterations && f > floor; ++it) {
        checkCancel(opt);
        bool accepted = false;
        Vec next;
        double fNext = f;
        for (int tries = 0; tries < 12 && !accepted; ++tries) {
            Mat a = h;
            for (int i = 0; i < k; ++i)
                a(i, i) += mu * std::max(h(i, i), 1e-30);
            const Vec delta = solveScaled(a, g);
            next = th + delta;
            prob.project(&next);
            if (!next.allFinite() || (opt.enforceStability && !prob.stable(next))) {
                mu *= 4.0;
                continue;
            }
            fNext = prob.cost(next);
            if (fNext < f) {
                accepted = true;
                mu = std::max(mu / 5.0, 1e-12);
            } else {
                mu *= 4.0;
            }
        }
        if (!accepted)
            break;
        double step = 0.0;
        for (int i = 0; i < k; ++i)
            step = std::max(step, std::fabs(next(i) - th(i)) / (std::fabs(th(i)) + 1e-9));
        const double drop = (f - fNext) / f;
        th = next;
        f = fNext;
        prob.linearize(th, &h, &g);
        // Moving one parameter by one standard deviation changes the cost by about f / N.
        // A step worth less than 1% of that, or three worth less than that together, is
        // noise-level progress: over-parameterized structures (near pole-zero
        // cancellations) would otherwise creep along their flat valleys for ever.
        recent[it % 3] = drop;
        if (drop < 0.01 * oneSigma || recent[0] + recent[1] + recent[2] < oneSigma ||
            step < 1e-10) {
            ++it;
            break;
        }
    }
    out.model = prob.unpack(th);
    out.model.cost = f;
    out.iterations = it;
    prob.deviations(h, f, &out.stdev, &out.offsetStd);
    return out;
}

// A coarser copy of the record for the starting-value searches: u averaged over each block
// of `stride` samples (what a held input delivers to a slow filter), y sampled at the
// block's start, so the copy keeps the ZOH convention.
Prepared decimated(const Prepared& p, int stride) {
    Prepared d;
    d.uRest = p.uRest;
    d.yRest = p.yRest;
    d.su = p.su;
    d.sy = p.sy;
    d.estimateOffset = p.estimateOffset;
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

Prepared prepare(const IdentData& data, const Structure& s, const EstimationOptions& opt) {
    const Eigen::Index n = data.u.size();
    if (data.y.size() != n)
        throw std::invalid_argument("u and y have different lengths (" + std::to_string(n) +
                                    " and " + std::to_string(data.y.size()) + " samples)");
    if (!(data.ts > 0.0) || !std::isfinite(data.ts))
        throw std::invalid_argument("the sample time must be a positive number of seconds");
    if (s.poles < 1 || s.poles > 6 || s.zeros < 0 || s.zeros >= s.poles)
        throw std::invalid_argument("structure " + s.spec() +
                                    " is not supported: 1 to 6 poles and fewer zeros than poles");
    const int params = s.parameterCount() + (opt.offset == OffsetMode::Estimate ? 1 : 0);
    if (n < params + 2)
        throw std::invalid_argument(std::to_string(n) + " samples are too few for the " +
                                    std::to_string(params) + " parameters of structure " +
                                    s.spec());
    if (!data.u.allFinite() || !data.y.allFinite())
        throw std::invalid_argument("u or y contains NaN or Inf");
    Prepared p;
    p.ts = data.ts;
    p.uRest = data.u(0);
    const int window = preStepSamples(data.u);
    p.yRest = data.y.head(window).mean();
    p.su = (data.u.array() - p.uRest).abs().maxCoeff();
    if (!(p.su > 0.0))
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

}  // namespace

int preStepSamples(const Eigen::VectorXd& u) {
    if (u.size() == 0)
        return 1;
    const double range = u.maxCoeff() - u.minCoeff();
    const double tol = 1e-9 * (range > 0.0 ? range : 1.0);
    Eigen::Index k = 1;
    while (k < u.size() && std::fabs(u(k) - u(0)) <= tol)
        ++k;
    return static_cast<int>(k);
}

FitFigures computeFigures(const Eigen::VectorXd& y, const Eigen::VectorXd& yhat, int parameters) {
    FitFigures f;
    const Eigen::Index n = y.size();
    f.samples = static_cast<int>(n);
    f.parameters = parameters;
    if (n == 0 || yhat.size() != n)
        return f;
    const double sse = (y - yhat).squaredNorm();
    const double sst = (y.array() - y.mean()).matrix().squaredNorm();
    f.fitPercent = sst > 0.0 ? 100.0 * (1.0 - std::sqrt(sse / sst)) : (sse == 0.0 ? 100.0 : 0.0);
    const double nn = double(n), d = double(parameters);
    f.mse = sse / nn;
    f.fpe = d < nn ? f.mse * (1.0 + d / nn) / (1.0 - d / nn) : kInf;
    const double logMse = std::log(std::max(f.mse, std::numeric_limits<double>::min()));
    const double gauss = nn * (std::log(2.0 * M_PI) + 1.0);
    f.aic = nn * logMse + 2.0 * d + gauss;
    f.aicc = nn - d - 1.0 > 0.0 ? f.aic + 2.0 * d * (d + 1.0) / (nn - d - 1.0) : kInf;
    f.bic = nn * logMse + d * std::log(nn) + gauss;
    return f;
}

double IdentifiedModel::staticIntercept() const {
    const double k = model.dcGain();
    if (!std::isfinite(k))
        return std::numeric_limits<double>::quiet_NaN();
    return offset - k * inputRest;
}

Eigen::VectorXd IdentifiedModel::simulate(const Eigen::VectorXd& u, double ts) const {
    if (u.size() == 0)
        return {};
    const Eigen::VectorXd du = u.array() - u(0);
    return ident::simulate(model, du, ts, 0.0).array() + offset;
}

IdentifiedModel estimate(const IdentData& data, const Structure& structure,
                         const EstimationOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    const Prepared p = prepare(data, structure, options);
    const Eigen::Index nSamples = p.y.size();
    IdentifiedModel result;
    result.structure = structure;

    // The starting-value searches run on coarser copies of long records: a filter of
    // bandwidth lambda needs only ~20 samples per 1/lambda. Scores on different copies are
    // compared as fractions of their own output variation, which all estimate the same
    // continuous-time misfit.
    const int maxStride = std::max<int>(1, static_cast<int>(nSamples / 2000));
    std::map<int, Prepared> coarse;
    auto record = [&](int stride) -> const Prepared& {
        stride = std::clamp(stride, 1, maxStride);
        if (stride == 1)
            return p;
        auto it = coarse.find(stride);
        if (it == coarse.end())
            it = coarse.emplace(stride, decimated(p, stride)).first;
        return it->second;
    };
    auto strideFor = [&](double seconds) {
        return static_cast<int>(std::min<double>(maxStride, std::floor(seconds / p.ts)));
    };

    // 1. Equation-error starts over a grid of filter bandwidths, judged by the output error.
    Model best;
    double bestScore = kInf;
    const double span = double(nSamples) * p.ts;
    // From the slowest filter up; once two filters in a row are far worse than the best,
    // faster ones only weight the noise more.
    int worse = 0;
    for (double lambda = 1.0 / span; lambda < 0.5 / p.ts && worse < 2; lambda *= 2.5) {
        checkCancel(options);
        const Prepared& rec = record(strideFor(0.05 / lambda));
        const auto a = svfDenominator(rec, structure, lambda);
        if (!a)
            continue;
        const Model m = projectNumerator(rec, structure, *a, 0.0);
        const double score = m.cost / std::max(rec.yCentered2, 1e-300);
        if (score < bestScore) {
            best = m;
            bestScore = score;
        }
        worse = score > 3.0 * bestScore ? worse + 1 : 0;
    }
    if (!std::isfinite(bestScore)) {
        Poly a{1.0};
        for (int i = 0; i < structure.poles; ++i)
            a = polyMul(a, Poly{1.0, 10.0 / span});
        best.a = a;
    }
    // 2. SRIVC from the best start, on the full record.
    best = projectNumerator(p, structure, best.a, 0.0);
    int srivcIt = 0;
    best = srivc(p, structure, best, options.srivcIterations, options, &srivcIt);
    // 3. The delay: a 1-D search over a doubling grid with the denominator held, each delay
    // scored against no delay on a copy fine enough to resolve it; then SRIVC there.
    const Model noDelay = best;
    if (structure.delay) {
        double bestRatio = 1.0, bestDelay = 0.0;
        std::map<int, double> noDelayCost;
        const double maxSamples = p.maxDelay / p.ts;
        for (double samples = 0.25; samples <= maxSamples; samples *= 2.0) {
            checkCancel(options);
            const int stride = std::clamp(strideFor(0.5 * samples * p.ts), 1, maxStride);
            const Prepared& rec = record(stride);
            auto base = noDelayCost.find(stride);
            if (base == noDelayCost.end())
                base =
                    noDelayCost.emplace(stride, projectNumerator(rec, structure, best.a, 0.0).cost)
                        .first;
            const Model m = projectNumerator(rec, structure, best.a, samples * p.ts);
            const double ratio = m.cost / std::max(base->second, 1e-300);
            if (ratio < bestRatio) {
                bestRatio = ratio;
                bestDelay = samples * p.ts;
            }
        }
        if (bestDelay > 0.0) {
            const Model atDelay = projectNumerator(p, structure, best.a, bestDelay);
            if (atDelay.cost < best.cost)
                best = srivc(p, structure, atDelay, options.srivcIterations, options, &srivcIt);
        }
    }
    // 4. Output-error refinement of everything at once.
    LmOutcome lm = levenbergMarquardt(p, structure, best, options);
    if (structure.delay && best.tau > 0.0 && lm.model.cost > noDelay.cost) {
        // The delay grid led into a basin worse than the undelayed start; the structure
        // contains that model (tau = 0), so its optimum must be at least as good.
        LmOutcome fromZero = levenbergMarquardt(p, structure, noDelay, options);
        fromZero.iterations += lm.iterations;
        if (fromZero.model.cost < lm.model.cost)
            lm = std::move(fromZero);
        else
            lm.iterations = fromZero.iterations;
    }

    // LM only accepts steps that lower the exactly simulated cost of its start.
    const Model m = std::isfinite(lm.model.cost) ? lm.model : best;
    TransferFunction g;
    g.den = m.a;
    g.num = m.b;
    for (double& b : g.num)
        b *= p.sy / p.su;
    g.delay = m.tau;
    result.model = g;
    result.offset = p.yRest + p.sy * m.c;
    result.inputRest = p.uRest;
    result.paramStd = lm.stdev;
    for (int idx = 0; idx <= structure.zeros && idx < int(result.paramStd.size()); ++idx)
        result.paramStd[sz(idx)] *= p.sy / p.su;
    result.offsetStd = lm.offsetStd * p.sy;
    result.iterations = lm.iterations;
    result.srivcIterations = srivcIt;
    result.stable = g.isStable();
    result.minimumPhase = g.isMinimumPhase();
    const int d = structure.parameterCount() + (p.estimateOffset ? 1 : 0);
    const Vec yhat = result.simulate(data.u, data.ts);
    result.figures = computeFigures(data.y, yhat, d);
    result.wallMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

FitFigures validate(const IdentifiedModel& model, const IdentData& data, ValidationOffset mode,
                    Eigen::VectorXd* yhatOut) {
    if (data.u.size() != data.y.size() || data.u.size() == 0)
        throw std::invalid_argument("validation data: u and y must have the same, non-zero length");
    if (!(data.ts > 0.0))
        throw std::invalid_argument("validation data: the sample time must be positive");
    const Vec du = data.u.array() - data.u(0);
    Vec yhat = ident::simulate(model.model, du, data.ts, 0.0);
    double level = 0.0;
    if (mode == ValidationOffset::Refit) {
        level = (data.y - yhat).mean();
    } else {
        level = model.model.dcGain() * data.u(0) + model.staticIntercept();
        if (!std::isfinite(level))
            level = model.offset;
    }
    yhat.array() += level;
    const int d =
        model.figures.parameters > 0 ? model.figures.parameters : model.structure.parameterCount();
    if (yhatOut)
        *yhatOut = yhat;
    return computeFigures(data.y, yhat, d);
}

}  // namespace piezo::ident
