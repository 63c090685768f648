#include "strategy/Strategy.h"

#include "strategy/Generalized.h"
#include "strategy/MultiLevelWeighted.h"
#include "strategy/OneLevelWeighted.h"

namespace orca::optim {

std::unique_ptr<Strategy> Strategy::create(ResolutionStrategy strategy, QPSolverImplType solver)
{
    switch (strategy) {
    case ResolutionStrategy::MultiLevelWeighted: return std::make_unique<MultiLevelWeighted>(solver);
    case ResolutionStrategy::Generalized: return std::make_unique<Generalized>(solver);
    default: return std::make_unique<OneLevelWeighted>(solver);
    }
}

ReturnCode Strategy::solveFirstLevel(const std::vector<WeightedRows>* shared, const std::vector<WeightedRows>& cost,
                                     const Formulation& formulation, Eigen::VectorXd& x)
{
    ++solved_levels_;
    ReturnCode code = shared ? assembler_.build(formulation.size, *shared, cost, formulation.constraints)
                             : assembler_.build(formulation.size, cost, formulation.constraints);
    if (code != ReturnCode::Success)
        return code;
    const Problem& problem = assembler_.problem();
    if (!problem.isFinite())
        return ReturnCode::NumericalFailure;
    if (problem.getNumberOfVariables() == 0) {
        code = assembler_.checkDeterminedSolution();
        if (code == ReturnCode::Success)
            assembler_.recover(Eigen::VectorXd(), x);
        return code;
    }
    code = solver_->solve(problem);
    if (code == ReturnCode::Success)
        assembler_.recover(solver_->getPrimalSolution(), x);
    return code;
}

} // namespace orca::optim
