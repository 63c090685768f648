#pragma once

#include "optim/ActiveSetGuess.h"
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
///
/// A lower level is first solved by guessing its active set
/// (ActiveSetGuess: the one above's at v, else its own last one), which
/// most often holds; the level's backend solves it when the guess fails
/// the optimality conditions (and the first problem of each size).
class MultiLevelWeighted : public Strategy {
public:
    explicit MultiLevelWeighted(QPSolverImplType solver) : Strategy(solver) {}
    ResolutionStrategy type() const override { return ResolutionStrategy::MultiLevelWeighted; }
    ReturnCode solve(const Formulation& formulation, Eigen::VectorXd& x) override;
    const Problem& solvedProblem() const override;

private:
    /// The tasks of `level` (and the regularisation), into cost_.
    void gatherLevel(const Formulation& formulation, int level, bool with_regularisation);

    std::vector<int> levels_; ///< this cycle's levels, highest first
    /// A level below the first: its backend, keeping its warm start, and a
    /// guess of its active set (most often the one above's at v_), tried
    /// first; each with buffers of its own sizes.
    struct LowerLevel {
        std::unique_ptr<QPSolver> solver;
        ActiveSetGuess guess;
        Eigen::VectorXd at, u; ///< v_ in the level's variables, and its solution
        int rows = -1, variables = -1; ///< the sizes the backend last solved
    };
    std::vector<LowerLevel> lower_levels_;
    std::vector<WeightedRows> cost_, held_tasks_, regularisation_;
    HeldLevels held_;
    Eigen::VectorXd v_; ///< the last level's solution on the first QP's variables
};

} // namespace orca::optim
