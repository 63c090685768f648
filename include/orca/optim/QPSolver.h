#pragma once

#include <orca/optim/QPSolverImplType.h>
#include <orca/optim/ReturnCode.h>

#include <Eigen/Core>

#include <memory>

namespace orca::optim {

class Problem;

/// A QP backend. Each cycle solve() takes the problem as assembled
/// (double-bounded rows, equalities where lbA == ubA, variable bounds) and
/// warm-starts from the previous solution when the sizes have not changed.
/// Infinite bounds are allowed. solve() never throws.
class QPSolver {
public:
    virtual ~QPSolver() = default;

    /// Throws orca::Error for a backend this build does not have.
    static std::unique_ptr<QPSolver> create(QPSolverImplType type);

    virtual QPSolverImplType getImplType() const = 0;
    virtual ReturnCode solve(const Problem& problem) = 0;
    /// The minimiser of the last successful solve.
    const Eigen::VectorXd& getPrimalSolution() const { return solution_; }
    /// Iterations the last solve took.
    int getIterations() const { return iterations_; }

    /// Convergence tolerance (primal and dual residuals, absolute).
    void setTolerance(double tolerance) { tolerance_ = tolerance; }
    double getTolerance() const { return tolerance_; }

protected:
    double tolerance_ = 1e-9;
    Eigen::VectorXd solution_;
    int iterations_ = 0;
};

} // namespace orca::optim
