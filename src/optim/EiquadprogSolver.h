#pragma once

#include <orca/optim/QPSolver.h>

#include <Eigen/Core>

#include <memory>

namespace orca::optim {

/// eiquadprog (EiquadprogFast, Goldfarb-Idnani dual active set) backend.
/// eiquadprog takes CE x + ce0 = 0 and CI x + ci0 >= 0 only, so the rows with
/// lbA == ubA become equalities and every finite side of the other rows and
/// of the variable bounds becomes one inequality row (lower: a x - lb >= 0,
/// upper: -a x + ub >= 0); infinite sides are dropped rather than passed as
/// huge numbers, which would only cost rows. The dual method starts from the
/// unconstrained minimiser each time, and the Hessian must be positive
/// definite. Its missing warm start is made up for by trying the last
/// solution's active set first (ActiveSetGuess, kept only if it meets the
/// optimality conditions; 0 iterations then), on a problem of the same sizes. eiquadprog checks neither its Cholesky
/// factorisation nor, reliably, duplicate constraint rows, so a result is
/// accepted only after H has been factorised here and the constraints have
/// been checked at the solution. eiquadprog has no tolerance setting.
class EiquadprogSolver final : public QPSolver {
public:
    EiquadprogSolver();
    ~EiquadprogSolver() override;

    QPSolverImplType getImplType() const override { return QPSolverImplType::eiquadprog; }

private:
    ReturnCode solveWithinBudget(const Problem& problem) override;

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace orca::optim
