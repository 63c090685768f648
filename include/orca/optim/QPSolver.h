#pragma once

#include <orca/optim/QPSolverImplType.h>
#include <orca/optim/ReturnCode.h>

#include <Eigen/Core>

#include <chrono>
#include <memory>

namespace orca::optim {

class Problem;

/// A QP backend. Each cycle solve() takes the problem as assembled
/// (double-bounded rows, equalities where lbA == ubA, variable bounds) and
/// warm-starts from the previous solution when the sizes have not changed.
/// Infinite bounds are allowed. solve() never throws.
///
/// Each solve is bounded: by an iteration budget (MaxIterationsReached when
/// it runs out) and, if one is set, a time budget (TimeBudgetExceeded). An
/// iteration is the backend's own: a working-set change for eiquadprog,
/// qpOASES and DAQP (eiquadprog reports 0 when the last solution's active
/// set, tried first, is the optimum), an outer (proximal) iteration for
/// ProxQP, whose getIterations() counts its inner ones. qpOASES and DAQP
/// stop at the time budget by themselves, ProxQP is run in rounds of
/// iterations and stopped between two rounds, and eiquadprog, whose
/// iterations cannot be interrupted, is timed and its result refused when
/// late: the budget then bounds what is accepted, and the iteration budget
/// bounds the time.
class QPSolver {
public:
    virtual ~QPSolver() = default;

    /// Throws orca::Error for a backend this build does not have.
    static std::unique_ptr<QPSolver> create(QPSolverImplType type);

    virtual QPSolverImplType getImplType() const = 0;
    /// Solves within the budgets.
    ReturnCode solve(const Problem& problem);
    /// The minimiser of the last solve that converged (also one refused as
    /// late: see TimeBudgetExceeded).
    const Eigen::VectorXd& getPrimalSolution() const { return solution_; }
    /// Iterations the last solve took.
    int getIterations() const { return iterations_; }

    /// Convergence tolerance (primal and dual residuals, absolute).
    void setTolerance(double tolerance) { tolerance_ = tolerance; }
    double getTolerance() const { return tolerance_; }

    /// The most iterations one solve may take (> 0; orca::Error otherwise).
    void setIterationBudget(int iterations);
    int getIterationBudget() const { return iteration_budget_; }
    /// The longest one solve may take, in seconds; 0 (the default) for none.
    void setTimeBudget(double seconds);
    double getTimeBudget() const { return time_budget_; }
    /// How long the last solve took, in seconds.
    double getSolveTime() const { return solve_time_; }

protected:
    /// The backend's solve, within the budgets as far as it can; solve()
    /// checks the time afterwards.
    virtual ReturnCode solveWithinBudget(const Problem& problem) = 0;
    /// Seconds since this solve started.
    double elapsed() const;

    double tolerance_ = 1e-9;
    int iteration_budget_ = 1000;
    double time_budget_ = 0.0;
    Eigen::VectorXd solution_;
    int iterations_ = 0;

private:
    std::chrono::steady_clock::time_point start_;
    double solve_time_ = 0.0;
};

} // namespace orca::optim
