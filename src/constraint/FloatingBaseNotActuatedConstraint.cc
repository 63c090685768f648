#include <orca/constraint/FloatingBaseNotActuatedConstraint.h>

namespace orca::constraint {

FloatingBaseNotActuatedConstraint::FloatingBaseNotActuatedConstraint(std::string name)
    : GenericConstraint(std::move(name), optim::ControlVariable::FloatingBaseWrench)
{
}

void FloatingBaseNotActuatedConstraint::onResize()
{
    const int size = getVariableSize();
    constraintFunction().resize(size, size);
    constraintFunction().C().setIdentity();
    constraintFunction().lowerBound().setZero();
    constraintFunction().upperBound().setZero();
}

} // namespace orca::constraint
