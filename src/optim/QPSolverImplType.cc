#include <orca/optim/QPSolverImplType.h>

namespace orca::optim {

const char* toString(QPSolverImplType type)
{
    switch (type) {
    case QPSolverImplType::proxqp: return "proxqp";
    case QPSolverImplType::eiquadprog: return "eiquadprog";
    case QPSolverImplType::qpOASES: return "qpOASES";
    case QPSolverImplType::daqp: return "daqp";
    }
    return "unknown";
}

} // namespace orca::optim
