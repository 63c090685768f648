#include "strategy/MultiLevelWeighted.h"

#include <algorithm>

namespace orca::optim {

void MultiLevelWeighted::gatherLevel(const Formulation& formulation, int level)
{
    cost_.clear();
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

    // Every level has the regularisation: its cost is made once, with the first.
    regularisation_.assign(1, formulation.regularisation);
    gatherLevel(formulation, levels_.front());
    ReturnCode code = solveFirstLevel(&regularisation_, cost_, formulation, x);
    const Problem& first = assembler_.problem();
    if (code != ReturnCode::Success || levels_.size() == 1 || first.getNumberOfVariables() == 0)
        return code; // (with no variable the equalities determine X: no level below can change it)

    // The levels below hold the soft constraints' slacks and the tasks of
    // every level above, all at the last level's solution v.
    v_ = solver_->getPrimalSolution();
    held_.clear(first.getNumberOfVariables());
    held_.holdSlacks(assembler_, formulation.constraints);
    while (lower_levels_.size() + 1 < levels_.size())
        lower_levels_.emplace_back().solver = QPSolver::create(solver_->getImplType());
    const auto n = first.getNumberOfVariables();
    const auto m = first.getNumberOfConstraints();
    for (std::size_t k = 1; k < levels_.size(); ++k) {
        held_tasks_.clear();
        formulation.appendTasks(held_tasks_, levels_[k - 1]);
        held_.holdTasks(assembler_, held_tasks_);
        held_.takeValuesAt(v_);
        gatherLevel(formulation, levels_[k]);
        ++solved_levels_;
        auto& level = lower_levels_[k - 1];
        level.v_star = v_;
        level.eliminated = false;
        auto& H = level.elimination.hessian();
        auto& g = level.elimination.gradient();
        code = assembler_.buildLowerLevelCost(cost_, H, g);
        if (code != ReturnCode::Success)
            return code;
        // The guess, on v with the levels above held; the backend gets the
        // eliminated problem, and solves the first one of each size itself,
        // so that its buffers are made then, not in a later cycle.
        const bool sized = level.rows == m && level.variables == n;
        if (sized && level.guess.solve(first, H, g, held_.G(), held_.h(), level.v_star, level.v)) {
            v_.swap(level.v);
            continue;
        }
        code = eliminate(k);
        if (code != ReturnCode::Success)
            return code;
        const Problem& problem = level.elimination.problem();
        if (problem.getNumberOfVariables() == 0)
            continue; // the levels above determine v, and v satisfies them: it stays
        auto& solver = *level.solver;
        solver.setTolerance(solver_->getTolerance());
        solver.setIterationBudget(solver_->getIterationBudget());
        solver.setTimeBudget(solver_->getTimeBudget());
        code = solver.solve(problem);
        if (code != ReturnCode::Success)
            return code;
        level.elimination.recover(solver.getPrimalSolution(), v_);
        level.guess.reserve(n, m);
        level.v.resize(n);
        level.guess.remember(first, v_, held_.G().rows());
        level.rows = m;
        level.variables = n;
    }
    assembler_.recover(v_, x);
    return ReturnCode::Success;
}

ReturnCode MultiLevelWeighted::eliminate(std::size_t k) const
{
    auto& level = lower_levels_[k - 1];
    level.eliminated = true;
    const ReturnCode code = level.elimination.build(assembler_.problem(), held_.G(), held_.h(), level.v_star);
    if (code == ReturnCode::Success && !level.elimination.problem().isFinite())
        return ReturnCode::NumericalFailure;
    return code;
}

const Problem& MultiLevelWeighted::solvedProblem() const
{
    if (solved_levels_ <= 1)
        return assembler_.problem();
    // A level the guess solved has its eliminated problem made only now:
    // the QP a backend would have got, whose solution the guess's is.
    const auto k = static_cast<std::size_t>(solved_levels_ - 1);
    if (!lower_levels_[k - 1].eliminated)
        eliminate(k);
    return lower_levels_[k - 1].elimination.problem();
}

} // namespace orca::optim
