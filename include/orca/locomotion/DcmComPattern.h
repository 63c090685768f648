#pragma once

#include <orca/locomotion/FootstepPlan.h>
#include <orca/locomotion/WalkSchedule.h>

#include <Eigen/Core>

#include <vector>

namespace orca::locomotion {

/// The centre-of-mass pattern of a walk on the linear inverted pendulum,
/// planned through its divergent component of motion (DCM, Englsberger,
/// Ott and Albu-Schaeffer, IEEE T-RO 2015; the capture point of Pratt et
/// al.). With the CoM c at a constant height z_c above the ground and
/// omega = sqrt(g / z_c), the pendulum reads c_ddot = omega^2 (c - p), p the
/// ZMP; its DCM xi = c + c_dot / omega obeys xi_dot = omega (xi - p) and the
/// CoM follows it, c_dot = omega (xi - c).
///
/// The ZMP is planned first, piecewise linear and continuous: at the stance
/// foot during a single support, moving to the next stance foot during a
/// double support, between the final feet at the end. The DCM is then
/// exact, segment by segment, from the end backwards (at rest over the
/// final ZMP: xi = p there), and the CoM from the start forwards, both in
/// closed form: no preview horizon or gains to tune, the ZMP exactly the
/// planned one, and the CoM ends at rest over the final feet by
/// construction. The start's ZMP is chosen so that the DCM starts at the
/// CoM: the pattern starts from rest. Preview control (Kajita 2003) would
/// track the same ZMP with a finite horizon and an approximate end.
///
/// A walk replaced while under way (continuedAt) keeps the pattern up to
/// then and goes on from where its ZMP and DCM are to the new plan's ZMP:
/// one point of the ZMP, midway through the time left in the phase under
/// way or in the middle of the next phase, is chosen so that the DCM is
/// continuous. The ZMP, the DCM and the CoM stay continuous, and the ZMP is
/// the new plan's once past that point's phase.
///
/// Planned once (allocates); sample() is for the control loop.
class DcmComPattern {
public:
    struct Sample {
        Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_velocity = Eigen::Vector3d::Zero(),
                        com_acceleration = Eigen::Vector3d::Zero();
        Eigen::Vector3d zmp = Eigen::Vector3d::Zero(), dcm = Eigen::Vector3d::Zero();
    };

    DcmComPattern() = default;
    /// `com_start`: the CoM at rest where the walk starts; `gravity` > 0
    /// (m/s^2). The ZMP's points are the sole frames' origins shifted by
    /// `zmp_offset` in each sole's axes. orca::Error for a CoM not above
    /// the start feet's ground or a schedule of another number of steps.
    DcmComPattern(const FootstepPlan& plan, const WalkSchedule& schedule, const Eigen::Vector3d& com_start,
                  double gravity, const Eigen::Vector2d& zmp_offset = Eigen::Vector2d::Zero());

    /// Where a continued pattern moves its ZMP off the new plan's.
    enum class Reshaping { PhaseUnderWay, NextPhase };
    /// This pattern replaced at t (from the walk's start) by one over `plan`
    /// and `schedule`, which keep this one's steps and phases up to those
    /// under way at t (FootstepPlan::followedBy, WalkSchedule::replacedAt).
    /// The caller checks that the moved ZMP stays in the feet's support.
    /// orca::Error for a plan and a schedule of different steps, or a phase
    /// to reshape that has no time left (under way) or is not there (next).
    DcmComPattern continuedAt(double t, const FootstepPlan& plan, const WalkSchedule& schedule,
                              Reshaping where) const;

    /// At time t (from the walk's start; held before 0 and after the end).
    void sample(double t, Sample& out) const;
    double omega() const { return omega_; }
    const WalkSchedule& schedule() const { return schedule_; }

    /// A linear piece of the ZMP, p(tau) = p0 + v tau on [0, duration] from
    /// `begin` (s from the walk's start), and its closed forms:
    /// xi(tau) = p(tau) + v / omega + C e^(omega tau),
    /// c(tau) = p(tau) + C/2 e^(omega tau) + D e^(-omega tau).
    struct Piece {
        double begin = 0.0, duration = 0.0;
        Eigen::Vector2d p0 = Eigen::Vector2d::Zero(), v = Eigen::Vector2d::Zero(), C = Eigen::Vector2d::Zero(),
                        D = Eigen::Vector2d::Zero();
    };
    /// The pieces in time: one per phase, and those of each continuation
    /// from the time it was made (the earlier ones kept before it).
    const std::vector<Piece>& pieces() const { return pieces_; }

private:
    WalkSchedule schedule_;
    std::vector<Piece> pieces_;
    double omega_ = 1.0;
    double height_ = 0.0;     ///< the ground's (the ZMP's)
    double com_height_ = 0.0; ///< the CoM's, constant
    Eigen::Vector2d zmp_offset_ = Eigen::Vector2d::Zero();
};

} // namespace orca::locomotion
