#pragma once

#include <orca/constraint/CollisionAvoidanceConstraint.h>

#include <string>
#include <utility>
#include <vector>

namespace orca::constraint {

/// Keeps the robot's links apart (see CollisionAvoidanceConstraint): every
/// pair of the collision geometries of its description (the URDF's
/// <collision> elements, a mesh taken as its convex hull) on links that are
/// neither one rigid body nor adjacent (joined by one moving joint), minus
/// the pairs an SRDF disables and those removed here.
class SelfCollisionConstraint : public CollisionAvoidanceConstraint {
public:
    explicit SelfCollisionConstraint(std::string name);

    /// An SRDF whose <disable_collisions link1 link2> pairs are not checked
    /// (a path or a package:// URI; none by default). orca::Error for a file
    /// that cannot be read.
    void setSrdf(const std::string& srdf);
    const std::string& getSrdf() const { return srdf_; }
    /// Leaves out the pairs between two links (in either order). orca::Error,
    /// once the robot is known, for a link it does not have.
    void removePair(const std::string& link_a, const std::string& link_b);
    const std::vector<std::pair<std::string, std::string>>& getRemovedPairs() const { return removed_; }
    /// Only the pairs with at least one of these links are checked (every
    /// pair by default): names or shell wildcard patterns ("arm_*"), each
    /// matching at least one link with a collision geometry (orca::Error
    /// otherwise, once the robot is known).
    void setLinks(const std::vector<std::string>& links);
    const std::vector<std::string>& getLinks() const { return links_; }
    /// The links of the pairs checked, one entry per pair (each link named
    /// by its frame), for a simulator to collide the same pairs.
    std::vector<std::pair<std::string, std::string>> getLinkPairs() const;

private:
    void buildScene(collision::CollisionScene& scene) override;

    std::string srdf_;
    std::vector<std::pair<std::string, std::string>> removed_;
    std::vector<std::string> links_;
};

} // namespace orca::constraint
