#pragma once

#include <orca/math/Types.h>

#include <Eigen/Core>

namespace orca::locomotion {

/// A swing foot's pose from lift-off to touch-down: its horizontal position
/// and its rotation (about one axis, the relative rotation's) on a
/// minimum-jerk time scaling, its height the same plus an arc
///   z(u) = z0 + (z1 - z0) s(u) + h 64 u^3 (1 - u)^3,   u = t / T,
/// which peaks at h above the straight path at mid-swing. Every term has
/// zero first and second derivatives at u = 0 and 1: the foot leaves and
/// lands with zero velocity and acceleration, at the planned poses.
class SwingTrajectory {
public:
    SwingTrajectory() = default;
    /// `lift` >= 0 (m), `duration` > 0 (s); orca::Error otherwise.
    SwingTrajectory(const Eigen::Matrix4d& start, const Eigen::Matrix4d& end, double lift, double duration);

    /// At t in [0, duration] (held outside): the pose, and the velocity and
    /// acceleration [linear; angular] in world axes. No allocation.
    void sample(double t, Eigen::Matrix4d& pose, math::Vector6d& velocity, math::Vector6d& acceleration) const;
    double getDuration() const { return duration_; }

private:
    Eigen::Matrix4d start_ = Eigen::Matrix4d::Identity();
    Eigen::Vector3d displacement_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d rotation_ = Eigen::Vector3d::Zero(); ///< axis-angle of R_start' R_end, in the start's axes
    double lift_ = 0.0, duration_ = 1.0;
};

} // namespace orca::locomotion
