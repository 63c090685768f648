#include <orca/math/SE3Error.h>

#include <Eigen/Geometry>

namespace orca::math {

Eigen::Vector3d log3(const Eigen::Matrix3d& R)
{
    const Eigen::AngleAxisd angle_axis(R);
    return angle_axis.angle() * angle_axis.axis();
}

Vector6d poseError(const Eigen::Matrix4d& desired, const Eigen::Matrix4d& current)
{
    Vector6d error;
    error.head<3>() = desired.topRightCorner<3, 1>() - current.topRightCorner<3, 1>();
    error.tail<3>() = log3(desired.topLeftCorner<3, 3>() * current.topLeftCorner<3, 3>().transpose());
    return error;
}

} // namespace orca::math
