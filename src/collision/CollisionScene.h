#pragma once

#include "collision/CollisionBody.h"
#include "collision/PairDistance.h"

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <vector>

namespace orca::robot {
class RobotModel;
}

namespace orca::collision {

/// The bodies a collision constraint checks and the pairs of them, with
/// each cycle's closest pairs.
class CollisionScene {
public:
    /// Returns the body's index.
    int addBody(CollisionBody body);
    void addPair(int first, int second);
    std::vector<CollisionBody>& bodies() { return bodies_; }
    const std::vector<CollisionBody>& bodies() const { return bodies_; }
    int pairCount() const { return static_cast<int>(pairs_.size()); }
    const PairDistance& pair(int k) const { return *pairs_[k]; }
    PairDistance& pair(int k) { return *pairs_[k]; }
    /// Moves a world body (its next update() accounts for the move).
    void placeWorldBody(int body, const Eigen::Matrix4d& pose, const Eigen::Matrix<double, 6, 1>& velocity);
    /// Sizes the cycle's scratch for `budget` pairs (configuration time).
    void reserve(int budget);

    /// Places the robot's bodies at its current state and queries the pairs
    /// that may have come within `reach` (PairDistance::mayComeWithin);
    /// closest() then holds the pairs closer than `reach`, closest first, at
    /// most `budget`. No allocation once reserved.
    /// `twists`: the bodies' world twists too (CollisionBody::place).
    void update(const robot::RobotModel& robot, double reach, int budget, bool twists);
    const std::vector<int>& closest() const { return closest_; }
    /// The smallest distance queried (+inf when none was).
    double smallestDistance() const { return smallest_; }

    /// Per pair: the damping it entered the reach with (0 while it is
    /// outside, which update() sets).
    std::vector<double>& entryDamping() { return entry_damping_; }

private:
    std::vector<CollisionBody> bodies_;
    std::vector<std::unique_ptr<PairDistance>> pairs_;
    std::vector<int> within_; ///< this cycle's pairs closer than the reach
    std::vector<int> closest_;
    std::vector<double> entry_damping_;
    double smallest_ = std::numeric_limits<double>::infinity();
};

} // namespace orca::collision
