#include <orca/constraint/GenericConstraint.h>

namespace orca::constraint {

GenericConstraint::GenericConstraint(std::string name, optim::ControlVariable variable)
    : TaskBase(std::move(name), variable)
{
}

void GenericConstraint::onUpdate(double current_time, double dt)
{
    onUpdateConstraintFunction(current_time, dt);
}

} // namespace orca::constraint
