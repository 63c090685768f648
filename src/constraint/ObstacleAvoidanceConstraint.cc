#include <orca/common/Error.h>
#include <orca/constraint/ObstacleAvoidanceConstraint.h>
#include <orca/robot/PackagePaths.h>
#include <orca/robot/RobotModel.h>

#include "collision/CollisionScene.h"
#include "collision/ConvexShapes.h"
#include "collision/RobotGeometry.h"
#include "math/RigidTransform.h"

#include <coal/shape/geometric_shapes.h>

#include <algorithm>
#include <cmath>

namespace orca::constraint {

namespace {

struct ShapeName {
    Obstacle::Shape shape;
    const char* name;
    int sizes;
    const char* size_meaning;
};
constexpr ShapeName kShapes[] = {
    {Obstacle::Shape::Sphere, "sphere", 1, "[radius]"},
    {Obstacle::Shape::Box, "box", 3, "[x, y, z] side lengths"},
    {Obstacle::Shape::Capsule, "capsule", 2, "[radius, length]"},
    {Obstacle::Shape::Cylinder, "cylinder", 2, "[radius, length]"},
    {Obstacle::Shape::Mesh, "mesh", 3, "[sx, sy, sz] scale"},
};

const ShapeName& shapeName(Obstacle::Shape shape)
{
    return *std::find_if(std::begin(kShapes), std::end(kShapes), [&](const ShapeName& s) { return s.shape == shape; });
}

std::shared_ptr<const coal::CollisionGeometry> obstacleShape(const Obstacle& o)
{
    std::shared_ptr<coal::CollisionGeometry> shape;
    switch (o.shape) {
    case Obstacle::Shape::Sphere: shape = std::make_shared<coal::Sphere>(o.size[0]); break;
    case Obstacle::Shape::Box: shape = std::make_shared<coal::Box>(o.size[0], o.size[1], o.size[2]); break;
    case Obstacle::Shape::Capsule: shape = std::make_shared<coal::Capsule>(o.size[0], o.size[1]); break;
    case Obstacle::Shape::Cylinder: shape = std::make_shared<coal::Cylinder>(o.size[0], o.size[1]); break;
    case Obstacle::Shape::Mesh:
        return collision::meshHull(robot::resolvePackageUri(o.mesh), o.size.head<3>());
    }
    shape->computeLocalAABB();
    return shape;
}

} // namespace

Obstacle::Shape obstacleShapeFromString(const std::string& shape)
{
    std::string known;
    for (const auto& s : kShapes) {
        if (shape == s.name)
            return s.shape;
        known += std::string(known.empty() ? "" : ", ") + s.name;
    }
    throw Error("unknown obstacle shape '" + shape + "': expected one of " + known);
}

const char* toString(Obstacle::Shape shape) { return shapeName(shape).name; }

ObstacleAvoidanceConstraint::ObstacleAvoidanceConstraint(std::string name)
    : CollisionAvoidanceConstraint(std::move(name))
{
}

void ObstacleAvoidanceConstraint::setLinks(const std::vector<std::string>& links) { changeScene(links_, links); }

void ObstacleAvoidanceConstraint::addObstacle(const Obstacle& obstacle)
{
    const std::string what = "'" + getName() + "': obstacle '" + obstacle.name + "'";
    if (obstacle.name.empty())
        throw Error("'" + getName() + "': an obstacle needs a name");
    for (const auto& o : obstacles_)
        if (o.name == obstacle.name)
            throw Error(what + " is already there: expected a new name");
    const auto& shape = shapeName(obstacle.shape);
    const auto& size = obstacle.size;
    if (size.size() != shape.sizes || !size.allFinite() || !(size.array() > 0.0).all())
        throw Error(what + ": a " + shape.name + " takes " + shape.size_meaning + ", " + std::to_string(shape.sizes) +
                    " finite values > 0; got " + std::to_string(size.size()) + " values");
    if (obstacle.shape == Obstacle::Shape::Mesh && obstacle.mesh.empty())
        throw Error(what + ": a mesh obstacle needs its file");
    if (!math::isRigidTransform(obstacle.pose) || !obstacle.velocity.allFinite())
        throw Error(what + ": its pose is not a rigid transform or its velocity is not finite");
    try {
        obstacleShape(obstacle); // reads a mesh now, so that a bad file fails here
    } catch (const Error& e) {
        throw Error(what + ": " + e.what());
    }
    auto obstacles = obstacles_;
    obstacles.push_back(obstacle);
    changeScene(obstacles_, std::move(obstacles));
}

bool ObstacleAvoidanceConstraint::setObstaclePose(const std::string& name, const Eigen::Matrix4d& pose,
                                                  const Eigen::Matrix<double, 6, 1>& velocity)
{
    if (!math::isRigidTransform(pose) || !velocity.allFinite())
        return false;
    for (std::size_t i = 0; i < obstacles_.size(); ++i) {
        if (obstacles_[i].name != name)
            continue;
        obstacles_[i].pose = pose;
        obstacles_[i].velocity = velocity;
        if (i < obstacle_body_.size())
            scene().placeWorldBody(obstacle_body_[i], pose, velocity);
        return true;
    }
    return false;
}

void ObstacleAvoidanceConstraint::buildScene(collision::CollisionScene& scene)
{
    auto& geometry = robotGeometry();
    std::vector<int> robot_bodies;
    if (links_.empty()) {
        for (std::size_t i = 0; i < geometry.bodies().size(); ++i)
            robot_bodies.push_back(static_cast<int>(i));
    }
    for (const auto& link : links_) {
        const auto on = collision::bodiesMatching(geometry, link, getName(), robot().getName());
        robot_bodies.insert(robot_bodies.end(), on.begin(), on.end());
    }
    std::vector<int> in_scene;
    for (const int b : robot_bodies)
        in_scene.push_back(scene.addBody(geometry.bodies()[b]));
    obstacle_body_.clear();
    for (const auto& o : obstacles_) {
        collision::CollisionBody body;
        body.name = o.name;
        body.shape = obstacleShape(o);
        obstacle_body_.push_back(scene.addBody(std::move(body)));
        scene.placeWorldBody(obstacle_body_.back(), o.pose, o.velocity);
    }
    for (const int r : in_scene)
        for (const int o : obstacle_body_)
            scene.addPair(r, o);
}

} // namespace orca::constraint
