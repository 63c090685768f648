#include "strategy/MultiLevelWeighted.h"

#include <algorithm>

namespace orca::optim {

void MultiLevelWeighted::gatherLevel(const Formulation& formulation, int level, bool with_regularisation)
{
    cost_.clear();
    if (with_regularisation)
        cost_.push_back(formulation.regularisation);
    formulation.appendTasks(cost_, level);
}

ReturnCode MultiLevelWeighted::solve(const Formulation& formulation, Eigen::VectorXd& x)
{
    solved_levels_ = 0;
    levels_.clear();
    for (const auto& task : formulation.tasks)
        levels_.push_back(task.level);
    std::sort(levels_.begin(), levels_.end());
    levels_.erase(std::unique(levels_.begin(), levels_.end()), levels_.end());
    if (levels_.empty())
        levels_.push_back(0);

    gatherLevel(formulation, levels_.front(), true);
    ReturnCode code = solveFirstLevel(cost_, formulation, x);
    const Problem& first = assembler_.problem();
    if (code != ReturnCode::Success || levels_.size() == 1 || first.getNumberOfVariables() == 0)
        return code; // (with no variable the equalities determine X: no level below can change it)

    // The levels below hold the soft constraints' slacks and the tasks of
    // every level above, all at the last level's solution v.
    v_ = solver_->getPrimalSolution();
    held_.clear(first.getNumberOfVariables());
    held_.holdSlacks(assembler_, formulation.constraints);
    regularisation_.assign(1, formulation.regularisation); // every lower level's, built once
    while (lower_levels_.size() + 1 < levels_.size())
        lower_levels_.emplace_back().solver = QPSolver::create(solver_->getImplType());
    for (std::size_t k = 1; k < levels_.size(); ++k) {
        held_tasks_.clear();
        formulation.appendTasks(held_tasks_, levels_[k - 1]);
        held_.holdTasks(assembler_, held_tasks_);
        held_.takeValuesAt(v_);
        gatherLevel(formulation, levels_[k], false);
        ++solved_levels_;
        code = assembler_.buildLowerLevel(k, regularisation_, cost_, held_, v_);
        if (code != ReturnCode::Success)
            return code;
        const Problem& problem = assembler_.lowerLevelProblem(k);
        if (!problem.isFinite())
            return ReturnCode::NumericalFailure;
        if (problem.getNumberOfVariables() == 0)
            continue; // the levels above determine v, and v satisfies them: it stays
        auto& level = lower_levels_[k - 1];
        assembler_.lowerLevelCoordinates(k, v_, level.at);
        // (The backend solves the first problem of each size itself, so
        // that its buffers are made then, not in a later cycle.)
        const bool sized = level.rows == problem.getNumberOfConstraints() &&
                           level.variables == problem.getNumberOfVariables();
        if (sized && level.guess.solve(problem, level.at, level.u)) {
            assembler_.recoverLowerLevel(k, level.u, v_);
            continue;
        }
        auto& solver = *level.solver;
        solver.setTolerance(solver_->getTolerance());
        solver.setIterationBudget(solver_->getIterationBudget());
        solver.setTimeBudget(solver_->getTimeBudget());
        code = solver.solve(problem);
        if (code != ReturnCode::Success)
            return code;
        level.guess.reserve(problem.getNumberOfVariables(), problem.getNumberOfConstraints());
        level.u.resize(problem.getNumberOfVariables());
        level.guess.remember(problem, solver.getPrimalSolution());
        level.rows = problem.getNumberOfConstraints();
        level.variables = problem.getNumberOfVariables();
        assembler_.recoverLowerLevel(k, solver.getPrimalSolution(), v_);
    }
    assembler_.recover(v_, x);
    return ReturnCode::Success;
}

const Problem& MultiLevelWeighted::solvedProblem() const
{
    return solved_levels_ <= 1 ? assembler_.problem()
                               : assembler_.lowerLevelProblem(static_cast<std::size_t>(solved_levels_ - 1));
}

} // namespace orca::optim
