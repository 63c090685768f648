#include "collision/PairDistance.h"

#include <algorithm>

namespace orca::collision {

namespace {
// GJK's stopping tolerance (m). Polytopes converge exactly whatever it is;
// the derivatives through the witness points want the distance to far
// better than Coal's default 1e-6 on curved shapes.
constexpr double kTolerance = 1e-10;
// Below this distance (m) the points' difference no longer gives the normal.
constexpr double kNormalFromPoints = 1e-9;
} // namespace

PairDistance::PairDistance(int first, int second, const CollisionBody& a, const CollisionBody& b)
    : first_(first), second_(second), query_(a.shape.get(), b.shape.get())
{
    request_.gjk_tolerance = kTolerance;
    request_.epa_tolerance = kTolerance;
    request_.gjk_initial_guess = coal::GJKInitialGuess::CachedGuess;
}

bool PairDistance::mayComeWithin(const CollisionBody& a, const CollisionBody& b, double reach)
{
    const double moved = (a.travelled - first_travelled_) + (b.travelled - second_travelled_);
    if (lower_bound_ - moved >= reach)
        return false;
    const double spheres = (a.bounding_centre - b.bounding_centre).norm() - a.boundingRadius() - b.boundingRadius();
    if (spheres < reach && a.world_box.overlap(b.world_box))
        return true;
    // Beyond reach now: a lower bound for the next cycles.
    lower_bound_ = std::max(spheres, reach);
    first_travelled_ = a.travelled;
    second_travelled_ = b.travelled;
    return false;
}

void PairDistance::compute(const CollisionBody& a, const CollisionBody& b)
{
    result_.clear();
    query_(a.world_pose, b.world_pose, request_, result_);
    // The next query starts from this one's separating direction.
    request_.cached_gjk_guess = result_.cached_gjk_guess;
    request_.cached_support_func_guess = result_.cached_support_func_guess;
    distance_ = result_.min_distance;
    lower_bound_ = distance_;
    first_travelled_ = a.travelled;
    second_travelled_ = b.travelled;
    first_point_ = result_.nearest_points[0];
    second_point_ = result_.nearest_points[1];
    const Eigen::Vector3d between = second_point_ - first_point_;
    if (distance_ > kNormalFromPoints)
        normal_ = between / between.norm();
    else
        normal_ = result_.normal;
}

} // namespace orca::collision
