#pragma once

#include <orca/math/Types.h>

#include <Eigen/Core>

namespace orca::trajectory {

/// Minimum-jerk motion between two poses (4x4) over a duration T: the
/// position follows MinJerkTrajectory, the orientation turns about the fixed
/// axis of R0' R1 with the same time scaling s:
///   R(t) = R0 exp(s(t/T) log(R0' R1))
/// Velocities and accelerations are [linear; angular] in world axes at the
/// frame origin, as CartesianAccelerationPID::setDesired takes them.
class MinJerkPoseTrajectory {
public:
    MinJerkPoseTrajectory() = default;
    /// Throws orca::Error for a duration that is not > 0.
    MinJerkPoseTrajectory(const Eigen::Matrix4d& start, const Eigen::Matrix4d& end, double duration);

    double getDuration() const { return duration_; }
    void evaluate(double t, Eigen::Matrix4d& pose, math::Vector6d& velocity, math::Vector6d& acceleration) const;
    Eigen::Matrix4d pose(double t) const;

private:
    Eigen::Matrix4d start_ = Eigen::Matrix4d::Identity();
    Eigen::Vector3d translation_ = Eigen::Vector3d::Zero(); ///< p1 - p0
    Eigen::Vector3d rotation_ = Eigen::Vector3d::Zero();    ///< log(R0' R1), in the start frame
    double duration_ = 1.0;
};

} // namespace orca::trajectory
