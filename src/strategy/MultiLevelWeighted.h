#pragma once

#include "optim/ActiveSetGuess.h"
#include "optim/HeldLevels.h"
#include "optim/LowerLevelElimination.h"
#include "strategy/Strategy.h"

namespace orca::optim {

/// Strict priority levels (WeightedRows::level, 0 the highest), solved as a
/// cascade of QPs, highest level first: each level minimises its own tasks
/// (weighted within the level, plus the regularisation) under every hard
/// constraint and the optimum of the levels above, whose tasks it holds at
/// the values they reached (HeldLevels). Soft constraints count at the first
/// level and have their slacks held after it. The first level's QP
/// eliminates what every level shares, and makes the regularisation's cost,
/// which every level has, once; a lower level works on its variables v with
/// its own cost (QPAssembler::buildLowerLevelCost). A task meant only to
/// regularise belongs to the lowest level: held, it would leave nothing to
/// the levels below.
///
/// A lower level is first solved by guessing its active set
/// (ActiveSetGuess: its own last one, else the one above's at v), the rows
/// of the levels above held with it, which most often holds; when the guess
/// fails the optimality conditions (and for the first problem of each size)
/// the held rows are eliminated (LowerLevelElimination) and the level's
/// backend solves what is left.
class MultiLevelWeighted : public Strategy {
public:
    explicit MultiLevelWeighted(QPSolverImplType solver) : Strategy(solver) {}
    ResolutionStrategy type() const override { return ResolutionStrategy::MultiLevelWeighted; }
    ReturnCode solve(const Formulation& formulation, Eigen::VectorXd& x) override;
    const Problem& solvedProblem() const override;

private:
    /// The tasks of `level` into cost_.
    void gatherLevel(const Formulation& formulation, int level);
    /// Lower level k's problem for a backend: the rows held eliminated.
    ReturnCode eliminate(std::size_t k) const;

    std::vector<int> levels_; ///< this cycle's levels, highest first
    /// A level below the first: its backend, keeping its warm start, a guess
    /// of its active set (its own last one, else the one above's at v_),
    /// tried first, and the elimination of its held rows, made for the
    /// backend (or when the solved problem is asked for); each with buffers
    /// of its own sizes.
    struct LowerLevel {
        std::unique_ptr<QPSolver> solver;
        ActiveSetGuess guess;
        LowerLevelElimination elimination; ///< and the level's cost on v
        bool eliminated = false;           ///< this cycle
        Eigen::VectorXd v_star, v;         ///< the solution above, and the level's
        Eigen::Index rows = -1, variables = -1; ///< the sizes of v's problem the guess is made for
    };
    mutable std::vector<LowerLevel> lower_levels_; ///< (mutable: the elimination is made on demand)
    std::vector<WeightedRows> cost_, held_tasks_, regularisation_;
    HeldLevels held_;
    Eigen::VectorXd v_; ///< the last level's solution on the first QP's variables
};

} // namespace orca::optim
