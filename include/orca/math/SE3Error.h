#pragma once

#include <orca/math/Types.h>

#include <Eigen/Core>

namespace orca::math {

/// Rotation vector of R (axis * angle, angle in [0, pi]): the inverse of the
/// exponential map on SO(3).
Eigen::Vector3d log3(const Eigen::Matrix3d& R);

/// The rotation whose rotation vector is r (axis * angle): SO(3)'s exponential.
Eigen::Matrix3d exp3(const Eigen::Vector3d& r);

/// The twist [v; w] (in the motion's own frame) whose exponential is the
/// rigid motion (R, p): the inverse of SE(3)'s exponential map,
///   w = log3(R),  v = V(w)^-1 p,  V^-1 = I - [w]x / 2 + c(|w|) [w]x^2,
///   c(t) = (1 - (t / 2) cot(t / 2)) / t^2  (1/12 + t^2/720 near 0).
/// A motion in a plane has the plane's SE(2) exponential coordinates.
Vector6d log6(const Eigen::Matrix3d& R, const Eigen::Vector3d& p);

/// Error taking the pose `current` to `desired`, both world_H_frame (4x4),
/// as a 6-vector in world-aligned axes at the frame origin:
///   [ p_desired - p_current ; log3(R_desired R_current') ]
/// so that a twist equal to (gain * error) reduces it.
Vector6d poseError(const Eigen::Matrix4d& desired, const Eigen::Matrix4d& current);

} // namespace orca::math
