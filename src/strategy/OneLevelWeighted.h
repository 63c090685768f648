#pragma once

#include "strategy/Strategy.h"

namespace orca::optim {

/// One QP whose cost is the weighted sum of every task:
///     min  sum_i w_i || E_i x + f_i ||^2_W   under every constraint.
class OneLevelWeighted : public Strategy {
public:
    explicit OneLevelWeighted(QPSolverImplType solver) : Strategy(solver) {}
    ResolutionStrategy type() const override { return ResolutionStrategy::OneLevelWeighted; }
    ReturnCode solve(const Formulation& formulation, Eigen::VectorXd& x) override;

private:
    std::vector<WeightedRows> cost_;
};

} // namespace orca::optim
