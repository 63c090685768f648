#pragma once

#include <coal/BV/OBB.h>
#include <coal/collision_object.h>
#include <coal/math/transform.h>

#include <Eigen/Core>

#include <memory>
#include <string>

namespace orca::robot {
class RobotModel;
}

namespace orca::collision {

/// A convex shape fixed to one of the robot's frames (frame >= 0, placed by
/// frame_H_shape in it) or to the world (frame -1, placed by world_pose
/// itself), at the pose of the robot's current state once place() has run.
struct CollisionBody {
    std::string name;
    std::string frame_name; ///< empty for the world
    int frame = -1;
    Eigen::Matrix4d frame_H_shape = Eigen::Matrix4d::Identity();
    std::shared_ptr<const coal::CollisionGeometry> shape;
    coal::Transform3s world_pose;
    /// The velocity of a world body's origin [linear; angular] (world axes).
    Eigen::Matrix<double, 6, 1> world_velocity = Eigen::Matrix<double, 6, 1>::Zero();

    bool onRobot() const { return frame >= 0; }
    /// world_pose from the robot's current state (a world body keeps the
    /// pose it was given), then the bounds below, and with `twist`,
    /// world_twist. No allocation.
    void place(const robot::RobotModel& robot, double box_margin, bool twist);

    double boundingRadius() const { return shape->aabb_radius; }
    /// The centre of the sphere bounding the shape, world coordinates.
    Eigen::Vector3d bounding_centre = Eigen::Vector3d::Zero();
    /// The box bounding the shape in its own axes, grown by the margin on
    /// every side, at world_pose.
    coal::OBB world_box;
    /// The body's velocity as a twist about the world's origin, [v; omega]
    /// (v: the velocity of the body's point at the origin), set by place()
    /// when asked.
    Eigen::Matrix<double, 6, 1> world_twist = Eigen::Matrix<double, 6, 1>::Zero();
    /// world_pose moved by the constant world twist for `time` seconds.
    coal::Transform3s poseAfter(double time) const;
    /// A bound on how far any point of the shape has moved since the first
    /// placement (m): the sum over the placements of the centre's
    /// displacement plus the radius times the rotation's angle.
    double travelled = 0.0;

private:
    bool placed_ = false;
    coal::Transform3s previous_pose_;
};

} // namespace orca::collision
