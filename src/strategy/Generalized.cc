#include "strategy/Generalized.h"

namespace orca::optim {

ReturnCode Generalized::solve(const Formulation& formulation, Eigen::VectorXd& x)
{
    solved_levels_ = 0;
    return solveFirstLevel(projectors_.project(formulation), formulation, x);
}

} // namespace orca::optim
