#include <orca/constraint/JointVelocityLimitConstraint.h>
#include <orca/robot/RobotModel.h>

namespace orca::constraint {

JointVelocityLimitConstraint::JointVelocityLimitConstraint(std::string name)
    : ViableJointLimitConstraint(std::move(name))
{
}

void JointVelocityLimitConstraint::defaultLimits(Eigen::VectorXd& min, Eigen::VectorXd& max) const
{
    max = robot().getJointVelMax();
    min = -max;
}

void JointVelocityLimitConstraint::accelerationInterval(double, double qdot, double min, double max, double, double dt,
                                                        double& lower, double& upper) const
{
    lower = (min - qdot) / dt;
    upper = (max - qdot) / dt;
}

} // namespace orca::constraint
