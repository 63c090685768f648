#include <orca/common/Error.h>
#include <orca/constraint/ViableJointLimitConstraint.h>
#include <orca/robot/RobotModel.h>

#include "constraint/JointLimitsCheck.h"

#include <algorithm>
#include <cmath>

namespace orca::constraint {

namespace {
// The period assumed before the controller has given a valid one.
constexpr double kDefaultPeriod = 1e-3;
} // namespace

ViableJointLimitConstraint::ViableJointLimitConstraint(std::string name)
    : GenericConstraint(std::move(name), optim::ControlVariable::JointAcceleration)
{
}

void ViableJointLimitConstraint::setLimits(const Eigen::VectorXd& min, const Eigen::VectorXd& max)
{
    checkJointLimits(*this, min, max);
    min_ = min;
    max_ = max;
    user_limits_ = true;
}

void ViableJointLimitConstraint::setMaximumAcceleration(double acceleration)
{
    if (!(acceleration > 0.0) || !std::isfinite(acceleration))
        throw Error("'" + getName() + "': maximum acceleration " + std::to_string(acceleration) +
                    ", expected a finite value > 0");
    default_capacity_ = acceleration;
    user_capacity_ = false;
    if (hasRobotModel())
        capacity_.setConstant(robot().getNrOfDegreesOfFreedom(), acceleration);
}

void ViableJointLimitConstraint::setMaximumAcceleration(const Eigen::VectorXd& acceleration)
{
    if (hasRobotModel() && acceleration.size() != robot().getNrOfDegreesOfFreedom())
        throw Error("'" + getName() + "': maximum acceleration has size " + std::to_string(acceleration.size()) +
                    ", expected " + std::to_string(robot().getNrOfDegreesOfFreedom()));
    if (!acceleration.allFinite() || !(acceleration.array() > 0.0).all())
        throw Error("'" + getName() + "': maximum accelerations must be finite and > 0");
    capacity_ = acceleration;
    user_capacity_ = true;
}

void ViableJointLimitConstraint::onResize()
{
    const int ndof = robot().getNrOfDegreesOfFreedom();
    if (!user_limits_)
        defaultLimits(min_, max_);
    else if (min_.size() != ndof)
        throw Error("'" + getName() + "': limits have size " + std::to_string(min_.size()) + ", expected " +
                    std::to_string(ndof) + " (one per degree of freedom)");
    if (!user_capacity_ || capacity_.size() != ndof)
        capacity_.setConstant(ndof, default_capacity_);
    constraintFunction().resize(ndof, getVariableSize());
    constraintFunction().C().setIdentity();
}

void ViableJointLimitConstraint::onUpdateConstraintFunction(double, double dt)
{
    const double period = (std::isfinite(dt) && dt > 0.0) ? dt : kDefaultPeriod;
    const auto& q = robot().getJointPos();
    const auto& qdot = robot().getJointVel();
    auto& lb = constraintFunction().lowerBound();
    auto& ub = constraintFunction().upperBound();
    for (int i = 0; i < q.size(); ++i) {
        const double A = capacity_[i];
        double lower, upper;
        accelerationInterval(q[i], qdot[i], min_[i], max_[i], A, period, lower, upper);
        // Never ask for more braking than the capacity: beyond it, brake as
        // hard as the joint can (the interval then still meets [-A, A]).
        upper = std::max(upper, -A);
        lower = std::min(lower, A);
        if (lower > upper) // both limits out of reach (a range too small for the capacity): split the difference
            lower = upper = 0.5 * (lower + upper);
        lb[i] = lower;
        ub[i] = upper;
    }
}

} // namespace orca::constraint
