#include <orca/constraint/JointAccelerationLimitConstraint.h>
#include <orca/robot/RobotModel.h>

#include <limits>

namespace orca::constraint {

JointAccelerationLimitConstraint::JointAccelerationLimitConstraint(std::string name)
    : JointBoundConstraint(std::move(name), optim::ControlVariable::JointAcceleration)
{
}

void JointAccelerationLimitConstraint::defaultLimits(Eigen::VectorXd& min, Eigen::VectorXd& max) const
{
    const int ndof = robot().getNrOfDegreesOfFreedom();
    max = Eigen::VectorXd::Constant(ndof, std::numeric_limits<double>::infinity());
    min = -max;
}

} // namespace orca::constraint
