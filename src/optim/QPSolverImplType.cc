#include <orca/optim/QPSolverImplType.h>

namespace orca::optim {

const char* toString(QPSolverImplType type)
{
    switch (type) {
    case QPSolverImplType::proxqp: return "proxqp";
    case QPSolverImplType::eiquadprog: return "eiquadprog";
    case QPSolverImplType::qpOASES: return "qpOASES";
    }
    return "unknown";
}

} // namespace orca::optim
