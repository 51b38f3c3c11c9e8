#include "control/linear_program.h"

#include <cmath>
#include <limits>
#include <vector>

namespace piezo::control {

namespace {

constexpr double kEps = 1e-9;

// Tableau: rows 0..m-1 constraints, row m the objective (reduced costs), last column the
// right-hand side. basis[i] is the column basic in row i.
struct Tableau {
    Eigen::MatrixXd t;
    std::vector<int> basis;
    int m = 0, cols = 0;

    void pivot(int row, int col) {
        t.row(row) /= t(row, col);
        for (int i = 0; i <= m; ++i)
            if (i != row && t(i, col) != 0.0)
                t.row(i) -= t(i, col) * t.row(row);
        basis[static_cast<std::size_t>(row)] = col;
    }

    // Runs the simplex on the objective row over the allowed columns [0, allowed).
    LinearProgramResult::Status run(int allowed, int maxIterations) {
        int iterations = 0;
        int degenerate = 0;
        while (iterations++ < maxIterations) {
            const bool bland = degenerate > 50;
            int col = -1;
            double best = -kEps;
            for (int j = 0; j < allowed; ++j) {
                const double r = t(m, j);
                if (r < best) {
                    col = j;
                    best = r;
                    if (bland)
                        break;
                }
            }
            if (col < 0)
                return LinearProgramResult::Status::Optimal;
            int row = -1;
            double ratio = std::numeric_limits<double>::infinity();
            for (int i = 0; i < m; ++i) {
                const double a = t(i, col);
                if (a > kEps) {
                    const double q = t(i, cols) / a;
                    if (q < ratio - kEps || (q < ratio + kEps && row >= 0 &&
                                             basis[static_cast<std::size_t>(i)] <
                                                 basis[static_cast<std::size_t>(row)])) {
                        ratio = q;
                        row = i;
                    }
                }
            }
            if (row < 0)
                return LinearProgramResult::Status::Unbounded;
            degenerate = ratio < kEps ? degenerate + 1 : 0;
            pivot(row, col);
        }
        return LinearProgramResult::Status::IterationLimit;
    }
};

}  // namespace

LinearProgramResult solveLinearProgram(const Eigen::VectorXd& c, const Eigen::MatrixXd& a,
                                       const Eigen::VectorXd& b) {
    LinearProgramResult result;
    const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
    std::vector<int> negative;
    for (int i = 0; i < m; ++i)
        if (b(i) < 0)
            negative.push_back(i);
    const int artificials = static_cast<int>(negative.size());
    // Columns: x (n), slacks (m), artificials; then the right-hand side.
    Tableau tab;
    tab.m = m;
    tab.cols = n + m + artificials;
    tab.t = Eigen::MatrixXd::Zero(m + 1, tab.cols + 1);
    tab.basis.assign(static_cast<std::size_t>(m), -1);
    for (int i = 0; i < m; ++i) {
        tab.t.block(i, 0, 1, n) = a.row(i);
        tab.t(i, n + i) = 1.0;
        tab.t(i, tab.cols) = b(i);
        tab.basis[static_cast<std::size_t>(i)] = n + i;
    }
    for (int k = 0; k < artificials; ++k) {
        const int i = negative[static_cast<std::size_t>(k)];
        tab.t.row(i) *= -1.0;
        tab.t(i, n + m + k) = 1.0;
        tab.basis[static_cast<std::size_t>(i)] = n + m + k;
    }
    const int maxIterations = 50 * (m + n + 10);
    if (artificials > 0) {
        // Phase 1: minimize the sum of the artificials.
        for (int k = 0; k < artificials; ++k)
            tab.t.row(m) -= tab.t.row(negative[static_cast<std::size_t>(k)]);
        for (int k = 0; k < artificials; ++k)
            tab.t(m, n + m + k) = 0.0;
        const auto s = tab.run(tab.cols, maxIterations);
        if (s == LinearProgramResult::Status::IterationLimit) {
            result.status = s;
            return result;
        }
        if (-tab.t(m, tab.cols) > 1e-7 * (1.0 + b.cwiseAbs().maxCoeff())) {
            result.status = LinearProgramResult::Status::Infeasible;
            return result;
        }
        // Drive artificials out of the basis where a real column can replace them.
        for (int i = 0; i < m; ++i) {
            if (tab.basis[static_cast<std::size_t>(i)] < n + m)
                continue;
            for (int j = 0; j < n + m; ++j)
                if (std::abs(tab.t(i, j)) > kEps) {
                    tab.pivot(i, j);
                    break;
                }
        }
    }
    // Phase 2: the objective in terms of the non-basic columns; artificials never enter.
    tab.t.row(m).setZero();
    tab.t.block(m, 0, 1, n) = c.transpose();
    for (int i = 0; i < m; ++i) {
        const int j = tab.basis[static_cast<std::size_t>(i)];
        if (j < n && c(j) != 0.0)
            tab.t.row(m) -= c(j) * tab.t.row(i);
    }
    result.status = tab.run(n + m, maxIterations);
    if (result.status != LinearProgramResult::Status::Optimal)
        return result;
    result.x = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < m; ++i) {
        const int j = tab.basis[static_cast<std::size_t>(i)];
        if (j < n)
            result.x(j) = tab.t(i, tab.cols);
    }
    result.objective = c.dot(result.x);
    return result;
}

}  // namespace piezo::control
