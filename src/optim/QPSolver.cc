#include "optim/EiquadprogSolver.h"
#include "optim/ProxQPSolver.h"
#include "optim/QPOASESSolver.h"

#include <orca/common/Error.h>
#include <orca/optim/QPSolver.h>

namespace orca::optim {

std::unique_ptr<QPSolver> QPSolver::create(QPSolverImplType type)
{
    switch (type) {
    case QPSolverImplType::proxqp: return std::make_unique<ProxQPSolver>();
    case QPSolverImplType::eiquadprog: return std::make_unique<EiquadprogSolver>();
    case QPSolverImplType::qpOASES: return std::make_unique<QPOASESSolver>();
    }
    throw Error(std::string("QPSolver: unknown backend '") + toString(type) +
                "'; available: proxqp, eiquadprog, qpOASES");
}

} // namespace orca::optim
