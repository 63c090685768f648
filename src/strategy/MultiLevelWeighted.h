#pragma once

#include "optim/HeldLevels.h"
#include "strategy/Strategy.h"

namespace orca::optim {

/// Strict priority levels (WeightedRows::level, 0 the highest), solved as a
/// cascade of QPs, highest level first: each level minimises its own tasks
/// (weighted within the level, plus the regularisation) under every hard
/// constraint and the optimum of the levels above, whose tasks it holds at
/// the values they reached (HeldLevels). Soft constraints count at the first
/// level and have their slacks held after it. The first level's QP
/// eliminates what every level shares; a lower level works on its
/// variables, eliminating only the rows it holds (QPAssembler::buildLowerLevel).
/// A task meant only to regularise belongs to the lowest level: held, it
/// would leave nothing to the levels below.
class MultiLevelWeighted : public Strategy {
public:
    explicit MultiLevelWeighted(QPSolverImplType solver) : Strategy(solver) {}
    ResolutionStrategy type() const override { return ResolutionStrategy::MultiLevelWeighted; }
    ReturnCode solve(const Formulation& formulation, Eigen::VectorXd& x) override;
    const Problem& solvedProblem() const override;

private:
    /// The regularisation and the tasks of `level`, into cost_.
    void gatherLevel(const Formulation& formulation, int level);

    std::vector<int> levels_; ///< this cycle's levels, highest first
    /// The backends of the levels below the first, each keeping its warm start.
    std::vector<std::unique_ptr<QPSolver>> lower_solvers_;
    std::vector<WeightedRows> cost_, held_tasks_;
    HeldLevels held_;
    Eigen::VectorXd v_; ///< the last level's solution on the first QP's variables
};

} // namespace orca::optim
