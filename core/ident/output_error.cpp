// The output-error refinement: Levenberg-Marquardt over B, A, the delay, the offset and
// (with an estimated initial condition) the initial state, on the exact ZOH simulation,
// with the Jacobian from the sensitivity system 1/A^2.
#include "ident/estimation_detail.h"
#include "math/polynomial.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>

namespace piezo::ident::detail {

namespace {

// The output-error problem in a fixed time unit (the starting denominator's). Parameters:
// b (highest power first), a_1..a_n, the delay, the offset, then the initial state xi of
// w = u/A at t = tau in companion order (s^{n-1} w first), when it is estimated. With xi
// given at tau, the whole response (forced and free) moves with the delay, so the delay
// sensitivity stays -s yhat.
class OutputErrorProblem {
public:
    OutputErrorProblem(const Prepared& p, const Structure& s, double timeUnit)
        : p_(p), s_(s), t_(timeUnit), tsn_(p.ts / timeUnit), free_(p.freeState()) {
        delayIndex_ = s.zeros + 1 + s.poles;
        offsetIndex_ = delayIndex_ + (s.delay ? 1 : 0);
        stateIndex_ = offsetIndex_ + (p.estimateOffset ? 1 : 0);
        count_ = stateIndex_ + (free_ ? s.poles : 0);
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
        if (free_) {
            const int n = s_.poles;
            for (int i = 0; i < n; ++i) {
                const int j = n - 1 - i;  // power of s at companion index i
                const double v = sz(j) < m.x0.size() ? m.x0[sz(j)] : 0.0;
                th(k++) = v * std::pow(t_, j - n);
            }
        }
        return th;
    }

    Model unpack(const Vec& th) const {
        const int n = s_.poles;
        Poly an(sz(n + 1), 1.0), bn(sz(s_.zeros + 1));
        int k = 0;
        for (auto& v : bn)
            v = th(k++);
        for (int i = 1; i <= n; ++i)
            an[sz(i)] = th(k++);
        Model m;
        m.tau = s_.delay ? th(k++) * t_ : 0.0;
        m.c = p_.estimateOffset ? th(k++) : 0.0;
        if (free_) {
            m.x0.assign(sz(n), 0.0);
            for (int i = 0; i < n; ++i) {
                const int j = n - 1 - i;
                m.x0[sz(j)] = th(k++) * std::pow(t_, n - j);
            }
        }
        scaleTime(an, bn, 1.0 / t_, &m.a, &m.b);
        return m;
    }

    // Keeps the delay within [0, maxDelay].
    void project(Vec* th) const {
        if (!s_.delay)
            return;
        (*th)(delayIndex_) = std::clamp((*th)(delayIndex_), 0.0, p_.maxDelay / t_);
    }

    bool stable(const Vec& th) const { return allRootsStable(denominator(th)); }

    double cost(const Vec& th) const {
        if (!th.allFinite())
            return kInf;
        const int m = s_.zeros, n = s_.poles;
        const Poly an = denominator(th);
        const double tau = s_.delay ? th(delayIndex_) : 0.0;
        const double c = p_.estimateOffset ? th(offsetIndex_) : 0.0;
        ZohRunner run(discretizeCompanion(an, tsn_, tau), p_.u);
        if (free_) {
            const Mat back = Mat(-companionMatrix(an) * tau).exp();
            run.setState(back * th.segment(stateIndex_, n));
        }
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
        const Poly an = denominator(th);
        const double tau = s_.delay ? th(delayIndex_) : 0.0;
        const double c = p_.estimateOffset ? th(offsetIndex_) : 0.0;
        const Poly a2 = math::poly::multiply(an, an);
        ZohRunner run(discretizeCompanion(a2, tsn_, tau), p_.u);
        // With a free state: v = w/A has zero state at tau and A^2 v = 0 before the input
        // arrives, so the 1/A^2 pass starts from e^{-A2 tau} z_tau; rho = c_B e^{Ac(t-tau)}
        // carries the state's own sensitivities.
        Eigen::RowVectorXd rho;
        RowMat phi1;
        if (free_) {
            Vec xi = th.segment(stateIndex_, n);
            std::vector<double> v(sz(2 * n), 0.0);  // power order, v^(j)(tau)
            for (int j = n; j < 2 * n; ++j) {
                double acc = xi(n - 1 - (j - n));
                for (int i = 1; i <= n; ++i)
                    acc -= an[sz(i)] * v[sz(j - i)];
                v[sz(j)] = acc;
            }
            Vec z(2 * n);
            for (int j = 0; j < 2 * n; ++j)
                z(2 * n - 1 - j) = v[sz(j)];
            run.setState(Mat(-companionMatrix(a2) * tau).exp() * z);
            Eigen::RowVectorXd cb = Eigen::RowVectorXd::Zero(n);
            for (int idx = 0; idx <= m; ++idx)
                cb(n - 1 - (m - idx)) = th(idx);
            const Mat ac = companionMatrix(an);
            rho = cb * Mat(-ac * tau).exp();
            phi1 = Mat((ac * tsn_).exp());
        }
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
                map.row(delayIndex_) -= bj * xmap.row(j + 1);
                if (j + 1 == n)
                    udInDelayColumn = -bj;
            }
        }
        // Every Jacobian column and the residual are linear in a_k = (Z_k, u_d, 1, y_k[,
        // rho_k]), so one Gram matrix of a_k carries J'J, J'r and |r|^2: the pass costs
        // q^2/2 per sample whatever the number of parameters.
        const int q = 2 * n + 3 + (free_ ? n : 0);
        Mat jmap = Mat::Zero(q, count_);
        jmap.topRows(2 * n) = map.transpose();
        if (s_.delay)
            jmap(2 * n, delayIndex_) = udInDelayColumn;
        if (p_.estimateOffset)
            jmap(2 * n + 1, offsetIndex_) = 1.0;
        if (free_)
            for (int i = 0; i < n; ++i)
                jmap(2 * n + 3 + i, stateIndex_ + i) = 1.0;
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
                if (free_) {
                    for (int j = 0; j < n; ++j)
                        row[2 * n + 3 + j] = rho(j);
                    rho = rho * phi1;
                }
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

    // Standard deviations in physical time (amplitude still normalized) from J'J.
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
            stdev->push_back(sd(delayIndex_) * t_);
        *offsetStd = p_.estimateOffset ? sd(offsetIndex_) : 0.0;
    }

private:
    Poly denominator(const Vec& th) const {
        Poly an(sz(s_.poles + 1), 1.0);
        for (int i = 1; i <= s_.poles; ++i)
            an[sz(i)] = th(s_.zeros + i);
        return an;
    }

    const Prepared& p_;
    Structure s_;
    double t_;
    double tsn_;
    bool free_;
    int delayIndex_ = 0, offsetIndex_ = 0, stateIndex_ = 0;
    int count_ = 0;
};

}  // namespace

LmOutcome levenbergMarquardt(const Prepared& p, const Structure& s, const Model& start,
                             const EstimationOptions& opt, int maxIterations) {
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
    bool converged = false;
    for (; it < maxIterations && f > floor; ++it) {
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
        if (!accepted) {
            converged = true;  // no direction lowers the cost: a (local) minimum
            break;
        }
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
            converged = true;
            break;
        }
    }
    out.converged = converged || !(f > floor);
    out.model = prob.unpack(th);
    out.model.cost = f;
    out.iterations = it;
    prob.deviations(h, f, &out.stdev, &out.offsetStd);
    return out;
}

}  // namespace piezo::ident::detail
