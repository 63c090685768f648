#include <orca/constraint/JointTorqueLimitConstraint.h>
#include <orca/robot/RobotModel.h>

namespace orca::constraint {

JointTorqueLimitConstraint::JointTorqueLimitConstraint(std::string name)
    : JointBoundConstraint(std::move(name), optim::ControlVariable::JointTorque)
{
}

void JointTorqueLimitConstraint::defaultLimits(Eigen::VectorXd& min, Eigen::VectorXd& max) const
{
    max = robot().getJointTorqueMax();
    min = -max;
}

} // namespace orca::constraint
