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

    /// At time t (from the walk's start; held before 0 and after the end).
    void sample(double t, Sample& out) const;
    double omega() const { return omega_; }
    const WalkSchedule& schedule() const { return schedule_; }

private:
    /// p(tau) = p0 + v tau on [0, duration]; xi(tau) = p(tau) + v / omega +
    /// C e^(omega tau); c(tau) = p(tau) + C/2 e^(omega tau) + D e^(-omega tau).
    struct Segment {
        Eigen::Vector2d p0, v, C, D;
    };
    WalkSchedule schedule_;
    std::vector<Segment> segments_; ///< one per phase of the schedule
    double omega_ = 1.0;
    double height_ = 0.0;     ///< the ground's (the ZMP's)
    double com_height_ = 0.0; ///< the CoM's, constant
};

} // namespace orca::locomotion
