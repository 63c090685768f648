#pragma once

#include <orca/locomotion/DcmComPattern.h>
#include <orca/locomotion/FootstepPlan.h>
#include <orca/locomotion/SwingTrajectory.h>
#include <orca/locomotion/WalkSchedule.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace orca::task {
class CoMTask;
class CartesianTask;
} // namespace orca::task
namespace orca::constraint {
class Contact;
}

namespace orca::locomotion {

/// Walks a biped along a footstep plan by driving a controller's objects,
/// once per cycle before the controller's update:
/// - the CoM task: the DcmComPattern's CoM, with a balance feedback. The
///   measured DCM's error moves the ZMP asked for, p = p_ref + k (xi - xi_ref)
///   (k > 1 makes the error decay, as xi_dot = omega (xi - p)), clamped to
///   the support polygon of the feet down, and the CoM task gets the
///   horizontal acceleration that ZMP gives the pendulum, omega^2 (c - p)
///   (the measured c, so that its PD acts on the height only);
/// - each foot's Cartesian task (on its sole frame): active while the foot
///   swings, along a SwingTrajectory from where it stood to its footstep;
/// - each foot's Contact: released before lift-off, its force ramped to zero
///   over its ramp duration (while the ZMP has left the foot), made at
///   touch-down, its force ramped up over the double support;
/// - a torso task (optional): its orientation follows the feet's heading.
/// A walk under way can be replaced (a new target): the steps started are
/// kept, the new plan takes over from the next step, and the CoM pattern
/// continues from the walk's state (DcmComPattern::continuedAt).
/// walk() and replace() plan (allocate); update() samples (no allocation).
class WalkingController {
public:
    struct Parts {
        std::shared_ptr<task::CoMTask> com;
        std::shared_ptr<task::CartesianTask> left_foot, right_foot; ///< servos on the contacts' frames
        std::shared_ptr<constraint::Contact> left_contact, right_contact;
        std::shared_ptr<task::CartesianTask> torso; ///< may be null
    };
    /// orca::Error for a missing part or a foot task without a servo.
    explicit WalkingController(Parts parts);

    /// Plans a walk from the robot's current state (its CoM at rest, the
    /// feet where the contacts hold them), starting at `start_time`.
    /// `lift`: the swing's height (m). orca::Error for a bad plan or timing,
    /// or when a walk is under way.
    void walk(const FootstepPlan& plan, const WalkTiming& timing, double lift, double start_time);
    /// Replaces the walk under way at t by `plan`, from the next step: the
    /// steps started before t (stepsKept) are kept, then `plan`'s, which
    /// starts where the feet stand after them, its first step with the other
    /// foot than the last kept one (nextWalk makes such a plan). The timing
    /// and the lift stay. orca::Error (and the walk unchanged) without a
    /// walk under way, for such a plan, or when the ZMP the change needs in
    /// the phase under way or the next would leave the feet's support.
    void replace(const FootstepPlan& plan, double t);
    /// The steps a replacement at t keeps (those started before t).
    int stepsKept(double t) const;
    /// A walk (FootstepPlan::walk) from where the feet stand after the steps
    /// a replacement at t keeps, with the other foot first.
    FootstepPlan nextWalk(double t, int steps, double length, double width, double turn) const;
    /// k of the balance feedback (> 1; 3 by default; 0 turns it off).
    void setDcmGain(double gain);
    double getDcmGain() const { return dcm_gain_; }
    /// Drives the parts for time t. No allocation, no throw.
    void update(double t);
    /// A walk was planned and t is before its end.
    bool isWalking(double t) const;
    bool hasPlan() const { return planned_; }
    const FootstepPlan& plan() const { return plan_; }
    const DcmComPattern& pattern() const { return pattern_; }
    double startTime() const { return start_time_; }
    /// The ZMP the last update asked for (world, on the ground).
    const Eigen::Vector3d& getCommandedZmp() const { return zmp_command_; }

private:
    std::shared_ptr<task::CartesianTask> footTask(Side side) const;
    std::shared_ptr<constraint::Contact> contact(Side side) const;
    /// p clamped to the support polygon of `plan`'s feet down in `phase`.
    Eigen::Vector2d clampToSupport(const Eigen::Vector2d& p, const FootstepPlan& plan,
                                   const WalkSchedule::Phase& phase) const;
    /// Plans `plan` from the robot's state, at rest (walk() without its check).
    void planFromRest(const FootstepPlan& plan, const WalkTiming& timing, double lift, double start_time);
    /// The swings of `plan`'s steps from `first` on, appended to `swings`.
    static void appendSwings(const FootstepPlan& plan, int first, double lift, double duration,
                             std::vector<SwingTrajectory>& swings);
    /// How far `pattern`'s ZMP leaves `plan`'s support from `from` to `to`
    /// (s from the walk's start), at its farthest (m), and when (`at`).
    double supportExcess(const DcmComPattern& pattern, const FootstepPlan& plan, double from, double to,
                         double& at) const;
    /// The swinging foot's reference, tau into the phase.
    void drive(const WalkSchedule::Phase& phase, double tau);

    Parts parts_;
    FootstepPlan plan_;
    DcmComPattern pattern_;
    std::vector<SwingTrajectory> swings_; ///< one per step
    double lift_ = 0.05, start_time_ = 0.0, dcm_gain_ = 3.0;
    bool planned_ = false;
    int phase_index_ = -1;   ///< the last phase whose entry actions ran
    int released_step_ = -1; ///< the last step whose foot's contact was released
    Eigen::Vector4d sole_rectangle_[2];
    DcmComPattern::Sample sample_;
    Eigen::Vector3d zmp_command_ = Eigen::Vector3d::Zero();
};

} // namespace orca::locomotion
