#pragma once

#include <orca/optim/QPSolver.h>

#include <Eigen/Core>

#include <memory>

namespace orca::optim {

/// qpOASES (SQProblem, online active set) backend. qpOASES has the same form
/// as the Problem, lb <= x <= ub and lbA <= A x <= ubA (an equality is a row
/// with lbA == ubA), so only the storage changes: H and A are copied into
/// row-major buffers, and infinite bounds are clamped to qpOASES' INFTY.
/// SQProblem, unlike QProblem, accepts a new H and A at each hotstart, which
/// is what a controller needs as the robot moves: the first solve (and any
/// solve after a change of size or a failure) calls init, the others
/// hotstart from the previous active set, which is the warm start; a failed
/// hotstart is retried once with init. getIterations() counts the working-set
/// changes of both calls, tolerance_ is qpOASES' terminationTolerance.
class QPOASESSolver final : public QPSolver {
public:
    QPOASESSolver();
    ~QPOASESSolver() override;

    QPSolverImplType getImplType() const override { return QPSolverImplType::qpOASES; }

private:
    ReturnCode solveWithinBudget(const Problem& problem) override;

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace orca::optim
