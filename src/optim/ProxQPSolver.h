#pragma once

#include <orca/optim/QPSolver.h>

#include <Eigen/Core>

#include <memory>

namespace orca::optim {

/// ProxQP (dense) backend. ProxQP takes equalities A x = b apart from
/// inequalities l <= C x <= u, so the rows with lbA == ubA are moved to A.
/// The solver object is kept while the sizes stay the same, and each solve
/// starts from the previous primal-dual solution.
class ProxQPSolver final : public QPSolver {
public:
    ProxQPSolver();
    ~ProxQPSolver() override;

    QPSolverImplType getImplType() const override { return QPSolverImplType::proxqp; }

private:
    ReturnCode solveWithinBudget(const Problem& problem) override;

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace orca::optim
