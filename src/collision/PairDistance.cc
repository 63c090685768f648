#include "collision/PairDistance.h"

#include <algorithm>

namespace orca::collision {

namespace {
// GJK's stopping tolerance (m). Polytopes converge exactly whatever it is;
// the derivatives through the witness points want the distance to far
// better than Coal's default 1e-6 on curved shapes.
constexpr double kTolerance = 1e-10;
// GJK's iterations at most (Coal's default).
constexpr std::size_t kIterations = 128;
// Below this distance (m) the points' difference no longer gives the normal.
constexpr double kNormalFromPoints = 1e-9;

const coal::ShapeBase& convex(const CollisionBody& body)
{
    // RobotGeometry and the obstacles make every shape convex (convexShape).
    return dynamic_cast<const coal::ShapeBase&>(*body.shape);
}
} // namespace

PairDistance::PairDistance(int first, int second, const CollisionBody& a, const CollisionBody& b)
    : first_(first), second_(second), first_shape_(&convex(a)), second_shape_(&convex(b)),
      gjk_(kIterations, kTolerance), query_(a.shape.get(), b.shape.get())
{
    request_.gjk_tolerance = kTolerance;
    request_.epa_tolerance = kTolerance;
    request_.gjk_initial_guess = coal::GJKInitialGuess::CachedGuess;
    // Sizes the support functions' buffers (a hull's hill climbing) now.
    difference_.set(first_shape_, second_shape_);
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
    if (!runGjk(a.world_pose, b.world_pose)) {
        computeOverlap(a, b);
    } else {
        coal::Vec3s first, second, normal;
        gjk_.getWitnessPointsAndNormal(difference_, first, second, normal);
        distance_ = gjk_.distance;
        first_point_ = a.world_pose.transform(first);
        second_point_ = a.world_pose.transform(second);
        normal_ = a.world_pose.getRotation() * normal;
        guess_ = gjk_.ray;
        support_hint_ = gjk_.support_hint;
    }
    lower_bound_ = distance_;
    first_travelled_ = a.travelled;
    second_travelled_ = b.travelled;
    const Eigen::Vector3d between = second_point_ - first_point_;
    if (distance_ > kNormalFromPoints)
        normal_ = between / between.norm();
}

bool PairDistance::runGjk(const coal::Transform3s& a, const coal::Transform3s& b)
{
    // In a's frame (b relative to it), from the last separating direction.
    difference_.set(first_shape_, second_shape_, a, b);
    // Separated, or overlapping by the swept radii only (a sphere's, a
    // capsule's: GJK has the depth then); the cores overlapping need EPA.
    using Status = coal::details::GJK::Status;
    const Status status = gjk_.evaluate(difference_, guess_, support_hint_);
    return status == Status::NoCollision || status == Status::CollisionWithPenetrationInformation;
}

double PairDistance::distanceAt(const coal::Transform3s& a, const coal::Transform3s& b)
{
    if (runGjk(a, b))
        return gjk_.distance;
    coal::DistanceResult result;
    query_(a, b, request_, result);
    return result.min_distance;
}

double PairDistance::secondDerivativeUnderTwists(const CollisionBody& a, const CollisionBody& b, double step)
{
    const double ahead = distanceAt(a.poseAfter(step), b.poseAfter(step));
    const double behind = distanceAt(a.poseAfter(-step), b.poseAfter(-step));
    return (ahead - 2.0 * distance_ + behind) / (step * step);
}

void PairDistance::computeOverlap(const CollisionBody& a, const CollisionBody& b)
{
    result_.clear();
    query_(a.world_pose, b.world_pose, request_, result_);
    distance_ = result_.min_distance;
    first_point_ = result_.nearest_points[0];
    second_point_ = result_.nearest_points[1];
    normal_ = result_.normal;
}

} // namespace orca::collision
