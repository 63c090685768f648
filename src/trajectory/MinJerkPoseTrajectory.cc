#include <orca/common/Error.h>
#include <orca/math/SE3Error.h>
#include <orca/trajectory/MinJerkPoseTrajectory.h>
#include <orca/trajectory/MinJerkTrajectory.h>

#include <Eigen/Geometry>

#include <cmath>

namespace orca::trajectory {

MinJerkPoseTrajectory::MinJerkPoseTrajectory(const Eigen::Matrix4d& start, const Eigen::Matrix4d& end, double duration)
    : start_(start)
    , duration_(duration)
{
    if (!(duration > 0.0) || !std::isfinite(duration))
        throw Error("MinJerkPoseTrajectory: duration is " + std::to_string(duration) +
                    " s, expected a finite value > 0");
    if (!start.allFinite() || !end.allFinite())
        throw Error("MinJerkPoseTrajectory: start and end poses must be finite");
    translation_ = end.topRightCorner<3, 1>() - start.topRightCorner<3, 1>();
    rotation_ = math::log3(start.topLeftCorner<3, 3>().transpose() * end.topLeftCorner<3, 3>());
}

void MinJerkPoseTrajectory::evaluate(double t, Eigen::Matrix4d& pose, math::Vector6d& velocity,
                                     math::Vector6d& acceleration) const
{
    double s, ds, dds;
    MinJerkTrajectory::timeScaling(t, duration_, s, ds, dds);
    const Eigen::Matrix3d R0 = start_.topLeftCorner<3, 3>();
    const double angle = rotation_.norm();
    Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
    if (angle > 1e-12)
        turn = Eigen::AngleAxisd(s * angle, rotation_ / angle).toRotationMatrix();
    pose = start_;
    pose.topLeftCorner<3, 3>() = R0 * turn;
    pose.topRightCorner<3, 1>() += s * translation_;
    // The axis is fixed, so the angular velocity and acceleration are along it.
    const Eigen::Vector3d axis_world = R0 * rotation_;
    velocity << ds * translation_, ds * axis_world;
    acceleration << dds * translation_, dds * axis_world;
}

Eigen::Matrix4d MinJerkPoseTrajectory::pose(double t) const
{
    Eigen::Matrix4d p;
    math::Vector6d v, a;
    evaluate(t, p, v, a);
    return p;
}

} // namespace orca::trajectory
