#include <orca/common/Error.h>
#include <orca/locomotion/FootstepPlan.h>

#include "math/RigidTransform.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace orca::locomotion {

namespace {
const char* name(Side side) { return side == Side::Left ? "left" : "right"; }

/// A pose on the ground: at (x, y, z), turned by yaw about the vertical.
Eigen::Matrix4d groundPose(const Eigen::Vector3d& position, double yaw)
{
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose.topLeftCorner<3, 3>() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.topRightCorner<3, 1>() = position;
    return pose;
}
} // namespace

FootstepPlan::FootstepPlan(const Eigen::Matrix4d& left_start, const Eigen::Matrix4d& right_start,
                           std::vector<Footstep> steps)
    : left_start_(left_start), right_start_(right_start), steps_(std::move(steps))
{
    if (!math::isRigidTransform(left_start) || !math::isRigidTransform(right_start))
        throw Error("footstep plan: a start pose of the feet is not a rigid transform");
    for (std::size_t k = 0; k < steps_.size(); ++k) {
        if (!math::isRigidTransform(steps_[k].pose))
            throw Error("footstep plan: step " + std::to_string(k) + "'s pose is not a rigid transform");
        if (k > 0 && steps_[k].side == steps_[k - 1].side)
            throw Error("footstep plan: steps " + std::to_string(k - 1) + " and " + std::to_string(k) +
                        " both move the " + name(steps_[k].side) + " foot: the feet must alternate");
    }
}

FootstepPlan FootstepPlan::walk(const Eigen::Matrix4d& left_start, const Eigen::Matrix4d& right_start, int steps,
                                double length, double width, double turn, Side first)
{
    if (steps < 1 || !(width > 0.0) || !std::isfinite(width) || !std::isfinite(length) || !std::isfinite(turn))
        throw Error("footstep plan: " + std::to_string(steps) + " steps of " + std::to_string(length) + " m, " +
                    std::to_string(width) + " m apart, turning " + std::to_string(turn) +
                    " rad each: expected at least 1 step, a width > 0 and finite values");
    // The walking frame: midway between the start feet, heading as their mean.
    const Eigen::Vector3d middle = 0.5 * (left_start.topRightCorner<3, 1>() + right_start.topRightCorner<3, 1>());
    const auto yawOf = [](const Eigen::Matrix4d& pose) { return std::atan2(pose(1, 0), pose(0, 0)); };
    const double left_yaw = yawOf(left_start), right_yaw = yawOf(right_start);
    double heading = right_yaw + 0.5 * std::remainder(left_yaw - right_yaw, 2.0 * M_PI);
    Eigen::Vector2d frame = middle.head<2>();
    std::vector<Footstep> plan;
    Side side = first;
    for (int k = 0; k < steps; ++k, side = other(side)) {
        if (k < steps - 1) { // the last step only closes the feet
            heading += turn;
            frame += length * Eigen::Vector2d(std::cos(heading), std::sin(heading));
        }
        const double lateral = (side == Side::Left ? 0.5 : -0.5) * width;
        const Eigen::Vector2d foot = frame + lateral * Eigen::Vector2d(-std::sin(heading), std::cos(heading));
        plan.push_back({side, groundPose(Eigen::Vector3d(foot.x(), foot.y(), middle.z()), heading)});
    }
    return FootstepPlan(left_start, right_start, std::move(plan));
}

FootstepPlan FootstepPlan::followedBy(int kept, const FootstepPlan& next) const
{
    if (kept < 0 || kept > size())
        throw Error("footstep plan: keeping " + std::to_string(kept) + " of its " + std::to_string(size()) +
                    " steps");
    for (const Side side : {Side::Left, Side::Right})
        if (!next.start(side).isApprox(footAfter(side, kept), 1e-9))
            throw Error(std::string("footstep plan: the plan that follows starts its ") + name(side) +
                        " foot elsewhere than where it stands after step " + std::to_string(kept - 1) +
                        " (expected its start there)");
    std::vector<Footstep> steps(steps_.begin(), steps_.begin() + kept);
    steps.insert(steps.end(), next.steps().begin(), next.steps().end());
    return FootstepPlan(left_start_, right_start_, std::move(steps));
}

const Eigen::Matrix4d& FootstepPlan::footAfter(Side side, int count) const
{
    for (int k = std::min(count, size()) - 1; k >= 0; --k)
        if (steps_[k].side == side)
            return steps_[k].pose;
    return start(side);
}

} // namespace orca::locomotion
