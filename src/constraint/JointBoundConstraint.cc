#include <orca/common/Error.h>
#include <orca/constraint/JointBoundConstraint.h>
#include <orca/robot/RobotModel.h>

#include "constraint/JointLimitsCheck.h"

namespace orca::constraint {

JointBoundConstraint::JointBoundConstraint(std::string name, optim::ControlVariable variable)
    : GenericConstraint(std::move(name), variable)
{
}

void JointBoundConstraint::setLimits(const Eigen::VectorXd& min, const Eigen::VectorXd& max)
{
    checkJointLimits(*this, min, max);
    min_ = min;
    max_ = max;
    user_limits_ = true;
    if (getVariableSize() == min_.size()) {
        constraintFunction().lowerBound() = min_;
        constraintFunction().upperBound() = max_;
    }
}

void JointBoundConstraint::onResize()
{
    const int ndof = robot().getNrOfDegreesOfFreedom();
    if (!user_limits_)
        defaultLimits(min_, max_);
    else if (min_.size() != ndof)
        throw Error("'" + getName() + "': limits have size " + std::to_string(min_.size()) + ", expected " +
                    std::to_string(ndof) + " (one per degree of freedom)");
    constraintFunction().resize(ndof, getVariableSize());
    constraintFunction().C().setIdentity();
    constraintFunction().lowerBound() = min_;
    constraintFunction().upperBound() = max_;
}

void JointBoundConstraint::onUpdateConstraintFunction(double, double) {}

} // namespace orca::constraint
