#include "optim/ProxQPSolver.h"

#include <orca/common/Error.h>
#include <orca/optim/QPSolver.h>

namespace orca::optim {

std::unique_ptr<QPSolver> QPSolver::create(QPSolverImplType type)
{
    switch (type) {
    case QPSolverImplType::proxqp: return std::make_unique<ProxQPSolver>();
    case QPSolverImplType::eiquadprog:
    case QPSolverImplType::qpOASES: break;
    }
    throw Error(std::string("QPSolver: the '") + toString(type) +
                "' backend is not part of this build; available: proxqp");
}

} // namespace orca::optim
