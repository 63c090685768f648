#include "collision/CollisionBody.h"

#include <orca/robot/RobotModel.h>

#include <algorithm>
#include <cmath>

namespace orca::collision {

void CollisionBody::place(const robot::RobotModel& robot, double box_margin)
{
    if (onRobot()) {
        const Eigen::Matrix4d world_H_shape = robot.getTransform(frame) * frame_H_shape;
        world_pose.setRotation(world_H_shape.topLeftCorner<3, 3>());
        world_pose.setTranslation(world_H_shape.topRightCorner<3, 1>());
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

} // namespace orca::collision
