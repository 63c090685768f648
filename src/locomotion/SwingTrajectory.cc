#include <orca/common/Error.h>
#include <orca/locomotion/SwingTrajectory.h>
#include <orca/trajectory/MinJerkTrajectory.h>

#include "math/RigidTransform.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace orca::locomotion {

SwingTrajectory::SwingTrajectory(const Eigen::Matrix4d& start, const Eigen::Matrix4d& end, double lift,
                                 double duration)
    : start_(start), lift_(lift), duration_(duration)
{
    if (!math::isRigidTransform(start) || !math::isRigidTransform(end))
        throw Error("swing trajectory: a pose that is not a rigid transform");
    if (!(lift >= 0.0 && std::isfinite(lift)) || !(duration > 0.0 && std::isfinite(duration)))
        throw Error("swing trajectory: lift " + std::to_string(lift) + " m over " + std::to_string(duration) +
                    " s: expected a lift >= 0 and a duration > 0");
    displacement_ = end.topRightCorner<3, 1>() - start.topRightCorner<3, 1>();
    const Eigen::AngleAxisd turn(Eigen::Matrix3d(start.topLeftCorner<3, 3>().transpose() * end.topLeftCorner<3, 3>()));
    rotation_ = turn.angle() * turn.axis();
}

void SwingTrajectory::sample(double t, Eigen::Matrix4d& pose, math::Vector6d& velocity,
                             math::Vector6d& acceleration) const
{
    double s, ds, dds;
    trajectory::MinJerkTrajectory::timeScaling(t, duration_, s, ds, dds);
    // The arc h 64 u^3 (1 - u)^3 and its time derivatives.
    const double u = std::clamp(t / duration_, 0.0, 1.0), T = duration_;
    const double w = u * (1.0 - u);
    const double arc = 64.0 * lift_ * w * w * w;
    const double darc = 64.0 * lift_ * 3.0 * w * w * (1.0 - 2.0 * u) / T;
    const double ddarc = 64.0 * lift_ * (6.0 * w * (1.0 - 2.0 * u) * (1.0 - 2.0 * u) - 6.0 * w * w) / (T * T);
    const Eigen::Matrix3d R0 = start_.topLeftCorner<3, 3>();
    pose = start_;
    pose.topRightCorner<3, 1>() += s * displacement_ + Eigen::Vector3d(0.0, 0.0, arc);
    const double angle = rotation_.norm();
    if (angle > 0.0)
        pose.topLeftCorner<3, 3>() = R0 * Eigen::AngleAxisd(s * angle, rotation_ / angle).toRotationMatrix();
    velocity.head<3>() = ds * displacement_ + Eigen::Vector3d(0.0, 0.0, darc);
    acceleration.head<3>() = dds * displacement_ + Eigen::Vector3d(0.0, 0.0, ddarc);
    // About one fixed axis: omega = s_dot R0 r, its rate s_ddot R0 r.
    velocity.tail<3>() = ds * (R0 * rotation_);
    acceleration.tail<3>() = dds * (R0 * rotation_);
}

} // namespace orca::locomotion
