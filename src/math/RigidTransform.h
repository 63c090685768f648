#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

namespace orca::math {

/// R'R = I and det R = 1, within 1e-6.
inline bool isRotation(const Eigen::Matrix3d& R)
{
    return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0.0;
}

/// Finite, a rotation and a translation, and a last row [0 0 0 1].
inline bool isRigidTransform(const Eigen::Matrix4d& T)
{
    return T.allFinite() && isRotation(T.topLeftCorner<3, 3>()) &&
           T.bottomRows<1>().isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-12);
}

} // namespace orca::math
