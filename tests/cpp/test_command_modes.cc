// The command modes of the output stage: a joint impedance command whose
// drive law gives the torque command at the measured state, and position
// and velocity commands integrated from the solution's accelerations that
// never pass a limit, holding still after a failure.
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace orca;

namespace {

constexpr double kDt = 0.001;

/// The Panda sent towards a posture beyond its position limits, so that the
/// commands run into them.
struct PandaBeyondLimits {
    std::shared_ptr<robot::RobotModel> robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    optim::Controller controller{"c", robot};
    std::shared_ptr<task::JointAccelerationTask> posture;

    PandaBeyondLimits()
    {
        posture = controller.addTask<task::JointAccelerationTask>("posture");
        posture->pid()->setProportionalGain(400.0);
        posture->pid()->setDerivativeGain(10.0);
        const Eigen::VectorXd beyond = robot->getJointPosMax() + Eigen::VectorXd::Constant(n, 0.5);
        posture->setDesired(beyond, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
        controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
        controller.activateTasksAndConstraints();
    }
    Eigen::VectorXd middle() const { return 0.5 * (robot->getJointPosMin() + robot->getJointPosMax()); }
};

} // namespace

TEST(CommandModes, JointImpedanceAppliesTheTorqueCommandAtTheMeasuredState)
{
    PandaBeyondLimits p;
    std::mt19937 rng(3);
    const Eigen::VectorXd kp = Eigen::VectorXd::LinSpaced(p.n, 20.0, 300.0);
    const Eigen::VectorXd kd = Eigen::VectorXd::LinSpaced(p.n, 0.5, 8.0);
    p.controller.setCommandMode(optim::CommandMode::JointImpedance);
    p.controller.setDriveGains(kp, kd);
    for (int k = 0; k < 20; ++k) {
        test::setRandomState(*p.robot, rng);
        ASSERT_TRUE(p.controller.update(k * kDt, kDt));
        const Eigen::VectorXd& q = p.robot->getJointPos();
        const Eigen::VectorXd& dq = p.robot->getJointVel();
        const Eigen::VectorXd& ddq = p.controller.getJointAccelerationCommand();
        const Eigen::VectorXd& q_des = p.controller.getJointPositionCommand();
        const Eigen::VectorXd& dq_des = p.controller.getJointVelocityCommand();
        // The drive's law at the measured state is the torque command.
        const Eigen::VectorXd drive =
            kp.cwiseProduct(q_des - q) + kd.cwiseProduct(dq_des - dq) + p.controller.getJointFeedforwardTorque();
        const Eigen::VectorXd& tau = p.controller.getJointTorqueCommand();
        EXPECT_LT((drive - tau).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + tau.cwiseAbs().maxCoeff()));
        // One step of the commanded acceleration from the measured state.
        EXPECT_LT((dq_des - (dq + kDt * ddq)).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT((q_des - (q + kDt * dq + 0.5 * kDt * kDt * ddq)).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_GT((q_des - q).norm(), 0.0);
    }
}

TEST(CommandModes, PositionCommandsNeverPassALimitNorMoveMoreThanTheStep)
{
    PandaBeyondLimits p;
    const Eigen::VectorXd step = Eigen::VectorXd::Constant(p.n, 2e-3);
    p.controller.setCommandMode(optim::CommandMode::JointPosition);
    p.controller.setMaximumCommandStep(step);
    // The position servo followed perfectly: the state is the command.
    Eigen::VectorXd q = p.middle(), dq = Eigen::VectorXd::Zero(p.n);
    Eigen::VectorXd previous = q;
    bool step_limited = false;
    for (int k = 0; k < 3000; ++k) {
        p.robot->setRobotState(q, dq);
        ASSERT_TRUE(p.controller.update(k * kDt, kDt));
        const Eigen::VectorXd& q_des = p.controller.getJointPositionCommand();
        ASSERT_TRUE((q_des.array() <= p.robot->getJointPosMax().array()).all()) << "cycle " << k;
        ASSERT_TRUE((q_des.array() >= p.robot->getJointPosMin().array()).all()) << "cycle " << k;
        ASSERT_LE((q_des - previous).cwiseAbs().maxCoeff(), 2e-3 + 1e-15) << "cycle " << k;
        step_limited = step_limited || (q_des - previous).cwiseAbs().maxCoeff() > 2e-3 - 1e-12;
        dq = p.controller.getJointVelocityCommand();
        previous = q = q_des;
    }
    EXPECT_TRUE(step_limited);
    // Pressed against the upper limits at the end.
    EXPECT_LT((p.robot->getJointPosMax() - q).cwiseAbs().maxCoeff(), 1e-9);

    // A failed cycle holds the last command still.
    p.controller.getSolver().setTimeBudget(1e-9);
    p.robot->setRobotState(p.middle(), Eigen::VectorXd::Constant(p.n, 0.3));
    EXPECT_FALSE(p.controller.update(3.0, kDt));
    EXPECT_EQ(p.controller.getJointPositionCommand(), q);
    EXPECT_EQ(p.controller.getJointVelocityCommand(), Eigen::VectorXd::Zero(p.n));
}

TEST(CommandModes, VelocityCommandsKeepTheVelocityAndPositionLimits)
{
    PandaBeyondLimits p;
    p.controller.setCommandMode(optim::CommandMode::JointVelocity);
    const Eigen::VectorXd& q_max = p.robot->getJointPosMax();
    const Eigen::VectorXd& q_min = p.robot->getJointPosMin();
    const Eigen::VectorXd& v_max = p.robot->getJointVelMax();
    Eigen::VectorXd q = p.middle(), dq = Eigen::VectorXd::Zero(p.n);
    bool at_velocity_limit = false;
    for (int k = 0; k < 3000; ++k) {
        p.robot->setRobotState(q, dq);
        ASSERT_TRUE(p.controller.update(k * kDt, kDt));
        const Eigen::VectorXd& dq_des = p.controller.getJointVelocityCommand();
        ASSERT_TRUE((dq_des.cwiseAbs().array() <= v_max.array() + 1e-12).all()) << "cycle " << k;
        const Eigen::VectorXd next = q + kDt * dq_des;
        ASSERT_TRUE((next.array() <= q_max.array() + 1e-12).all()) << "cycle " << k;
        ASSERT_TRUE((next.array() >= q_min.array() - 1e-12).all()) << "cycle " << k;
        at_velocity_limit = at_velocity_limit || ((dq_des.cwiseAbs() - v_max).array() > -1e-9).any();
        q = next; // the velocity servo followed perfectly
        dq = dq_des;
    }
    EXPECT_TRUE(at_velocity_limit);
    EXPECT_LT((q_max - q).cwiseAbs().maxCoeff(), 1e-9);
    p.controller.getSolver().setTimeBudget(1e-9);
    EXPECT_FALSE(p.controller.update(3.0, kDt));
    EXPECT_EQ(p.controller.getJointVelocityCommand(), Eigen::VectorXd::Zero(p.n));
}

TEST(CommandModes, BadGainsAndStepsAreRefusedByName)
{
    PandaBeyondLimits p;
    const auto expectError = [](auto&& call, const std::string& fragment) {
        try {
            call();
            FAIL() << "no error for " << fragment;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        }
    };
    expectError([&] { p.controller.setDriveGains(Eigen::VectorXd::Ones(3), Eigen::VectorXd::Ones(p.n)); },
                "drive gains must be 8 finite values >= 0");
    expectError([&] { p.controller.setDriveGains(-Eigen::VectorXd::Ones(p.n), Eigen::VectorXd::Ones(p.n)); },
                "some are negative");
    expectError([&] { p.controller.setMaximumCommandStep(Eigen::VectorXd::Zero(p.n)); }, "values > 0");
}
