#include <orca/formulation/ControlVariable.h>

namespace orca::optim {

const char* toString(ControlVariable variable)
{
    switch (variable) {
    case ControlVariable::X: return "X";
    case ControlVariable::GeneralisedAcceleration: return "GeneralisedAcceleration";
    case ControlVariable::FloatingBaseAcceleration: return "FloatingBaseAcceleration";
    case ControlVariable::JointAcceleration: return "JointAcceleration";
    case ControlVariable::GeneralisedTorque: return "GeneralisedTorque";
    case ControlVariable::FloatingBaseWrench: return "FloatingBaseWrench";
    case ControlVariable::JointTorque: return "JointTorque";
    case ControlVariable::ExternalWrench: return "ExternalWrench";
    case ControlVariable::ExternalWrenches: return "ExternalWrenches";
    case ControlVariable::Composite: return "Composite";
    case ControlVariable::None: return "None";
    }
    return "unknown";
}

} // namespace orca::optim
