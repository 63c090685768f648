// Frame Jacobians and bias accelerations against finite differences of the
// frame placements along a trajectory with constant generalised velocity.
#include "TestRobots.h"

#include <orca/math/SE3Error.h>
#include <orca/robot/RobotModel.h>

#include <gtest/gtest.h>

using namespace orca;

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& w)
{
    Eigen::Matrix3d S;
    S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    return S;
}

/// exp of the body twist [v; w] * t, as a 4x4 transform (closed form).
Eigen::Matrix4d exp6(const Eigen::Vector3d& v, const Eigen::Vector3d& w, double t)
{
    const Eigen::Vector3d phi = w * t;
    const double theta = phi.norm();
    const Eigen::Matrix3d S = skew(phi);
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity(), V = Eigen::Matrix3d::Identity();
    if (theta > 1e-12) {
        R = Eigen::AngleAxisd(theta, phi / theta).toRotationMatrix();
        V += (1 - std::cos(theta)) / (theta * theta) * S + (theta - std::sin(theta)) / (theta * theta * theta) * S * S;
    }
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = R;
    T.topRightCorner<3, 1>() = V * v * t;
    return T;
}

/// The state at time t of a motion with constant generalised velocity
/// nu = [v_body ; w_body ; qd] (so dnu = 0): the base follows exp of its body
/// twist, and the world-axes base velocity given to setRobotState rotates with it.
struct ConstantVelocityMotion {
    Eigen::Matrix4d base0;
    Eigen::Vector3d v_body, w_body;
    Eigen::VectorXd q0, qd;

    void setState(robot::RobotModel& robot, double t) const
    {
        const Eigen::VectorXd q = q0 + t * qd;
        if (!robot.isFloatingBase()) {
            robot.setRobotState(q, qd);
            return;
        }
        const Eigen::Matrix4d base = base0 * exp6(v_body, w_body, t);
        const Eigen::Matrix3d R = base.topLeftCorner<3, 3>();
        math::Vector6d base_vel;
        base_vel << R * v_body, R * w_body;
        robot.setRobotState(base, q, base_vel, qd, Eigen::Vector3d(0, 0, -9.81));
    }
};

class FiniteDifferences : public ::testing::TestWithParam<std::pair<std::string, robot::BaseType>> {};

} // namespace

