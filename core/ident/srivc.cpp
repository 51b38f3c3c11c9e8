// The linear stages of the estimator: variable projection of the numerator (and the
// offset and free response) for a given denominator, the state-variable-filter least
// squares start, and SRIVC.
#include "ident/estimation_detail.h"
#include "math/polynomial.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>

namespace piezo::ident::detail {

namespace {}  // namespace

Model projectNumerator(const Prepared& p, const Structure& s, const Poly& aSec, double tau) {
    const int n = s.poles, m = s.zeros;
    Model out;
    out.a = aSec;
    out.tau = tau;
    const double t = timeUnitOf(aSec);
    Poly an, bn, dummy(sz(m + 1), 1.0);
    scaleTime(aSec, dummy, t, &an, &bn);
    const double tsn = p.ts / t, taun = tau / t;
    const CompanionZoh zoh = discretizeCompanion(an, tsn, taun);
    ZohRunner run(zoh, p.u);
    const bool free = p.freeState();
    // The free response: w-component of e^{Ac (t - tau)} eta, one regressor per state.
    const int base = m + 1 + (p.estimateOffset ? 1 : 0);
    const int k = base + (free ? n : 0);
    Eigen::RowVectorXd r;
    RowMat phiT;
    Mat ac;
    if (free) {
        ac = companionMatrix(an);
        r = (Mat(-ac * taun).exp()).row(n - 1);
        phiT = zoh.phi;
    }
    Mat gram = Mat::Zero(k, k);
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
            if (free) {
                phi.row(i).segment(base, n) = r;
                r = r * phiT;
            }
        }
        gram.noalias() += phi.topRows(rows).transpose() * phi.topRows(rows);
        rhs.noalias() += phi.topRows(rows).transpose() * p.y.segment(k0, rows);
    }
    const Vec theta = solveScaled(gram, rhs);
    if (!theta.allFinite())
        return out;
    Poly bUnit(sz(m + 1));
    for (int idx = 0; idx <= m; ++idx)
        bUnit[sz(idx)] = theta(idx);
    Poly aBack;
    scaleTime(an, bUnit, 1.0 / t, &aBack, &out.b);
    out.c = p.estimateOffset ? theta(m + 1) : 0.0;
    if (free) {
        // B(p) w_free(xi) = w_free(B(Ac) xi): the state whose output transient is eta.
        const Vec eta = theta.segment(base, n);
        const Mat bm = polyOfMatrix(bUnit, ac);
        Vec xi = bm.fullPivLu().solve(eta);
        if (!xi.allFinite())
            xi.setZero();
        out.x0.assign(sz(n), 0.0);
        for (int j = 0; j < n; ++j)  // x-order index n-1-j holds s^j w; back to seconds
            out.x0[sz(j)] = xi(n - 1 - j) * std::pow(t, n - j);
    }
    // |y - phi theta|^2 from the normal equations: good to rounding of |y|^2, enough to rank
    // candidates; the final figures come from a fresh simulation.
    out.cost = std::max(0.0, p.y2 - 2.0 * theta.dot(rhs) + theta.dot(gram * theta));
    return out;
}

std::optional<Poly> svfDenominator(const Prepared& p, const Structure& s, double lambda,
                                   Poly* raw) {
    const int n = s.poles, m = s.zeros;
    const double t = 1.0 / lambda;
    Poly e{1.0};
    for (int i = 0; i < n; ++i)
        e = math::poly::multiply(e, Poly{1.0, 1.0});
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
    if (raw)
        *raw = a;
    return stabilized(a);
}

// Prefilter 1/A, instruments from the noise-free model output; the iterate of lowest
// output-error cost, re-projected for its numerator (and free response). SRIVC itself
// assumes the record starts at rest; with an estimated initial state the projection
// accounts for it.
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
        ZohRunner zRun(discretizeCompanion(math::poly::multiply(an, an), tsn, cur.tau / t), p.u);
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

}  // namespace piezo::ident::detail
