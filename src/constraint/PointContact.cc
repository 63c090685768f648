#include <orca/common/Error.h>
#include <orca/constraint/PointContact.h>
#include <orca/robot/RobotModel.h>

#include <cmath>

namespace orca::constraint {

namespace {
constexpr int kExistenceRows = 3;
constexpr int kTorqueRows = 3;
} // namespace

PointContact::PointContact(std::string name)
    : FrictionContact(std::move(name), kExistenceRows, kTorqueRows)
{
    frictionConstraint().setConeAxes(LinearizedCoulombConstraint::ConeAxes::World);
}

void PointContact::setFootRadius(double radius)
{
    if (!(radius >= 0.0) || !std::isfinite(radius))
        throw Error("PointContact '" + getName() + "': foot radius " + std::to_string(radius) + ", expected >= 0 m");
    foot_radius_ = radius;
}

Eigen::Vector3d PointContact::getExternalWrenchPoint() const
{
    if (foot_radius_ == 0.0 || frameIndex() < 0)
        return Eigen::Vector3d::Zero();
    const Eigen::Matrix3d R = robot().getTransform(frameIndex()).topLeftCorner<3, 3>();
    const Eigen::Vector3d normal = friction().getConeOrientation().col(2);
    return R.transpose() * (-foot_radius_ * normal);
}

void PointContact::updateKindRows()
{
    if (foot_radius_ == 0.0)
        return;
    // The existence rows hold the classical acceleration of the ball's point
    // at p; rolling asks a_c = alpha x (c - p) instead, which differs by that
    // point's centripetal acceleration w x (w x (p - c)).
    const Eigen::Vector3d omega = robot().getFrameVelocity(frameIndex()).tail<3>();
    const Eigen::Vector3d lever = -foot_radius_ * friction().getConeOrientation().col(2);
    const Eigen::Vector3d centripetal = omega.cross(omega.cross(lever));
    constraintFunction().lowerBound().head<3>() += centripetal;
    constraintFunction().upperBound().head<3>() += centripetal;
}

optim::DeterminedColumns PointContact::determinedColumns() const
{
    // The wrench is the second part of [dnu ; w]: its torque is w's last 3 columns.
    if (getSegments().size() != 2)
        return {}; // not in a controller yet
    const optim::Segment& wrench = getSegments()[1];
    return {kindRow(), {wrench.start + 3, kTorqueRows}};
}

void PointContact::onResizeKindRows()
{
    // tau = 0: constant rows, on the wrench's torque columns.
    const int wrench_column = getVariableSize() - 6;
    constraintFunction().C().block<kTorqueRows, kTorqueRows>(kindRow(), wrench_column + 3).setIdentity();
    constraintFunction().lowerBound().segment<kTorqueRows>(kindRow()).setZero();
    constraintFunction().upperBound().segment<kTorqueRows>(kindRow()).setZero();
}

} // namespace orca::constraint
