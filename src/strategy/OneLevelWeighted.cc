#include "strategy/OneLevelWeighted.h"

namespace orca::optim {

ReturnCode OneLevelWeighted::solve(const Formulation& formulation, Eigen::VectorXd& x)
{
    solved_levels_ = 0;
    cost_.clear();
    cost_.push_back(formulation.regularisation);
    cost_.insert(cost_.end(), formulation.tasks.begin(), formulation.tasks.end());
    return solveFirstLevel(cost_, formulation, x);
}

} // namespace orca::optim
