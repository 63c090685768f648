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

void PointContact::onActivation()
{
    FrictionContact::onActivation();
    // The ball's lowest point along the ground's normal, as a point of the foot.
    const Eigen::Matrix3d R = robot().getTransform(frameIndex()).topLeftCorner<3, 3>();
    const Eigen::Vector3d normal = frictionConstraint().getConeOrientation().col(2);
    setContactPoint(R.transpose() * (-foot_radius_ * normal));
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
