// Min-jerk trajectories against their closed form and finite differences.
#include "TestRobots.h"

#include <orca/math/SE3Error.h>
#include <orca/trajectory/MinJerkPoseTrajectory.h>
#include <orca/trajectory/MinJerkTrajectory.h>

#include <gtest/gtest.h>

using namespace orca;

TEST(MinJerkTrajectory, RestToRestWithTheClosedFormMidpoint)
{
    const Eigen::Vector3d a(0.1, -0.2, 0.3), b(0.5, 0.4, -0.1);
    trajectory::MinJerkTrajectory traj(a, b, 2.0);
    Eigen::VectorXd p(3), v(3), acc(3);
    traj.evaluate(0.0, p, v, acc);
    EXPECT_LT((p - a).norm(), 1e-15);
    EXPECT_LT(v.norm() + acc.norm(), 1e-15);
    traj.evaluate(2.0, p, v, acc);
    EXPECT_LT((p - b).norm(), 1e-15);
    EXPECT_LT(v.norm() + acc.norm(), 1e-12);
    // s(1/2) = 1/2 and the peak speed 15/8 |b - a| / T at the midpoint.
    traj.evaluate(1.0, p, v, acc);
    EXPECT_LT((p - 0.5 * (a + b)).norm(), 1e-15);
    EXPECT_NEAR(v.norm(), 15.0 / 8.0 * (b - a).norm() / 2.0, 1e-12);
    EXPECT_LT(acc.norm(), 1e-12);
    traj.evaluate(5.0, p, v, acc);
    EXPECT_LT((p - b).norm(), 1e-15);
}

TEST(MinJerkTrajectory, DerivativesMatchFiniteDifferences)
{
    std::mt19937 rng(1);
    trajectory::MinJerkTrajectory traj(test::randomVector(4, rng), test::randomVector(4, rng), 1.5);
    const double h = 1e-5;
    for (double t : {0.1, 0.4, 0.75, 1.2}) {
        Eigen::VectorXd p(4), v(4), a(4), p_plus(4), v_plus(4), p_minus(4), v_minus(4), unused(4);
        traj.evaluate(t, p, v, a);
        traj.evaluate(t + h, p_plus, v_plus, unused);
        traj.evaluate(t - h, p_minus, v_minus, unused);
        EXPECT_LT((v - (p_plus - p_minus) / (2 * h)).norm(), 1e-8);
        EXPECT_LT((a - (v_plus - v_minus) / (2 * h)).norm(), 1e-7);
    }
}

TEST(MinJerkPoseTrajectory, EndsAtTheTargetWithConsistentTwists)
{
    std::mt19937 rng(6);
    const Eigen::Matrix4d start = test::randomPose(rng), end = test::randomPose(rng);
    trajectory::MinJerkPoseTrajectory traj(start, end, 1.0);
    EXPECT_LT((traj.pose(0.0) - start).norm(), 1e-12);
    EXPECT_LT((traj.pose(1.0) - end).norm(), 1e-12);
    const double h = 1e-5;
    for (double t : {0.2, 0.5, 0.9}) {
        Eigen::Matrix4d pose, pose_plus, pose_minus;
        math::Vector6d v, a, v_plus, v_minus, unused;
        traj.evaluate(t, pose, v, a);
        traj.evaluate(t + h, pose_plus, v_plus, unused);
        traj.evaluate(t - h, pose_minus, v_minus, unused);
        EXPECT_LT((v - math::poseError(pose_plus, pose_minus) / (2 * h)).norm(), 1e-7);
        EXPECT_LT((a - (v_plus - v_minus) / (2 * h)).norm(), 1e-6);
    }
}
