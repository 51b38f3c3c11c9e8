#pragma once
// A small dense linear-program solver (two-phase simplex, Dantzig's rule with Bland's
// rule against cycling): minimize c'x subject to A x <= b, x >= 0. For the few hundred
// rows of a reference-trajectory design, not for large sparse problems.
#include <Eigen/Core>

namespace piezo::control {

struct LinearProgramResult {
    enum class Status { Optimal, Infeasible, Unbounded, IterationLimit };
    Status status = Status::Infeasible;
    Eigen::VectorXd x;
    double objective = 0;
};

LinearProgramResult solveLinearProgram(const Eigen::VectorXd& c, const Eigen::MatrixXd& a,
                                       const Eigen::VectorXd& b);

}  // namespace piezo::control
