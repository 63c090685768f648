#pragma once

#include "collision/CollisionBody.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace orca::robot {
class RobotModel;
}

namespace orca::collision {

/// The collision geometries of a robot's description (its <collision>
/// elements, read by Pinocchio), each a convex body on its link's frame: a
/// mesh is taken as its convex hull, as MuJoCo takes it, because the
/// distance between convex shapes costs microseconds where a mesh's BVH
/// costs a millisecond. Also which pairs of them are checked.
class RobotGeometry {
public:
    /// Throws orca::Error naming the robot when a mesh cannot be read.
    explicit RobotGeometry(const robot::RobotModel& robot);
    ~RobotGeometry();

    const std::vector<CollisionBody>& bodies() const { return bodies_; }
    /// The bodies on the links a pattern matches (a name, or a shell
    /// wildcard pattern such as "arm_*"), as indices into bodies(); none when
    /// no link with a geometry matches.
    std::vector<int> bodiesOn(const std::string& pattern) const;
    /// Keeps only the pairs with a body among `bodies`.
    void keepPairsWith(const std::vector<int>& bodies);
    /// Every pair of bodies on links that are neither the same rigid body
    /// nor adjacent (joined by one moving joint), minus the pairs removed.
    const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
    /// Leaves out the pairs an SRDF's <disable_collisions> name (a path or a
    /// package:// URI). Throws orca::Error for an unreadable file.
    void removeSrdfPairs(const std::string& srdf);
    /// Leaves out the pairs between two links; returns how many there were.
    int removeLinkPair(const std::string& link_a, const std::string& link_b);
    /// Every pair back, as at construction.
    void restorePairs();

private:
    struct Impl; // Pinocchio's model and geometry model, for the SRDF
    std::unique_ptr<Impl> impl_;
    std::vector<CollisionBody> bodies_;
    std::vector<std::pair<int, int>> pairs_;
    void readPairs();
};

/// geometry.bodiesOn(pattern), or an orca::Error naming `who` (the
/// constraint asking) and the robot when it is empty.
std::vector<int> bodiesMatching(const RobotGeometry& geometry, const std::string& pattern, const std::string& who,
                                const std::string& robot);

} // namespace orca::collision
