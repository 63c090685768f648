#pragma once

#include <Eigen/Core>

#include <vector>

namespace orca::locomotion {

enum class Side { Left, Right };

/// The other foot.
inline Side other(Side side) { return side == Side::Left ? Side::Right : Side::Left; }

/// A foot placed on the ground: which foot, and its sole frame's pose in
/// the world.
struct Footstep {
    Side side = Side::Left;
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
};

/// Where the feet go: the feet's poses at the start, then one footstep per
/// step, the feet alternating.
///
/// walk() makes a straight or turning walk on flat ground. The walk moves a
/// frame on the ground (its origin midway between the feet, x the heading):
/// at step k < n it turns by `turn` and advances by `length` along the new
/// heading, and footstep k is that frame's origin shifted by width / 2 to
/// the foot's side (left: +y). The last step brings the trailing foot level
/// with the other, so that the robot stops with both feet side by side: n
/// steps advance the frame by (n - 1) length and turn it by (n - 1) turn.
class FootstepPlan {
public:
    FootstepPlan() = default;
    /// An explicit plan (either foot may step first): orca::Error for a pose
    /// that is not a rigid transform or a foot that steps twice in a row.
    FootstepPlan(const Eigen::Matrix4d& left_start, const Eigen::Matrix4d& right_start, std::vector<Footstep> steps);

    /// `steps` >= 1, `width` > 0, `length` and `turn` (rad) finite; the
    /// heading and the ground's height are those of the start feet's
    /// midpoint. orca::Error otherwise.
    static FootstepPlan walk(const Eigen::Matrix4d& left_start, const Eigen::Matrix4d& right_start, int steps,
                             double length, double width, double turn, Side first = Side::Right);

    /// This plan's first `kept` steps, then `next`'s: `next` starts where
    /// the feet stand after them, its first step with the other foot than
    /// the last kept. orca::Error otherwise.
    FootstepPlan followedBy(int kept, const FootstepPlan& next) const;

    const Eigen::Matrix4d& start(Side side) const { return side == Side::Left ? left_start_ : right_start_; }
    const std::vector<Footstep>& steps() const { return steps_; }
    int size() const { return static_cast<int>(steps_.size()); }
    /// Where `side` stands after `count` steps (0: its start).
    const Eigen::Matrix4d& footAfter(Side side, int count) const;

private:
    Eigen::Matrix4d left_start_ = Eigen::Matrix4d::Identity(), right_start_ = Eigen::Matrix4d::Identity();
    std::vector<Footstep> steps_;
};

} // namespace orca::locomotion
