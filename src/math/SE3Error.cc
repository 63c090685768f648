#include <orca/math/SE3Error.h>

#include <Eigen/Geometry>

#include <cmath>

namespace orca::math {

Eigen::Vector3d log3(const Eigen::Matrix3d& R)
{
    const Eigen::AngleAxisd angle_axis(R);
    return angle_axis.angle() * angle_axis.axis();
}

Eigen::Matrix3d exp3(const Eigen::Vector3d& r)
{
    const double angle = r.norm();
    if (angle == 0.0)
        return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
}

Vector6d log6(const Eigen::Matrix3d& R, const Eigen::Vector3d& p)
{
    const Eigen::Vector3d w = log3(R);
    const double t = w.norm();
    const double c = t < 1e-4 ? 1.0 / 12.0 + t * t / 720.0 : (1.0 - 0.5 * t / std::tan(0.5 * t)) / (t * t);
    Vector6d twist;
    twist.head<3>() = p - 0.5 * w.cross(p) + c * w.cross(w.cross(p));
    twist.tail<3>() = w;
    return twist;
}

Vector6d poseError(const Eigen::Matrix4d& desired, const Eigen::Matrix4d& current)
{
    Vector6d error;
    error.head<3>() = desired.topRightCorner<3, 1>() - current.topRightCorner<3, 1>();
    error.tail<3>() = log3(desired.topLeftCorner<3, 3>() * current.topLeftCorner<3, 3>().transpose());
    return error;
}

} // namespace orca::math
