// Limits a description writes as 0 (or as lower = upper) for "not given":
// read as absent and said once, and a limit the configuration gives wins.
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace orca;

namespace {
const std::string kDoublePendulumUrdf =
    "package://example-robot-data/robots/double_pendulum_description/urdf/double_pendulum.urdf";
}

TEST(DescriptionLimits, ZeroEffortAndVelocityAndEqualPositionsAreReadAsAbsent)
{
    // double_pendulum.urdf: lower="0" upper="0" effort="0" velocity="0" on both joints.
    auto robot = test::loadRobot(kDoublePendulumUrdf);
    ASSERT_EQ(robot->getNrOfDegreesOfFreedom(), 2);
    for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(robot->getJointPosMin()[i], -INFINITY);
        EXPECT_EQ(robot->getJointPosMax()[i], INFINITY);
        EXPECT_EQ(robot->getJointVelMax()[i], INFINITY);
        EXPECT_EQ(robot->getJointTorqueMax()[i], INFINITY);
    }
    // One sentence per joint and limit, naming both.
    const auto& warnings = robot->getLoadWarnings();
    ASSERT_EQ(warnings.size(), 6u);
    for (const std::string joint : {"joint1", "joint2"})
        for (const std::string limit : {"lower = upper", "velocity=\"0\"", "effort=\"0\""}) {
            const auto said = std::count_if(warnings.begin(), warnings.end(), [&](const std::string& w) {
                return w.find("'" + joint + "'") != std::string::npos && w.find(limit) != std::string::npos;
            });
            EXPECT_EQ(said, 1) << joint << ", " << limit;
        }
    // A description that gives its limits says nothing.
    EXPECT_TRUE(test::loadRobot(test::kPandaUrdf)->getLoadWarnings().empty());
}

TEST(DescriptionLimits, TheTorqueLimitConstraintKeepsNoZeroLimitAndTakesAGivenOne)
{
    auto robot = test::loadRobot(kDoublePendulumUrdf);
    robot->setRobotState(Eigen::Vector2d(0.3, -0.4), Eigen::Vector2d::Zero());
    optim::Controller controller("c", robot);
    auto posture = controller.addTask<task::JointAccelerationTask>("posture");
    posture->pid()->setProportionalGain(100.0);
    posture->pid()->setDerivativeGain(20.0);
    posture->setDesired(Eigen::Vector2d(0.3, -0.4), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    auto torque_limits = controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque_limits");
    controller.activateTasksAndConstraints();
    ASSERT_TRUE(controller.update(0.0, 0.001));
    // Gravity is compensated: the command is the gravity torque, not zero.
    const Eigen::VectorXd& gravity = robot->getGeneralizedGravityTorques();
    ASSERT_GT(gravity.norm(), 0.05);
    EXPECT_LT((controller.getJointTorqueCommand() - gravity).norm(), 1e-6 * gravity.norm());
    // A limit given explicitly wins over the description's absent one.
    torque_limits->setLimits(Eigen::Vector2d::Constant(-0.02), Eigen::Vector2d::Constant(0.02));
    ASSERT_TRUE(controller.update(0.001, 0.001));
    EXPECT_LE(controller.getJointTorqueCommand().cwiseAbs().maxCoeff(), 0.02 + 1e-9);
}
