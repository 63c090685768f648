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
    /// The feet down at t: both but the swinging one.
    std::vector<Eigen::Matrix4d> feetDown(double t) const
    {
        const auto& phase = schedule.phaseAt(t);
        const int done = phase.kind == locomotion::WalkSchedule::Kind::Single ? phase.step : phase.step + 1;
        if (phase.kind == locomotion::WalkSchedule::Kind::Single)
            return {plan.footAfter(locomotion::other(plan.steps()[phase.step].side), done)};
        return {plan.footAfter(Side::Left, done), plan.footAfter(Side::Right, done)};
    }
};

class PatternTest : public ::testing::TestWithParam<std::pair<double, double>> {};

} // namespace

TEST_P(PatternTest, TheZmpOfItsCoMStaysInTheSupportPolygonAndItEndsAtRest)
{
    const auto [length, turn] = GetParam();
    const Pattern p(10, length, turn);
    const double w = p.pattern.omega(), h = 1e-4;
    locomotion::DcmComPattern::Sample a, b, c;
    double worst = 0.0;
    int outside = 0;
    for (double t = h; t < p.schedule.duration() - h; t += 0.002) {
        p.pattern.sample(t - h, a);
        p.pattern.sample(t, b);
        p.pattern.sample(t + h, c);
        // The ZMP of the CoM's motion, by the pendulum and central differences.
        const Eigen::Vector2d acceleration = (a.com.head<2>() - 2.0 * b.com.head<2>() + c.com.head<2>()) / (h * h);
        const Eigen::Vector2d zmp = b.com.head<2>() - acceleration / (w * w);
        worst = std::max(worst, (zmp - b.zmp.head<2>()).norm());
        // Away from a phase's ends, where the ZMP's rate changes.
        const auto& phase = p.schedule.phaseAt(t);
        if (t - phase.begin > h && phase.begin + phase.duration - t > h)
            outside += inSupport(zmp, p.feetDown(t), Sole{}, 1e-3) ? 0 : 1;
        // The samples' rates are the positions'.
        EXPECT_NEAR(((c.com - a.com) / (2 * h) - b.com_velocity).norm(), 0.0, 1e-6) << t;
        EXPECT_NEAR(((c.com_velocity - a.com_velocity) / (2 * h) - b.com_acceleration).norm(), 0.0, 1e-5) << t;
        EXPECT_NEAR((b.dcm - (b.com + b.com_velocity / w)).head<2>().norm(), 0.0, 1e-12) << t;
    }
    EXPECT_EQ(outside, 0);
    EXPECT_LT(worst, 1e-3);
    // The check itself: a foot's centre is in its sole, 1 cm past its toe is not.
    const Eigen::Matrix4d foot = p.plan.steps()[3].pose;
    EXPECT_TRUE(inSupport(foot.topRightCorner<2, 1>(), {foot}, Sole{}, 1e-3));
    EXPECT_FALSE(inSupport((foot * Eigen::Vector4d(0.1, 0.0, 0.0, 1.0)).head<2>(), {foot}, Sole{}, 1e-3));
    // At rest at the start, where it was; at rest at the end, over the final feet.
    p.pattern.sample(0.0, a);
    EXPECT_NEAR((a.com - Eigen::Vector3d(0.01, 0.0, 0.88)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(a.com_velocity.norm(), 0.0, 1e-12);
    p.pattern.sample(p.schedule.duration(), c);
    const Eigen::Vector2d middle =
        0.5 * (p.plan.footAfter(Side::Left, 10).topRightCorner<2, 1>() + p.plan.footAfter(Side::Right, 10).topRightCorner<2, 1>());
    EXPECT_LT((c.com.head<2>() - middle).norm(), 1e-3);
    EXPECT_LT(c.com_velocity.norm(), 3e-3);
    std::printf("ZMP of the CoM within %.2e m of the plan's; CoM %.2e m from the final feet's middle, at %.2e m/s\n",
                worst, (c.com.head<2>() - middle).norm(), c.com_velocity.norm());
}

INSTANTIATE_TEST_SUITE_P(Walks, PatternTest,
                         ::testing::Values(std::pair{0.15, 0.0}, std::pair{0.2, 0.0}, std::pair{0.1, M_PI / 18.0}));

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
