#include <orca/common/Error.h>
#include <orca/locomotion/DcmComPattern.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace orca::locomotion {

namespace {
Eigen::Vector2d zmpPoint(const Eigen::Matrix4d& sole, const Eigen::Vector2d& offset)
{
    return (sole.topRightCorner<3, 1>() + sole.topLeftCorner<3, 2>() * offset).head<2>();
}
} // namespace

DcmComPattern::DcmComPattern(const FootstepPlan& plan, const WalkSchedule& schedule,
                             const Eigen::Vector3d& com_start, double gravity, const Eigen::Vector2d& zmp_offset)
    : schedule_(schedule)
{
    const auto& phases = schedule.phases();
    const int steps = plan.size();
    if (static_cast<int>(phases.size()) != 2 * steps + 2)
        throw Error("CoM pattern: the schedule is of " + std::to_string((static_cast<int>(phases.size()) - 2) / 2) +
                    " steps, the plan of " + std::to_string(steps));
    height_ = 0.5 * (plan.start(Side::Left)(2, 3) + plan.start(Side::Right)(2, 3));
    const double z_c = com_start.z() - height_;
    if (!(z_c > 0.0) || !(gravity > 0.0) || !com_start.allFinite())
        throw Error("CoM pattern: the CoM " + std::to_string(z_c) + " m above the ground under a gravity of " +
                    std::to_string(gravity) + " m/s^2: expected both > 0");
    omega_ = std::sqrt(gravity / z_c);

    // The ZMP at each phase's end: the stance foot through a single support,
    // the landed foot at a double support's end, between the final feet last.
    const int n = static_cast<int>(phases.size());
    std::vector<Eigen::Vector2d> ends(n);
    const Eigen::Vector2d final_middle = 0.5 * (zmpPoint(plan.footAfter(Side::Left, steps), zmp_offset) +
                                                zmpPoint(plan.footAfter(Side::Right, steps), zmp_offset));
    for (int i = 0; i < n; ++i) {
        const auto& phase = phases[i];
        const int k = phase.step;
        switch (phase.kind) {
        case WalkSchedule::Kind::Start: // onto the first step's stance foot
            ends[i] = zmpPoint(plan.footAfter(other(plan.steps()[0].side), 0), zmp_offset);
            break;
        case WalkSchedule::Kind::Single:
            ends[i] = zmpPoint(plan.footAfter(other(plan.steps()[k].side), k), zmp_offset);
            break;
        case WalkSchedule::Kind::Double:
            ends[i] = k == steps - 1 ? final_middle : zmpPoint(plan.steps()[k].pose, zmp_offset);
            break;
        case WalkSchedule::Kind::End:
            ends[i] = final_middle;
            break;
        }
    }
    segments_.resize(n);
    for (int i = 1; i < n; ++i) {
        segments_[i].p0 = ends[i - 1];
        segments_[i].v = (ends[i] - ends[i - 1]) / phases[i].duration;
    }
    // The DCM backwards: at rest over the final ZMP, continuous at each end.
    segments_[n - 1].C.setZero();
    for (int i = n - 2; i >= 1; --i) {
        const auto& next = segments_[i + 1];
        const Eigen::Vector2d xi_next = next.p0 + next.v / omega_ + next.C;
        const double T = phases[i].duration;
        segments_[i].C = (xi_next - ends[i] - segments_[i].v / omega_) * std::exp(-omega_ * T);
    }
    // The start's ZMP p_s, so that the DCM starts at the CoM (at rest):
    // xi(0) = p_s (1 - a + a b) + p_e (a - b - a b) + xi_1 b = c0, with
    // a = 1 / (omega T), b = e^(-omega T).
    const double T0 = phases[0].duration, a = 1.0 / (omega_ * T0), b = std::exp(-omega_ * T0);
    const auto& second = segments_[1];
    const Eigen::Vector2d xi_1 = second.p0 + second.v / omega_ + second.C;
    const Eigen::Vector2d c0 = com_start.head<2>();
    auto& start = segments_[0];
    start.p0 = (c0 - ends[0] * (a - b - a * b) - xi_1 * b) / (1.0 - a + a * b);
    start.v = (ends[0] - start.p0) / T0;
    start.C = (xi_1 - ends[0] - start.v / omega_) * b;
    // The CoM forwards, continuous at each end.
    Eigen::Vector2d c = c0;
    for (int i = 0; i < n; ++i) {
        auto& s = segments_[i];
        s.D = c - s.p0 - 0.5 * s.C;
        const double T = phases[i].duration;
        c = s.p0 + s.v * T + 0.5 * s.C * std::exp(omega_ * T) + s.D * std::exp(-omega_ * T);
    }
    com_height_ = com_start.z();
}

void DcmComPattern::sample(double t, Sample& out) const
{
    const auto& phases = schedule_.phases();
    const auto& phase = schedule_.phaseAt(t);
    const auto& s = segments_[&phase - phases.data()];
    const double tau = std::clamp(t - phase.begin, 0.0, phase.duration);
    const double grow = std::exp(omega_ * tau), decay = std::exp(-omega_ * tau), w = omega_;
    const Eigen::Vector2d p = s.p0 + s.v * tau;
    out.com.head<2>() = p + 0.5 * s.C * grow + s.D * decay;
    out.com_velocity.head<2>() = s.v + 0.5 * w * s.C * grow - w * s.D * decay;
    out.com_acceleration.head<2>() = 0.5 * w * w * s.C * grow + w * w * s.D * decay;
    out.zmp.head<2>() = p;
    out.dcm.head<2>() = p + s.v / w + s.C * grow;
    out.com.z() = com_height_;
    out.com_velocity.z() = out.com_acceleration.z() = 0.0;
    out.zmp.z() = height_;
    out.dcm.z() = com_height_;
}

} // namespace orca::locomotion
