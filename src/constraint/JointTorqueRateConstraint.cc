#include <orca/common/Error.h>
#include <orca/constraint/JointTorqueRateConstraint.h>
#include <orca/robot/RobotModel.h>

#include <limits>

namespace orca::constraint {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
} // namespace

JointTorqueRateConstraint::JointTorqueRateConstraint(std::string name)
    : GenericConstraint(std::move(name), optim::ControlVariable::JointTorque)
{
}

void JointTorqueRateConstraint::setMaximumRate(const Eigen::VectorXd& rate)
{
    const bool sized = getVariableSize() > 0;
    if ((sized && rate.size() != getVariableSize()) || rate.hasNaN() || (rate.array() <= 0.0).any())
        throw Error("'" + getName() + "': the torque rate limit must be one value > 0 per degree of freedom "
                    "(+inf for none), got " + std::to_string(rate.size()) + " values");
    rate_ = rate;
}

void JointTorqueRateConstraint::setPreviousTorque(const Eigen::VectorXd& torque, double dt)
{
    auto& f = constraintFunction();
    for (Eigen::Index i = 0; i < torque.size(); ++i) {
        const double step = rate_[i] * dt; // +inf on a joint without a limit
        f.lowerBound()[i] = torque[i] - step;
        f.upperBound()[i] = torque[i] + step;
    }
}

void JointTorqueRateConstraint::clearPreviousTorque()
{
    constraintFunction().lowerBound().setConstant(-kInf);
    constraintFunction().upperBound().setConstant(kInf);
}

void JointTorqueRateConstraint::onResize()
{
    const int ndof = robot().getNrOfDegreesOfFreedom();
    if (rate_.size() != ndof)
        rate_ = Eigen::VectorXd::Constant(ndof, kInf);
    constraintFunction().resize(ndof, getVariableSize());
    constraintFunction().C().setIdentity();
    clearPreviousTorque();
}

void JointTorqueRateConstraint::onUpdateConstraintFunction(double, double) {}

} // namespace orca::constraint
