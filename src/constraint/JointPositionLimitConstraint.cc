#include <orca/constraint/JointPositionLimitConstraint.h>
#include <orca/robot/RobotModel.h>

#include <cmath>
#include <limits>

namespace orca::constraint {

JointPositionLimitConstraint::JointPositionLimitConstraint(std::string name)
    : ViableJointLimitConstraint(std::move(name))
{
}

void JointPositionLimitConstraint::defaultLimits(Eigen::VectorXd& min, Eigen::VectorXd& max) const
{
    min = robot().getJointPosMin();
    max = robot().getJointPosMax();
}

void JointPositionLimitConstraint::accelerationInterval(double q, double qdot, double min, double max, double A,
                                                        double dt, double& lower, double& upper) const
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    // A negative radicand: the joint is past its limit by more than A dt^2 / 2
    // and no acceleration brings it back within one period.
    const double room_up = A * A * dt * dt + 2.0 * A * (max - q);
    const double room_down = A * A * dt * dt + 2.0 * A * (q - min);
    upper = room_up >= 0.0 ? (-(qdot + A * dt) + std::sqrt(room_up)) / dt : -inf;
    lower = room_down >= 0.0 ? (-qdot + A * dt - std::sqrt(room_down)) / dt : inf;
}

} // namespace orca::constraint