TEST_P(FiniteDifferences, JacobianAndBiasAccelerationMatchTheMotion)
{
    const auto [url, base] = GetParam();
    auto robot = test::loadRobot(url, base);
    std::mt19937 rng(42);
    const int n = robot->getNrOfDegreesOfFreedom();
    const auto& frames = robot->getFrameNames();
    const double h = 1e-6;

    for (int trial = 0; trial < 5; ++trial) {
        ConstantVelocityMotion motion{test::randomPose(rng), test::randomVector(3, rng), test::randomVector(3, rng),
                                      test::randomWithin(robot->getJointPosMin(), robot->getJointPosMax(), rng),
                                      test::randomVector(n, rng)};
        for (int k = 0; k < 10; ++k) {
            const std::string& frame = frames[rng() % frames.size()];
            motion.setState(*robot, 0.0);
            const Eigen::MatrixXd J = robot->getFrameFreeFloatingJacobian(frame);
            const Eigen::VectorXd nu = robot->getGeneralizedVelocity();
            const math::Vector6d twist = J * nu;
            const math::Vector6d bias = robot->getFrameBiasAcc(frame);

            motion.setState(*robot, h);
            const Eigen::Matrix4d T_plus = robot->getTransform(frame);
            const math::Vector6d twist_plus = robot->getFrameFreeFloatingJacobian(frame) * robot->getGeneralizedVelocity();
            motion.setState(*robot, -h);
            const Eigen::Matrix4d T_minus = robot->getTransform(frame);
            const math::Vector6d twist_minus = robot->getFrameFreeFloatingJacobian(frame) * robot->getGeneralizedVelocity();

            // Velocity of the origin and angular velocity, both in world axes.
            const math::Vector6d fd_twist = math::poseError(T_plus, T_minus) / (2 * h);
            EXPECT_LT((twist - fd_twist).norm(), 1e-6 * (1.0 + twist.norm())) << frame;
            // dnu = 0 along the motion, so d/dt (J nu) is the bias acceleration.
            const math::Vector6d fd_bias = (twist_plus - twist_minus) / (2 * h);
            EXPECT_LT((bias - fd_bias).norm(), 1e-5 * (1.0 + bias.norm())) << frame;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(PandaAndTalos, FiniteDifferences,
                         ::testing::Values(std::make_pair(test::kPandaUrdf, robot::BaseType::Fixed),
                                           std::make_pair(test::kTalosUrdf, robot::BaseType::Floating)),
                         test::robotName);

TEST_P(FiniteDifferences, CentreOfMassJacobianAndBiasAccelerationMatchTheMotion)
{
    const auto [url, base] = GetParam();
    auto robot = test::loadRobot(url, base);
    std::mt19937 rng(43);
    const int n = robot->getNrOfDegreesOfFreedom();
    const double h = 1e-6;
    for (int trial = 0; trial < 5; ++trial) {
        ConstantVelocityMotion motion{test::randomPose(rng), test::randomVector(3, rng), test::randomVector(3, rng),
                                      test::randomWithin(robot->getJointPosMin(), robot->getJointPosMax(), rng),
                                      test::randomVector(n, rng)};
        motion.setState(*robot, 0.0);
        const Eigen::Vector3d velocity = robot->getCenterOfMassJacobian() * robot->getGeneralizedVelocity();
        EXPECT_LT((velocity - robot->getCenterOfMassVelocity()).norm(), 1e-10);
        const Eigen::Vector3d bias = robot->getCenterOfMassBiasAcc();
        motion.setState(*robot, h);
        const Eigen::Vector3d c_plus = robot->getCenterOfMassPosition();
        const Eigen::Vector3d v_plus = robot->getCenterOfMassJacobian() * robot->getGeneralizedVelocity();
        motion.setState(*robot, -h);
        const Eigen::Vector3d c_minus = robot->getCenterOfMassPosition();
        const Eigen::Vector3d v_minus = robot->getCenterOfMassJacobian() * robot->getGeneralizedVelocity();
        EXPECT_LT((velocity - (c_plus - c_minus) / (2 * h)).norm(), 1e-6 * (1.0 + velocity.norm()));
        EXPECT_LT((bias - (v_plus - v_minus) / (2 * h)).norm(), 1e-5 * (1.0 + bias.norm()));
    }
}

TEST_P(FiniteDifferences, CentroidalMomentumRateMatchesTheMotion)
{
    const auto [url, base] = GetParam();
    auto robot = test::loadRobot(url, base);
    std::mt19937 rng(44);
    const int n = robot->getNrOfDegreesOfFreedom();
    const double h = 1e-6;
    for (int trial = 0; trial < 5; ++trial) {
        ConstantVelocityMotion motion{test::randomPose(rng), test::randomVector(3, rng), test::randomVector(3, rng),
                                      test::randomWithin(robot->getJointPosMin(), robot->getJointPosMax(), rng),
                                      test::randomVector(n, rng)};
        motion.setState(*robot, 0.0);
        const math::Vector6d momentum = robot->getCentroidalMomentum();
        // h = Ag nu, and its linear part is m times the CoM velocity.
        EXPECT_LT((robot->getCentroidalMomentumMatrix() * robot->getGeneralizedVelocity() - momentum).norm(), 1e-10);
        EXPECT_LT((momentum.head<3>() - robot->getTotalMass() * robot->getCenterOfMassVelocity()).norm(),
                  1e-9 * (1.0 + momentum.norm()));
        const math::Vector6d bias_rate = robot->getCentroidalMomentumBiasRate();
        motion.setState(*robot, h);
        const math::Vector6d plus = robot->getCentroidalMomentum();
        motion.setState(*robot, -h);
        const math::Vector6d minus = robot->getCentroidalMomentum();
        // dnu = 0 along the motion, so h_dot = dAg nu.
        EXPECT_LT((bias_rate - (plus - minus) / (2 * h)).norm(), 1e-5 * (1.0 + bias_rate.norm()));
    }
}
