#pragma once

#include "strategy/GeneralizedProjectors.h"
#include "strategy/Strategy.h"

namespace orca::optim {

/// Continuous pairwise priorities (Formulation::priorities, in [0, 1]): one
/// weighted QP in which each task sees the accelerations through its
/// generalized projector (GeneralizedProjectors). Priorities 1 give the
/// higher tasks the result they have alone and the lower ones their null
/// space, priorities 0 the weighted sum of OneLevelWeighted.
class Generalized : public Strategy {
public:
    explicit Generalized(QPSolverImplType solver) : Strategy(solver) {}
    ResolutionStrategy type() const override { return ResolutionStrategy::Generalized; }
    ReturnCode solve(const Formulation& formulation, Eigen::VectorXd& x) override;

private:
    GeneralizedProjectors projectors_;
};

} // namespace orca::optim
