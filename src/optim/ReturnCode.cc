#include <orca/optim/ReturnCode.h>

namespace orca::optim {

const char* toString(ReturnCode code)
{
    switch (code) {
    case ReturnCode::Success: return "Success";
    case ReturnCode::NotSolvedYet: return "NotSolvedYet";
    case ReturnCode::PrimalInfeasible: return "PrimalInfeasible";
    case ReturnCode::DualInfeasible: return "DualInfeasible";
    case ReturnCode::MaxIterationsReached: return "MaxIterationsReached";
    case ReturnCode::TimeBudgetExceeded: return "TimeBudgetExceeded";
    case ReturnCode::InvalidInput: return "InvalidInput";
    case ReturnCode::NumericalFailure: return "NumericalFailure";
    case ReturnCode::TaskFailure: return "TaskFailure";
    }
    return "unknown";
}

} // namespace orca::optim
