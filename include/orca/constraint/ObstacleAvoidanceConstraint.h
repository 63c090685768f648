#pragma once

#include <orca/constraint/CollisionAvoidanceConstraint.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace orca::constraint {

/// A shape in the world the robot keeps away from.
struct Obstacle {
    enum class Shape { Sphere, Box, Capsule, Cylinder, Mesh };
    std::string name;
    Shape shape = Shape::Sphere;
    /// Sphere: [radius]; box: [x, y, z] side lengths; capsule and cylinder:
    /// [radius, length] along their z axis; mesh: [sx, sy, sz] scale (m).
    Eigen::VectorXd size;
    std::string mesh; ///< a mesh's file (path or package:// URI)
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity(); ///< world_H_obstacle
    /// [linear; angular] of its origin, world axes (a moving obstacle's).
    Eigen::Matrix<double, 6, 1> velocity = Eigen::Matrix<double, 6, 1>::Zero();
};

/// "sphere", "box", "capsule", "cylinder" or "mesh"; orca::Error for another name.
Obstacle::Shape obstacleShapeFromString(const std::string& shape);
const char* toString(Obstacle::Shape shape);

/// Keeps chosen links of the robot away from obstacles (see
/// CollisionAvoidanceConstraint): each pair of a link's collision geometry
/// (its URDF <collision> elements, a mesh as its convex hull) and an
/// obstacle. An obstacle's pose and velocity may change every cycle.
class ObstacleAvoidanceConstraint : public CollisionAvoidanceConstraint {
public:
    explicit ObstacleAvoidanceConstraint(std::string name);

    /// The links kept away (every link with a collision geometry by
    /// default): names or shell wildcard patterns ("arm_*"). orca::Error,
    /// once the robot is known, for one that matches no link with a
    /// collision geometry.
    void setLinks(const std::vector<std::string>& links);
    const std::vector<std::string>& getLinks() const { return links_; }
    /// orca::Error for an empty or repeated name, a size that is not the
    /// shape's (positive, finite), a mesh that cannot be read or a pose that
    /// is not a rigid transform.
    void addObstacle(const Obstacle& obstacle);
    const std::vector<Obstacle>& getObstacles() const { return obstacles_; }
    /// Moves an obstacle (for the control loop: no allocation, no throw).
    /// False, and nothing changed, for an unknown name or a pose that is not
    /// a rigid transform or a velocity that is not finite.
    bool setObstaclePose(const std::string& name, const Eigen::Matrix4d& pose,
                         const Eigen::Matrix<double, 6, 1>& velocity = Eigen::Matrix<double, 6, 1>::Zero());

private:
    void buildScene(collision::CollisionScene& scene) override;

    std::vector<std::string> links_;
    std::vector<Obstacle> obstacles_;
    std::vector<int> obstacle_body_; ///< per obstacle, its body in the scene
};

} // namespace orca::constraint
