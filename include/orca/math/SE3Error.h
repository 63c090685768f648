#pragma once

#include <orca/math/Types.h>

#include <Eigen/Core>

namespace orca::math {

/// Rotation vector of R (axis * angle, angle in [0, pi]): the inverse of the
/// exponential map on SO(3).
Eigen::Vector3d log3(const Eigen::Matrix3d& R);

/// Error taking the pose `current` to `desired`, both world_H_frame (4x4),
/// as a 6-vector in world-aligned axes at the frame origin:
///   [ p_desired - p_current ; log3(R_desired R_current') ]
/// so that a twist equal to (gain * error) reduces it.
Vector6d poseError(const Eigen::Matrix4d& desired, const Eigen::Matrix4d& current);

} // namespace orca::math
