#include "collision/RobotGeometry.h"

#include "collision/ConvexShapes.h"

#include <orca/common/Error.h>
#include <orca/robot/PackagePaths.h>
#include <orca/robot/RobotModel.h>

#include <pinocchio/geometry.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/srdf.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <fnmatch.h>

#include <algorithm>
#include <sstream>

namespace orca::collision {

struct RobotGeometry::Impl {
    pinocchio::Model model;
    pinocchio::GeometryModel geometry;
    std::vector<pinocchio::CollisionPair> all_pairs;
};

RobotGeometry::RobotGeometry(const robot::RobotModel& robot) : impl_(std::make_unique<Impl>())
{
    auto& model = impl_->model;
    auto& geometry = impl_->geometry;
    try {
        // A fixed-base model of the same description: only the links'
        // frames and the geometries' placements in them are read from it.
        pinocchio::urdf::buildModelFromXML(robot.getUrdfXml(), model);
        std::istringstream xml(robot.getUrdfXml());
        pinocchio::urdf::buildGeom(model, xml, pinocchio::COLLISION, geometry, robot::packageSearchRoots());
    } catch (const std::exception& e) {
        throw Error("robot '" + robot.getName() + "': its collision geometries cannot be read: " + e.what());
    }
    for (const auto& object : geometry.geometryObjects) {
        const auto& frame = model.frames[object.parentFrame];
        CollisionBody body;
        body.name = object.name;
        body.frame_name = frame.name;
        body.frame = robot.getFrameIndex(frame.name);
        body.frame_H_shape = (frame.placement.inverse() * object.placement).toHomogeneousMatrix();
        body.shape = convexShape(object.geometry, robot.getName() + "'s geometry '" + object.name + "'");
        bodies_.push_back(std::move(body));
    }
    // Pinocchio pairs the geometries of different joints; adjacent links
    // (a joint's child and its parent) touch by design.
    geometry.addAllCollisionPairs();
    for (std::size_t k = geometry.collisionPairs.size(); k-- > 0;) {
        const auto& pair = geometry.collisionPairs[k];
        const auto a = geometry.geometryObjects[pair.first].parentJoint;
        const auto b = geometry.geometryObjects[pair.second].parentJoint;
        if (model.parents[a] == b || model.parents[b] == a)
            geometry.removeCollisionPair(pair);
    }
    impl_->all_pairs = geometry.collisionPairs;
    readPairs();
}

void RobotGeometry::restorePairs()
{
    // Through Pinocchio's own calls, which keep its pair index up to date.
    impl_->geometry.removeAllCollisionPairs();
    for (const auto& pair : impl_->all_pairs)
        impl_->geometry.addCollisionPair(pair);
    readPairs();
}

RobotGeometry::~RobotGeometry() = default;

void RobotGeometry::readPairs()
{
    pairs_.clear();
    for (const auto& pair : impl_->geometry.collisionPairs)
        pairs_.emplace_back(static_cast<int>(pair.first), static_cast<int>(pair.second));
}

std::vector<int> RobotGeometry::bodiesOn(const std::string& pattern) const
{
    std::vector<int> on;
    for (std::size_t i = 0; i < bodies_.size(); ++i)
        if (fnmatch(pattern.c_str(), bodies_[i].frame_name.c_str(), 0) == 0)
            on.push_back(static_cast<int>(i));
    return on;
}

void RobotGeometry::keepPairsWith(const std::vector<int>& bodies)
{
    const auto among = [&](std::size_t body) {
        return std::find(bodies.begin(), bodies.end(), static_cast<int>(body)) != bodies.end();
    };
    auto& geometry = impl_->geometry;
    for (std::size_t k = geometry.collisionPairs.size(); k-- > 0;) {
        const auto pair = geometry.collisionPairs[k];
        if (!among(pair.first) && !among(pair.second))
            geometry.removeCollisionPair(pair);
    }
    readPairs();
}

void RobotGeometry::removeSrdfPairs(const std::string& srdf)
{
    const std::string path = robot::resolvePackageUri(srdf);
    try {
        pinocchio::srdf::removeCollisionPairs(impl_->model, impl_->geometry, path);
    } catch (const std::exception& e) {
        throw Error("cannot read the SRDF '" + srdf + "'" + (path != srdf ? " (resolved to '" + path + "')" : "") +
                    ": " + e.what());
    }
    readPairs();
}

int RobotGeometry::removeLinkPair(const std::string& link_a, const std::string& link_b)
{
    int removed = 0;
    auto& geometry = impl_->geometry;
    for (std::size_t k = geometry.collisionPairs.size(); k-- > 0;) {
        const auto pair = geometry.collisionPairs[k];
        const auto& a = bodies_[pair.first].frame_name;
        const auto& b = bodies_[pair.second].frame_name;
        if ((a == link_a && b == link_b) || (a == link_b && b == link_a)) {
            geometry.removeCollisionPair(pair);
            ++removed;
        }
    }
    readPairs();
    return removed;
}

std::vector<int> bodiesMatching(const RobotGeometry& geometry, const std::string& pattern, const std::string& who,
                                const std::string& robot)
{
    auto on = geometry.bodiesOn(pattern);
    if (on.empty())
        throw Error("'" + who + "': no link of robot '" + robot +
                    "' with a collision geometry matches '" + pattern +
                    "': expected the name (or a wildcard pattern) of a link with a <collision> element");
    return on;
}

} // namespace orca::collision
