// The pieces of a walk: footstep plans against their closed forms, the DCM
// CoM pattern's ZMP (recovered from its CoM by the pendulum's own equation
// and finite differences) inside the support polygon of the planned feet,
// the CoM starting and ending at rest, and swing trajectories leaving and
// landing at rest at the planned poses.
#include <orca/orca.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace orca;
using locomotion::Side;

namespace {

Eigen::Matrix4d groundPose(double x, double y, double yaw)
{
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose.topLeftCorner<3, 3>() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.topRightCorner<3, 1>() = Eigen::Vector3d(x, y, 0.0);
    return pose;
}

double yawOf(const Eigen::Matrix4d& pose) { return std::atan2(pose(1, 0), pose(0, 0)); }

/// The sole rectangle [x_min, x_max] x [y_min, y_max] in the sole's axes.
struct Sole {
    double x_min = -0.09, x_max = 0.09, y_min = -0.05, y_max = 0.05;
};

/// The convex hull of points, counter-clockwise (Andrew's monotone chain).
std::vector<Eigen::Vector2d> hull(std::vector<Eigen::Vector2d> points)
{
    std::sort(points.begin(), points.end(),
              [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    const auto cross = [](const auto& o, const auto& a, const auto& b) {
        return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
    };
    std::vector<Eigen::Vector2d> h(2 * points.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < points.size(); h[k++] = points[i++])
        while (k >= 2 && cross(h[k - 2], h[k - 1], points[i]) <= 0)
            --k;
    for (std::size_t i = points.size() - 1, t = k + 1; i > 0; h[k++] = points[--i])
        while (k >= t && cross(h[k - 2], h[k - 1], points[i - 1]) <= 0)
            --k;
    h.resize(k - 1);
    return h;
}

/// Whether p is within `tolerance` of the convex hull of the soles at these
/// poses (the support polygon).
bool inSupport(const Eigen::Vector2d& p, const std::vector<Eigen::Matrix4d>& feet, const Sole& sole, double tolerance)
{
    std::vector<Eigen::Vector2d> corners;
    for (const auto& foot : feet)
        for (double x : {sole.x_min, sole.x_max})
            for (double y : {sole.y_min, sole.y_max})
                corners.push_back((foot * Eigen::Vector4d(x, y, 0.0, 1.0)).head<2>());
    const auto polygon = hull(corners);
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Eigen::Vector2d edge = polygon[(i + 1) % polygon.size()] - polygon[i], r = p - polygon[i];
        if ((edge.x() * r.y() - edge.y() * r.x()) / edge.norm() < -tolerance) // right of a CCW edge: outside
            return false;
    }
    return true;
}

} // namespace

TEST(FootstepPlan, AStraightWalkAdvancesByItsLengthAndEndsWithTheFeetLevel)
{
    const auto plan = locomotion::FootstepPlan::walk(groundPose(0, 0.085, 0), groundPose(0, -0.085, 0), 10, 0.15,
                                                     0.17, 0.0, Side::Right);
    ASSERT_EQ(plan.size(), 10);
    for (int k = 0; k < 10; ++k) {
        const auto& step = plan.steps()[k];
        EXPECT_EQ(step.side, k % 2 == 0 ? Side::Right : Side::Left);
        const double advance = 0.15 * std::min(k + 1, 9);
        EXPECT_NEAR(step.pose(0, 3), advance, 1e-12) << k;
        EXPECT_NEAR(step.pose(1, 3), step.side == Side::Left ? 0.085 : -0.085, 1e-12) << k;
        EXPECT_NEAR(yawOf(step.pose), 0.0, 1e-12);
    }
    // The last two steps side by side, 1.35 m from the start.
    EXPECT_NEAR(plan.footAfter(Side::Left, 10)(0, 3), plan.footAfter(Side::Right, 10)(0, 3), 1e-12);
    EXPECT_NEAR(plan.footAfter(Side::Left, 10)(0, 3), 1.35, 1e-12);
    EXPECT_EQ(plan.footAfter(Side::Left, 0), plan.start(Side::Left));
}

TEST(FootstepPlan, ATurningWalkTurnsByItsAngleOnACircle)
{
    const double turn = M_PI / 2.0 / 7.0; // 90 degrees over 7 steps (8 with the closing one)
    const auto plan = locomotion::FootstepPlan::walk(groundPose(0, 0.085, 0), groundPose(0, -0.085, 0), 8, 0.1,
                                                     0.17, turn, Side::Left);
    for (int k = 0; k < 8; ++k)
        EXPECT_NEAR(yawOf(plan.steps()[k].pose), turn * std::min(k + 1, 7), 1e-12) << k;
    // The walking frame: the final feet's midpoint, the sum of the advances
    // along each heading, the feet 0.17 m apart across it.
    Eigen::Vector2d frame = Eigen::Vector2d::Zero();
    for (int k = 1; k <= 7; ++k)
        frame += 0.1 * Eigen::Vector2d(std::cos(k * turn), std::sin(k * turn));
    const Eigen::Vector2d left = plan.footAfter(Side::Left, 8).topRightCorner<2, 1>();
    const Eigen::Vector2d right = plan.footAfter(Side::Right, 8).topRightCorner<2, 1>();
    EXPECT_NEAR((0.5 * (left + right) - frame).norm(), 0.0, 1e-12);
    EXPECT_NEAR((left - right).norm(), 0.17, 1e-12);
    EXPECT_NEAR(yawOf(plan.footAfter(Side::Left, 8)), M_PI / 2.0, 1e-12);
}

TEST(FootstepPlan, BadPlansAreRefused)
{
    const auto left = groundPose(0, 0.085, 0), right = groundPose(0, -0.085, 0);
    EXPECT_THROW(locomotion::FootstepPlan::walk(left, right, 0, 0.15, 0.17, 0.0), Error);
    EXPECT_THROW(locomotion::FootstepPlan::walk(left, right, 4, 0.15, 0.0, 0.0), Error);
    EXPECT_THROW(locomotion::FootstepPlan::walk(left, right, 4, NAN, 0.17, 0.0), Error);
    std::vector<locomotion::Footstep> twice{{Side::Left, groundPose(0.1, 0.085, 0)},
                                            {Side::Left, groundPose(0.2, 0.085, 0)}};
    EXPECT_THROW(locomotion::FootstepPlan(left, right, twice), Error);
    EXPECT_THROW(locomotion::WalkSchedule(3, locomotion::WalkTiming{0.8, 0.0, 1.0, 2.0}), Error);
}

namespace {

/// The feet down at t: both but the swinging one.
std::vector<Eigen::Matrix4d> feetDown(const locomotion::FootstepPlan& plan, const locomotion::WalkSchedule& schedule,
                                      double t)
{
    const auto& phase = schedule.phaseAt(t);
    const int done = phase.kind == locomotion::WalkSchedule::Kind::Single ? phase.step : phase.step + 1;
    if (phase.kind == locomotion::WalkSchedule::Kind::Single)
        return {plan.footAfter(locomotion::other(plan.steps()[phase.step].side), done)};
    return {plan.footAfter(Side::Left, done), plan.footAfter(Side::Right, done)};
}

struct PatternCheck {
    double worst = 0.0; ///< the largest distance between the CoM's ZMP and the pattern's (m)
    int outside = 0;    ///< samples whose ZMP is outside the feet down (by 1 mm)
};

/// From `from` to the end: the ZMP of the pattern's CoM, by the pendulum's
/// equation and central differences, against the pattern's ZMP and the feet
/// down; the samples' rates against the differences of their positions.
PatternCheck checkPattern(const locomotion::FootstepPlan& plan, const locomotion::WalkSchedule& schedule,
                          const locomotion::DcmComPattern& pattern, double from)
{
    const double w = pattern.omega(), h = 1e-4;
    locomotion::DcmComPattern::Sample a, b, c;
    PatternCheck check;
    for (double t = from + h; t < schedule.duration() - h; t += 0.002) {
        pattern.sample(t - h, a);
        pattern.sample(t, b);
        pattern.sample(t + h, c);
        const Eigen::Vector2d acceleration = (a.com.head<2>() - 2.0 * b.com.head<2>() + c.com.head<2>()) / (h * h);
        const Eigen::Vector2d zmp = b.com.head<2>() - acceleration / (w * w);
        check.worst = std::max(check.worst, (zmp - b.zmp.head<2>()).norm());
        // Away from a phase's ends, where the feet down change.
        const auto& phase = schedule.phaseAt(t);
        if (t - phase.begin > h && phase.begin + phase.duration - t > h)
            check.outside += inSupport(zmp, feetDown(plan, schedule, t), Sole{}, 1e-3) ? 0 : 1;
        EXPECT_NEAR(((c.com - a.com) / (2 * h) - b.com_velocity).norm(), 0.0, 1e-6) << t;
        EXPECT_NEAR(((c.com_velocity - a.com_velocity) / (2 * h) - b.com_acceleration).norm(), 0.0, 1e-5) << t;
        EXPECT_NEAR((b.dcm - (b.com + b.com_velocity / w)).head<2>().norm(), 0.0, 1e-12) << t;
    }
    return check;
}

/// The final feet's middle.
Eigen::Vector2d finalMiddle(const locomotion::FootstepPlan& plan)
{
    return 0.5 * (plan.footAfter(Side::Left, plan.size()).topRightCorner<2, 1>() +
                  plan.footAfter(Side::Right, plan.size()).topRightCorner<2, 1>());
}

struct Pattern {
    locomotion::FootstepPlan plan;
    locomotion::WalkSchedule schedule;
    locomotion::DcmComPattern pattern;
    Pattern(int steps, double length, double turn)
        : plan(locomotion::FootstepPlan::walk(groundPose(0, 0.085, 0), groundPose(0, -0.085, 0), steps, length,
                                              0.17, turn)),
          schedule(steps, locomotion::WalkTiming{0.8, 0.2, 1.0, 2.0}),
          pattern(plan, schedule, Eigen::Vector3d(0.01, 0.0, 0.88), 9.81)
    {
    }
};

class PatternTest : public ::testing::TestWithParam<std::pair<double, double>> {};

} // namespace

TEST_P(PatternTest, TheZmpOfItsCoMStaysInTheSupportPolygonAndItEndsAtRest)
{
    const auto [length, turn] = GetParam();
    const Pattern p(10, length, turn);
    const auto check = checkPattern(p.plan, p.schedule, p.pattern, 0.0);
    EXPECT_EQ(check.outside, 0);
    EXPECT_LT(check.worst, 1e-3);
    // The check itself: a foot's centre is in its sole, 1 cm past its toe is not.
    const Eigen::Matrix4d foot = p.plan.steps()[3].pose;
    EXPECT_TRUE(inSupport(foot.topRightCorner<2, 1>(), {foot}, Sole{}, 1e-3));
    EXPECT_FALSE(inSupport((foot * Eigen::Vector4d(0.1, 0.0, 0.0, 1.0)).head<2>(), {foot}, Sole{}, 1e-3));
    // At rest at the start, where it was; at rest at the end, over the final feet.
    locomotion::DcmComPattern::Sample a, c;
    p.pattern.sample(0.0, a);
    EXPECT_NEAR((a.com - Eigen::Vector3d(0.01, 0.0, 0.88)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(a.com_velocity.norm(), 0.0, 1e-12);
    p.pattern.sample(p.schedule.duration(), c);
    const Eigen::Vector2d middle = finalMiddle(p.plan);
    EXPECT_LT((c.com.head<2>() - middle).norm(), 1e-3);
    EXPECT_LT(c.com_velocity.norm(), 3e-3);
    std::printf("ZMP of the CoM within %.2e m of the plan's; CoM %.2e m from the final feet's middle, at %.2e m/s\n",
                check.worst, (c.com.head<2>() - middle).norm(), c.com_velocity.norm());
}

INSTANTIATE_TEST_SUITE_P(Walks, PatternTest,
                         ::testing::Values(std::pair{0.15, 0.0}, std::pair{0.2, 0.0}, std::pair{0.1, M_PI / 18.0}));

TEST(WalkSchedule, AReplacementKeepsThePhasesUnderWayAndCutsAnEnd)
{
    using Kind = locomotion::WalkSchedule::Kind;
    const locomotion::WalkSchedule schedule(4, locomotion::WalkTiming{0.8, 0.2, 1.0, 2.0});
    const locomotion::WalkTiming faster{0.6, 0.1, 0.5, 1.5};
    // 0.3 s into step 1's single support: steps 0 and 1 kept, step 1's
    // double support with them; then three steps of the new timing.
    const double t = 1.0 + 1.0 + 0.3;
    EXPECT_EQ(schedule.stepsKept(t), 2);
    const auto replaced = schedule.replacedAt(t, 3, faster);
    const auto& phases = replaced.phases();
    ASSERT_EQ(phases.size(), 5u + 2 * 3 + 1);
    for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(phases[i].kind, schedule.phases()[i].kind) << i;
        EXPECT_EQ(phases[i].begin, schedule.phases()[i].begin) << i;
        EXPECT_EQ(phases[i].duration, schedule.phases()[i].duration) << i;
    }
    EXPECT_EQ(phases[4].kind, Kind::Double);
    EXPECT_EQ(phases[4].step, 1);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(phases[5 + 2 * k].kind, Kind::Single);
        EXPECT_EQ(phases[5 + 2 * k].step, 2 + k);
        EXPECT_EQ(phases[5 + 2 * k].duration, 0.6);
        EXPECT_EQ(phases[6 + 2 * k].duration, 0.1);
    }
    EXPECT_EQ(phases.back().kind, Kind::End);
    EXPECT_EQ(phases.back().step, 4);
    EXPECT_NEAR(replaced.duration(), 3.0 + 3 * 0.7 + 1.5, 1e-12);
    // 0.5 s into the end: cut there, a weight shift, then the new steps.
    const double end = schedule.phases().back().begin;
    EXPECT_EQ(schedule.stepsKept(end + 0.5), 4);
    const auto after = schedule.replacedAt(end + 0.5, 2, faster);
    const auto& cut = after.phases()[schedule.phases().size() - 1];
    EXPECT_EQ(cut.kind, Kind::End);
    EXPECT_NEAR(cut.duration, 0.5, 1e-12);
    const auto& shift = after.phases()[schedule.phases().size()];
    EXPECT_EQ(shift.kind, Kind::Start);
    EXPECT_EQ(shift.stepsDone(), 4);
    EXPECT_NEAR(shift.begin, end + 0.5, 1e-12);
    EXPECT_EQ(&after.phaseAt(end + 0.5), &shift);
    EXPECT_EQ(after.phases().back().step, 5);
    EXPECT_THROW(schedule.replacedAt(t, 3, locomotion::WalkTiming{0.0, 0.1, 0.5, 1.5}), Error);
}

namespace {

/// A walk of 10 steps of 0.15 m replaced at t by `steps` more, of `length`
/// and `turn`, from where the feet stand after the steps kept.
struct Replaced {
    Pattern walk{10, 0.15, 0.0};
    int kept;
    locomotion::FootstepPlan plan;
    locomotion::WalkSchedule schedule;
    locomotion::DcmComPattern pattern;
    Replaced(double t, int steps, double length, double turn, locomotion::DcmComPattern::Reshaping where)
        : kept(walk.schedule.stepsKept(t)),
          plan(walk.plan.followedBy(
              kept, locomotion::FootstepPlan::walk(
                        walk.plan.footAfter(Side::Left, kept), walk.plan.footAfter(Side::Right, kept), steps, length,
                        0.17, turn, kept > 0 ? locomotion::other(walk.plan.steps()[kept - 1].side) : Side::Right))),
          schedule(walk.schedule.replacedAt(t, steps, walk.schedule.timing())),
          pattern(walk.pattern.continuedAt(t, plan, schedule, where))
    {
    }
};

using Reshaping = locomotion::DcmComPattern::Reshaping;
class ReplacedPatternTest : public ::testing::TestWithParam<std::tuple<double, Reshaping>> {};

} // namespace

// The pattern of a walk replaced under way (in its start, a single and a
// double support, its end) by a turning walk: continuous where it is
// replaced, the pendulum's own from then on, its ZMP in the new feet's
// support, the new plan's ZMP once past the phases it moved, at rest at the end.
TEST_P(ReplacedPatternTest, IsContinuousStaysInTheSupportAndEndsAtRest)
{
    const auto [t, where] = GetParam();
    const Replaced r(t, 6, 0.15, M_PI / 10.0, where);
    locomotion::DcmComPattern::Sample before, after;
    r.walk.pattern.sample(t, before);
    r.pattern.sample(t, after);
    EXPECT_NEAR((before.zmp - after.zmp).norm(), 0.0, 1e-9);
    EXPECT_NEAR((before.dcm - after.dcm).norm(), 0.0, 1e-9);
    EXPECT_NEAR((before.com - after.com).norm(), 0.0, 1e-9);
    EXPECT_NEAR((before.com_velocity - after.com_velocity).norm(), 0.0, 1e-9);
    EXPECT_NEAR((before.com_acceleration - after.com_acceleration).norm(), 0.0, 1e-9);
    const auto check = checkPattern(r.plan, r.schedule, r.pattern, t);
    if (t > 11.0 && where == Reshaping::NextPhase)
        EXPECT_GT(check.outside, 0) << "at rest in the end, the ZMP can start the new walk from the weight shift only";
    else
        EXPECT_EQ(check.outside, 0);
    EXPECT_LT(check.worst, 1e-3);
    // Past the phase whose ZMP moved (the one under way or the next), the
    // ZMP is the new plan's: at a single support's stance foot.
    const auto& phases = r.schedule.phases();
    const int current = static_cast<int>(&r.schedule.phaseAt(t) - phases.data());
    int singles = 0;
    for (int i = current + 2; i < static_cast<int>(phases.size()); ++i) {
        if (phases[i].kind != locomotion::WalkSchedule::Kind::Single)
            continue;
        const int k = phases[i].step;
        const Eigen::Matrix4d& stance = r.plan.footAfter(locomotion::other(r.plan.steps()[k].side), k);
        r.pattern.sample(phases[i].begin + 0.5 * phases[i].duration, after);
        EXPECT_NEAR((after.zmp.head<2>() - stance.topRightCorner<2, 1>()).norm(), 0.0, 1e-12) << k;
        ++singles;
    }
    EXPECT_GE(singles, 4);
    r.pattern.sample(r.schedule.duration(), after);
    const Eigen::Vector2d middle = finalMiddle(r.plan);
    EXPECT_LT((after.com.head<2>() - middle).norm(), 1e-3);
    EXPECT_LT(after.com_velocity.norm(), 3e-3);
    EXPECT_NEAR(yawOf(r.plan.footAfter(Side::Left, r.plan.size())), 5 * M_PI / 10.0, 1e-12);
    for (int k = 0; k < r.kept; ++k)
        EXPECT_EQ(r.plan.steps()[k].pose, r.walk.plan.steps()[k].pose);
    std::printf("replaced at %.2f s (%d steps kept, reshaped %s): ZMP of the CoM within %.2e m of the plan's, CoM "
                "%.2e m from the final feet's middle\n",
                t, r.kept, where == Reshaping::PhaseUnderWay ? "under way" : "next", check.worst,
                (after.com.head<2>() - middle).norm());
}

// In the start, a single support (0.2 and 0.15 s in), a double support, the end.
INSTANTIATE_TEST_SUITE_P(UnderWay, ReplacedPatternTest,
                         ::testing::Combine(::testing::Values(0.5, 1.0 + 2.0 + 0.2, 1.0 + 3.0 + 0.15,
                                                              1.0 + 3.0 + 0.9, 11.0 + 0.05, 11.0 + 1.0),
                                            ::testing::Values(Reshaping::PhaseUnderWay, Reshaping::NextPhase)));

TEST(FootstepPlan, AFollowingPlanStartsWhereTheFeetStand)
{
    const Pattern p(4, 0.15, 0.0);
    const auto next = locomotion::FootstepPlan::walk(p.plan.footAfter(Side::Left, 2), p.plan.footAfter(Side::Right, 2),
                                                     3, 0.1, 0.17, 0.0, Side::Right);
    const auto spliced = p.plan.followedBy(2, next);
    ASSERT_EQ(spliced.size(), 5);
    EXPECT_EQ(spliced.steps()[1].pose, p.plan.steps()[1].pose);
    EXPECT_EQ(spliced.steps()[2].pose, next.steps()[0].pose);
    EXPECT_THROW(p.plan.followedBy(1, next), Error); // not where the feet stand after one step
    EXPECT_THROW(p.plan.followedBy(5, next), Error);
    const auto same_foot = locomotion::FootstepPlan::walk(p.plan.footAfter(Side::Left, 2),
                                                          p.plan.footAfter(Side::Right, 2), 3, 0.1, 0.17, 0.0, Side::Left);
    EXPECT_THROW(p.plan.followedBy(2, same_foot), Error); // step 1 moved the left foot
}

TEST(SwingTrajectory, LeavesAndLandsAtRestAtThePlannedPoses)
{
    const Eigen::Matrix4d start = groundPose(0.0, 0.085, 0.1), end = groundPose(0.3, 0.1, 0.4);
    const locomotion::SwingTrajectory swing(start, end, 0.05, 0.8);
    Eigen::Matrix4d pose;
    math::Vector6d v, a;
    swing.sample(0.0, pose, v, a);
    EXPECT_TRUE(pose.isApprox(start, 1e-12));
    EXPECT_NEAR(v.norm() + a.norm(), 0.0, 1e-12);
    swing.sample(0.8, pose, v, a);
    EXPECT_TRUE(pose.isApprox(end, 1e-12));
    EXPECT_NEAR(v.norm() + a.norm(), 0.0, 1e-12);
    swing.sample(0.4, pose, v, a);
    EXPECT_NEAR(pose(2, 3), 0.05, 1e-12); // the lift at mid-swing
    // Velocity and acceleration against finite differences of the poses.
    const double h = 1e-5;
    for (double t : {0.1, 0.33, 0.7}) {
        Eigen::Matrix4d before, after;
        math::Vector6d vb, ab, va, aa;
        swing.sample(t - h, before, vb, ab);
        swing.sample(t + h, after, va, aa);
        swing.sample(t, pose, v, a);
        EXPECT_NEAR(((after.topRightCorner<3, 1>() - before.topRightCorner<3, 1>()) / (2 * h) - v.head<3>()).norm(),
                    0.0, 1e-8);
        const Eigen::AngleAxisd turn(Eigen::Matrix3d(after.topLeftCorner<3, 3>() * before.topLeftCorner<3, 3>().transpose()));
        EXPECT_NEAR((turn.angle() * turn.axis() / (2 * h) - v.tail<3>()).norm(), 0.0, 1e-8);
        EXPECT_NEAR(((va - vb) / (2 * h) - a).norm(), 0.0, 1e-6);
    }
    EXPECT_THROW(locomotion::SwingTrajectory(start, end, -0.01, 0.8), Error);
    EXPECT_THROW(locomotion::SwingTrajectory(start, end, 0.05, 0.0), Error);
}
