#include <orca/common/Error.h>
#include <orca/configuration/ConfigurationNode.h>
#include <orca/constraint/ObstacleAvoidanceConstraint.h>
#include <orca/constraint/SelfCollisionConstraint.h>

#include "configuration/Loaders.h"

namespace orca::common {

namespace {
using Keys = std::vector<TypeDescription::Key>;

Keys distanceKeys()
{
    return {
        {"minimum_distance", "0.02", "0.01", "d_s: the distance kept between the shapes, m"},
        {"influence_distance", "0.08", "0.05", "d_i: below it a pair is bounded, m"},
        {"damping", "0.5", "0.5", "xi: the approach speed allowed at d_i, falling to 0 at d_s, m/s"},
        {"max_rows", "16", "16", "the row budget: at most this many pairs, the closest, bounded in a cycle"},
        {"exact_acceleration", "true", "false",
         "d_ddot's bias exact (two more distance queries per bounded pair) or to first order"},
    };
}

void loadDistanceKeys(constraint::CollisionAvoidanceConstraint& constraint, const ConfigurationNode& node)
{
    const double minimum = node.getDouble("minimum_distance", constraint.getMinimumDistance());
    const double influence = node.getDouble("influence_distance", constraint.getInfluenceDistance());
    // In the order that keeps minimum < influence at each step.
    node.guard(node.has("minimum_distance") ? "minimum_distance" : "influence_distance", [&] {
        if (minimum < constraint.getInfluenceDistance()) {
            constraint.setMinimumDistance(minimum);
            constraint.setInfluenceDistance(influence);
        } else {
            constraint.setInfluenceDistance(influence);
            constraint.setMinimumDistance(minimum);
        }
    });
    setIfPresent(node, "damping", constraint.getDamping(), [&](double xi) { constraint.setDamping(xi); });
    setIfPresent(node, "max_rows", constraint.getMaximumRows(), [&](int rows) { constraint.setMaximumRows(rows); });
    if (node.has("exact_acceleration"))
        constraint.setExactAcceleration(node.getBool("exact_acceleration", constraint.isExactAcceleration()));
}
} // namespace

TypeDescription selfCollisionConstraintDescription()
{
    return {"The robot's links kept apart: every pair of its collision geometries (a mesh as its convex "
            "hull) on links neither adjacent nor in the SRDF's disabled pairs, by a velocity damper on "
            "their distance.",
            joinKeys({{{"srdf", "package://example-robot-data/robots/talos_data/srdf/talos.srdf", "none",
                        "an SRDF whose <disable_collisions> pairs are not checked"},
                       {"removed_pairs", "[{link1: arm_left_5_link, link2: torso_2_link}]", "none",
                        "more pairs of links not checked, as the SRDF names them"},
                       {"links", "[\"arm_*\", \"gripper_*\"]", "every link",
                        "only the pairs with one of these links are checked (names or wildcard patterns)"}},
                      distanceKeys()})};
}

TypeDescription obstacleAvoidanceConstraintDescription()
{
    return {"Chosen links kept away from obstacles in the world (sphere, box, capsule, cylinder, mesh), by a "
            "velocity damper on their distance.",
            joinKeys({{{"links", "[gripper_left_base_link, \"arm_left_[67]_link\"]", "every link with a collision geometry",
                        "the links kept away (names or wildcard patterns)"},
                       {"obstacles", "[{name: box, shape: box, size: [0.2, 0.6, 0.4], pose: {position: [0.5, 0.0, 0.2]}}]",
                        "none",
                        "each obstacle: name; shape (sphere, box, capsule, cylinder, mesh); size (sphere [r], box "
                        "[x, y, z] sides, capsule and cylinder [r, length] along z, mesh [sx, sy, sz] scale, m); "
                        "mesh (its file, for a mesh); pose {position, orientation [qw, qx, qy, qz]} in the world"}},
                      distanceKeys()})};
}

void loadSelfCollisionConstraint(constraint::SelfCollisionConstraint& constraint, const ConfigurationNode& node)
{
    loadDistanceKeys(constraint, node);
    if (node.has("srdf")) {
        const std::string srdf = node.getString("srdf");
        node.guard("srdf", [&] { constraint.setSrdf(srdf); });
    }
    if (node.has("links")) {
        const auto links = node.getStringList("links");
        node.guard("links", [&] { constraint.setLinks(links); });
    }
    if (node.has("removed_pairs"))
        for (const auto& pair : node.sequence("removed_pairs")) {
            const std::string a = pair.getString("link1"), b = pair.getString("link2");
            pair.guard("", [&] { constraint.removePair(a, b); });
        }
}

void loadObstacleAvoidanceConstraint(constraint::ObstacleAvoidanceConstraint& constraint,
                                     const ConfigurationNode& node)
{
    loadDistanceKeys(constraint, node);
    if (node.has("links")) {
        const auto links = node.getStringList("links");
        node.guard("links", [&] { constraint.setLinks(links); });
    }
    if (node.has("obstacles"))
        for (const auto& item : node.sequence("obstacles")) {
            constraint::Obstacle obstacle;
            obstacle.name = item.getString("name");
            const std::string shape = item.getString("shape");
            if (shape.empty())
                continue; // reported as missing
            try {
                obstacle.shape = constraint::obstacleShapeFromString(shape);
            } catch (const Error& e) {
                item.reportError("shape", e.what());
                continue;
            }
            obstacle.size = obstacle.shape == constraint::Obstacle::Shape::Mesh && !item.has("size")
                                ? Eigen::VectorXd::Ones(3)
                                : item.getVector("size", -1);
            obstacle.mesh = item.getString("mesh", "");
            obstacle.pose = item.getPose("pose");
            item.guard("", [&] { constraint.addObstacle(obstacle); });
        }
}

} // namespace orca::common
