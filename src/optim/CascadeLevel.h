#pragma once

#include <orca/optim/Problem.h>
#include <orca/optim/QPSolver.h>

#include "optim/LevelReduction.h"
#include "optim/ReducedProblem.h"

#include <memory>
#include <vector>

namespace orca::optim {

/// One QP of the controller: the only one (OneLevelWeighted) or one level
/// of the MultiLevelWeighted cascade. Each has its own problem and solver,
/// so that each level keeps its partition and its warm start from cycle to
/// cycle, and the lists of what it solves, kept allocated. The first level
/// (or the only one) solves `reduced` (or `full`); a lower level solves
/// `lower` on the first one's reduced problem (or its own `full`).
struct CascadeLevel {
    explicit CascadeLevel(QPSolverImplType type) : solver(QPSolver::create(type)) {}

    ReducedProblem reduced;
    LevelReduction lower;
    Problem full;
    std::unique_ptr<QPSolver> solver;
    std::vector<task::GenericTask*> tasks;
    std::vector<constraint::GenericConstraint*> constraints;
};

} // namespace orca::optim
