#include <orca/common/Error.h>
#include <orca/constraint/ContactExistenceConditionConstraint.h>
#include <orca/robot/RobotModel.h>

#include <cmath>

namespace orca::constraint {

ContactExistenceConditionConstraint::ContactExistenceConditionConstraint(std::string name)
    : GenericConstraint(std::move(name), optim::ControlVariable::GeneralisedAcceleration)
{
}

void ContactExistenceConditionConstraint::setContactFrame(const std::string& frame)
{
    const int index = hasRobotModel() ? robot().getFrameIndex(frame) : -1;
    frame_ = frame;
    frame_index_ = index;
}

void ContactExistenceConditionConstraint::setExistenceDamping(double kd)
{
    if (!(kd >= 0.0) || !std::isfinite(kd))
        throw Error("'" + getName() + "': existence damping " + std::to_string(kd) + ", expected >= 0");
    kd_ = kd;
}

void ContactExistenceConditionConstraint::resolveFrame()
{
    if (frame_.empty())
        throw Error("'" + getName() + "' has no frame: call setContactFrame(frame) before activating");
    frame_index_ = robot().getFrameIndex(frame_);
    jacobian_.setZero(6, robot().getGeneralizedVelocitySize());
}

void ContactExistenceConditionConstraint::onResize()
{
    if (!frame_.empty())
        frame_index_ = robot().getFrameIndex(frame_);
    constraintFunction().resize(6, getVariableSize());
}

void ContactExistenceConditionConstraint::onActivation()
{
    resolveFrame();
}

void ContactExistenceConditionConstraint::computeRows(Eigen::Ref<Eigen::MatrixXd> C, Eigen::Ref<Eigen::VectorXd> lb,
                                                      Eigen::Ref<Eigen::VectorXd> ub, const Eigen::Vector3d& point)
{
    const int rows = static_cast<int>(C.rows()); // 6, or the 3 linear rows
    if (rows == 6) {
        robot().getPointFreeFloatingJacobian(frame_index_, point, C);
    } else {
        robot().getPointFreeFloatingJacobian(frame_index_, point, jacobian_);
        C = jacobian_.topRows(rows);
    }
    lb.noalias() = -robot().getPointBiasAcc(frame_index_, point).head(rows);
    lb.noalias() -= kd_ * (C * robot().getGeneralizedVelocity());
    ub = lb;
}

void ContactExistenceConditionConstraint::onUpdateConstraintFunction(double, double)
{
    computeRows(constraintFunction().C(), constraintFunction().lowerBound(), constraintFunction().upperBound());
}

} // namespace orca::constraint
