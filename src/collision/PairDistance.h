#pragma once

#include "collision/CollisionBody.h"

#include <coal/collision_data.h>
#include <coal/distance.h>
#include <coal/narrowphase/gjk.h>
#include <coal/narrowphase/minkowski_difference.h>

#include <Eigen/Core>

#include <limits>

namespace orca::collision {

/// The distance between two bodies by Coal: its GJK on their convex shapes,
/// warm-started from the last query's separating direction, without
/// allocating. Shapes whose cores overlap (a pair that starts in contact, or
/// a constraint that could not hold) need EPA's depth: Coal's whole query,
/// which allocates inside Coal (its release build constructs the exception
/// object of each of its checks, a string, even when the check passes).
class PairDistance {
public:
    PairDistance(int first, int second, const CollisionBody& a, const CollisionBody& b);

    int first() const { return first_; }
    int second() const { return second_; }
    /// False when the bodies are surely farther apart than `reach` at their
    /// current placement (their boxes grown by reach / 2 each): their
    /// distance needs no query then. True when they may not be, and then
    /// compute() is due. Cheap first: the last distance known, less how far
    /// either body may have moved since (CollisionBody::travelled); then
    /// their bounding spheres; then their boxes.
    bool mayComeWithin(const CollisionBody& a, const CollisionBody& b, double reach);
    /// The distance at the bodies' current poses (negative: the depth of
    /// their overlap), its witness points on each body (world coordinates)
    /// and the unit normal from the first to the second.
    void compute(const CollisionBody& a, const CollisionBody& b);
    double distance() const { return distance_; }
    /// The second time derivative of the distance while both bodies move by
    /// their constant world twists (central differences of GJK's distance
    /// over +-`step` s): the part of d_ddot the witness points' sliding and
    /// the normal's turning make. Leaves compute()'s results as they were.
    double secondDerivativeUnderTwists(const CollisionBody& a, const CollisionBody& b, double step);
    const Eigen::Vector3d& firstPoint() const { return first_point_; }
    const Eigen::Vector3d& secondPoint() const { return second_point_; }
    const Eigen::Vector3d& normal() const { return normal_; }

private:
    /// Overlapping: Coal's query with EPA, its witness points and normal.
    void computeOverlap(const CollisionBody& a, const CollisionBody& b);
    /// GJK at these poses (no allocation); false when the cores overlap and
    /// only EPA (Coal's whole query) has the distance.
    bool runGjk(const coal::Transform3s& a, const coal::Transform3s& b);
    /// GJK's distance at these poses (Coal's query when the cores overlap).
    double distanceAt(const coal::Transform3s& a, const coal::Transform3s& b);

    int first_, second_;
    const coal::ShapeBase* first_shape_;
    const coal::ShapeBase* second_shape_;
    coal::details::MinkowskiDiff difference_;
    coal::details::GJK gjk_;
    coal::Vec3s guess_ = coal::Vec3s::UnitX();
    coal::support_func_guess_t support_hint_ = coal::support_func_guess_t::Zero();
    // A lower bound of the distance when the bodies had travelled so far.
    double lower_bound_ = -std::numeric_limits<double>::infinity();
    double first_travelled_ = 0.0, second_travelled_ = 0.0;
    coal::ComputeDistance query_;
    coal::DistanceRequest request_;
    coal::DistanceResult result_;
    double distance_ = 0.0;
    Eigen::Vector3d first_point_ = Eigen::Vector3d::Zero(), second_point_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal_ = Eigen::Vector3d::UnitZ();
};

} // namespace orca::collision
