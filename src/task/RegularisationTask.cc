#include <orca/task/RegularisationTask.h>

namespace orca::task {

template <optim::ControlVariable Variable>
RegularisationTask<Variable>::RegularisationTask(std::string name)
    : GenericTask(std::move(name), Variable)
{
}

template <optim::ControlVariable Variable>
void RegularisationTask<Variable>::onResize()
{
    euclidianNorm().setIdentity(getVariableSize());
}

template class RegularisationTask<optim::ControlVariable::X>;
template class RegularisationTask<optim::ControlVariable::GeneralisedAcceleration>;
template class RegularisationTask<optim::ControlVariable::FloatingBaseAcceleration>;
template class RegularisationTask<optim::ControlVariable::JointAcceleration>;
template class RegularisationTask<optim::ControlVariable::GeneralisedTorque>;
template class RegularisationTask<optim::ControlVariable::FloatingBaseWrench>;
template class RegularisationTask<optim::ControlVariable::JointTorque>;
template class RegularisationTask<optim::ControlVariable::ExternalWrench>;
template class RegularisationTask<optim::ControlVariable::ExternalWrenches>;

} // namespace orca::task
