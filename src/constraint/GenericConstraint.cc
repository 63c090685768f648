#include <orca/common/Error.h>
#include <orca/constraint/GenericConstraint.h>

#include <cmath>

namespace orca::constraint {

GenericConstraint::GenericConstraint(std::string name, optim::ControlVariable variable)
    : TaskBase(std::move(name), variable)
{
}

void GenericConstraint::onUpdate(double current_time, double dt)
{
    onUpdateConstraintFunction(current_time, dt);
}

void GenericConstraint::makeSoft(double weight)
{
    if (!canBeSoft())
        throw Error("constraint '" + getName() + "' defines the problem and cannot be made soft");
    if (!(std::isfinite(weight) && weight > 0.0))
        throw Error("constraint '" + getName() + "': soft weight " + std::to_string(weight) +
                    ": expected a finite weight > 0 (makeHard() for a hard constraint)");
    soft_weight_ = weight;
}

void GenericConstraint::updateViolation(const Eigen::VectorXd& x)
{
    gatherVariable(x, variable_value_);
    violation_.resize(function_.rows());
    violation_.noalias() = function_.C() * variable_value_;
    function_.violations(violation_);
}

} // namespace orca::constraint
