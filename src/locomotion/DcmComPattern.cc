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

void checkSteps(const FootstepPlan& plan, const WalkSchedule& schedule)
{
    const int scheduled = schedule.phases().back().step + 1;
    if (scheduled != plan.size() || plan.size() < 1)
        throw Error("CoM pattern: the schedule is of " + std::to_string(scheduled) + " steps, the plan of " +
                    std::to_string(plan.size()) + ": expected the same number, at least 1");
}

/// The ZMP at a time.
struct Knot {
    double time;
    Eigen::Vector2d zmp;
};

/// The ZMP at the end of each phase of `schedule` over `plan`, from phase
/// `first` on: the stance foot through a single support, the landed foot at
/// a double support's end, between the final feet last; a start's, the next
/// step's stance foot.
std::vector<Knot> phaseEnds(const FootstepPlan& plan, const WalkSchedule& schedule, int first,
                            const Eigen::Vector2d& offset)
{
    const auto& phases = schedule.phases();
    const int steps = plan.size();
    const auto at = [&](const Eigen::Matrix4d& sole) { return zmpPoint(sole, offset); };
    const Eigen::Vector2d final_middle =
        0.5 * (at(plan.footAfter(Side::Left, steps)) + at(plan.footAfter(Side::Right, steps)));
    std::vector<Knot> ends;
    for (std::size_t i = first; i < phases.size(); ++i) {
        const int k = phases[i].step;
        Eigen::Vector2d p;
        switch (phases[i].kind) {
        case WalkSchedule::Kind::Start:
            p = at(plan.footAfter(other(plan.steps()[k + 1].side), k + 1));
            break;
        case WalkSchedule::Kind::Single:
            p = at(plan.footAfter(other(plan.steps()[k].side), k));
            break;
        case WalkSchedule::Kind::Double:
            p = k == steps - 1 ? final_middle : at(plan.steps()[k].pose);
            break;
        case WalkSchedule::Kind::End:
            p = final_middle;
            break;
        }
        ends.push_back({phases[i].begin + phases[i].duration, p});
    }
    return ends;
}

using Piece = DcmComPattern::Piece;

/// The DCM of a piece, tau into it.
Eigen::Vector2d dcmOf(const Piece& s, double omega, double tau)
{
    return s.p0 + s.v * tau + s.v / omega + s.C * std::exp(omega * tau);
}

/// The DCM's C backwards from the end (at rest there) to piece `first`,
/// continuous at each piece's end.
void linkDcm(std::vector<Piece>& pieces, double omega, std::size_t first)
{
    auto& last = pieces.back();
    last.C = -last.v / omega * std::exp(-omega * last.duration);
    for (std::size_t i = pieces.size() - 1; i-- > first;) {
        auto& s = pieces[i];
        const double T = s.duration;
        s.C = (dcmOf(pieces[i + 1], omega, 0.0) - (s.p0 + s.v * T) - s.v / omega) * std::exp(-omega * T);
    }
}

/// The CoM's D from c at the start of piece `first`, onwards.
void linkCom(std::vector<Piece>& pieces, double omega, std::size_t first, const Eigen::Vector2d& c)
{
    Eigen::Vector2d position = c;
    for (std::size_t i = first; i < pieces.size(); ++i) {
        auto& s = pieces[i];
        s.D = position - s.p0 - 0.5 * s.C;
        const double T = s.duration;
        position = s.p0 + s.v * T + 0.5 * s.C * std::exp(omega * T) + s.D * std::exp(-omega * T);
    }
}

