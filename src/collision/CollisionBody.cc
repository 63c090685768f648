#include "collision/CollisionBody.h"

#include <orca/robot/RobotModel.h>

#include <algorithm>
#include <cmath>

namespace orca::collision {

void CollisionBody::place(const robot::RobotModel& robot, double box_margin, bool twist)
{
    if (onRobot()) {
        const Eigen::Matrix4d world_H_shape = robot.getTransform(frame) * frame_H_shape;
        world_pose.setRotation(world_H_shape.topLeftCorner<3, 3>());
        world_pose.setTranslation(world_H_shape.topRightCorner<3, 1>());
    }
    if (twist) { // the frame's velocity at its origin, moved to the world's
        const Eigen::Matrix<double, 6, 1> velocity = onRobot() ? robot.getFrameVelocity(frame) : world_velocity;
        const Eigen::Vector3d origin = onRobot() ? robot.getTransform(frame).topRightCorner<3, 1>().eval()
                                                 : world_pose.getTranslation();
        world_twist.tail<3>() = velocity.tail<3>();
        world_twist.head<3>() = velocity.head<3>() - velocity.tail<3>().cross(origin);
    }
    const Eigen::Vector3d centre = world_pose.transform(shape->aabb_center);
    if (placed_) {
        const Eigen::Matrix3d turn = previous_pose_.getRotation().transpose() * world_pose.getRotation();
        const double angle = std::acos(std::clamp(0.5 * (turn.trace() - 1.0), -1.0, 1.0));
        travelled += (centre - bounding_centre).norm() + boundingRadius() * angle;
    }
    placed_ = true;
    previous_pose_ = world_pose;
    bounding_centre = centre;

    const auto& box = shape->aabb_local;
    world_box.axes = world_pose.getRotation();
    world_box.To = world_pose.transform(0.5 * (box.min_ + box.max_));
    world_box.extent = 0.5 * (box.max_ - box.min_) + Eigen::Vector3d::Constant(box_margin);
}

coal::Transform3s CollisionBody::poseAfter(double time) const
{
    // exp(time [omega, v]) world_pose: the rotation by Rodrigues, the
    // translation through SE(3)'s left Jacobian V.
    const Eigen::Vector3d w = time * world_twist.tail<3>(), v = time * world_twist.head<3>();
    const double angle = w.norm();
    Eigen::Matrix3d hat;
    hat << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity(), V = Eigen::Matrix3d::Identity();
    if (angle > 1e-12) {
        const double a = std::sin(angle) / angle, b = (1.0 - std::cos(angle)) / (angle * angle);
        R += a * hat + b * hat * hat;
        V += b * hat + (1.0 - a) / (angle * angle) * hat * hat;
    }
    coal::Transform3s moved;
    moved.setRotation(R * world_pose.getRotation());
    moved.setTranslation(R * world_pose.getTranslation() + V * v);
    return moved;
}

} // namespace orca::collision
