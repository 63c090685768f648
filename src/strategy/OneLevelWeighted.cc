#include "strategy/OneLevelWeighted.h"

namespace orca::optim {

ReturnCode OneLevelWeighted::solve(const Formulation& formulation, Eigen::VectorXd& x)
{
    solved_levels_ = 0;
    cost_.clear();
    cost_.push_back(formulation.regularisation);
    formulation.appendTasks(cost_);
    return solveFirstLevel(cost_, formulation, x);
}

} // namespace orca::optim