/// After the first `kept` pieces, the ZMP through `knots`, knot `free`
/// chosen so that the DCM at the first knot is `dcm_start`, and the CoM from
/// `com_start` there.
void shape(std::vector<Piece>& pieces, double omega, std::size_t kept, std::vector<Knot> knots, std::size_t free,
           const Eigen::Vector2d& dcm_start, const Eigen::Vector2d& com_start)
{
    // The DCM at the first knot is affine in the free knot's ZMP, with a
    // scalar factor (the same for x and y): two evaluations give it.
    const auto dcmWith = [&](const Eigen::Vector2d& point) {
        knots[free].zmp = point;
        pieces.resize(kept);
        for (std::size_t i = 1; i < knots.size(); ++i) {
            const double duration = knots[i].time - knots[i - 1].time;
            if (duration > 0.0)
                pieces.push_back({knots[i - 1].time, duration, knots[i - 1].zmp,
                                  (knots[i].zmp - knots[i - 1].zmp) / duration, Eigen::Vector2d::Zero(),
                                  Eigen::Vector2d::Zero()});
        }
        linkDcm(pieces, omega, kept);
        return dcmOf(pieces[kept], omega, 0.0);
    };
    const Eigen::Vector2d base = dcmWith(Eigen::Vector2d::Zero());
    const double factor = (dcmWith(Eigen::Vector2d::UnitX()) - base).x();
    if (!(std::abs(factor) > 1e-12))
        throw Error("CoM pattern: the ZMP's free point does not move the DCM");
    dcmWith((dcm_start - base) / factor);
    linkCom(pieces, omega, kept, com_start);
}
} // namespace

DcmComPattern::DcmComPattern(const FootstepPlan& plan, const WalkSchedule& schedule,
                             const Eigen::Vector3d& com_start, double gravity, const Eigen::Vector2d& zmp_offset)
    : schedule_(schedule), zmp_offset_(zmp_offset)
{
    checkSteps(plan, schedule);
    height_ = 0.5 * (plan.start(Side::Left)(2, 3) + plan.start(Side::Right)(2, 3));
    const double z_c = com_start.z() - height_;
    if (!(z_c > 0.0) || !(gravity > 0.0) || !com_start.allFinite())
        throw Error("CoM pattern: the CoM " + std::to_string(z_c) + " m above the ground under a gravity of " +
                    std::to_string(gravity) + " m/s^2: expected both > 0");
    omega_ = std::sqrt(gravity / z_c);
    com_height_ = com_start.z();
    // The start's ZMP chosen so that the DCM starts at the CoM (at rest).
    auto knots = phaseEnds(plan, schedule, 0, zmp_offset_);
    knots.insert(knots.begin(), Knot{0.0, Eigen::Vector2d::Zero()});
    shape(pieces_, omega_, 0, std::move(knots), 0, com_start.head<2>(), com_start.head<2>());
}

DcmComPattern DcmComPattern::continuedAt(double t, const FootstepPlan& plan, const WalkSchedule& schedule,
                                         Reshaping where) const
{
    checkSteps(plan, schedule);
    Sample now;
    sample(t, now);
    const auto& phases = schedule.phases();
    const auto& current = schedule.phaseAt(t);
    const auto ends = phaseEnds(plan, schedule, static_cast<int>(&current - phases.data()), zmp_offset_);
    // The free point: midway through the time left, or through the next phase.
    std::vector<Knot> knots{{t, now.zmp.head<2>()}};
    std::size_t free = 1;
    if (where == Reshaping::PhaseUnderWay) {
        if (!(ends[0].time - t >= 1e-3))
            throw Error("CoM pattern: " + std::to_string(ends[0].time - t) +
                        " s left in the phase under way: too little to move the ZMP in");
        knots.push_back({0.5 * (t + ends[0].time), Eigen::Vector2d::Zero()});
    } else {
        if (ends.size() < 2)
            throw Error("CoM pattern: no phase after the one under way to move the ZMP in");
        knots.push_back(ends[0]);
        knots.push_back({0.5 * (ends[0].time + ends[1].time), Eigen::Vector2d::Zero()});
        free = 2;
    }
    knots.insert(knots.end(), ends.begin() + static_cast<long>(free) - 1, ends.end());
    DcmComPattern next = *this;
    next.schedule_ = schedule;
    const auto kept = static_cast<std::size_t>(
        std::lower_bound(pieces_.begin(), pieces_.end(), t, [](const Piece& p, double time) { return p.begin < time; }) -
        pieces_.begin());
    shape(next.pieces_, omega_, kept, std::move(knots), free, now.dcm.head<2>(), now.com.head<2>());
    return next;
}

void DcmComPattern::sample(double t, Sample& out) const
{
    // The last piece that begins at or before t.
    const auto after = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                                        [](double time, const Piece& piece) { return time < piece.begin; });
    const auto& s = after == pieces_.begin() ? pieces_.front() : *(after - 1);
    const double tau = std::clamp(t - s.begin, 0.0, s.duration);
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
