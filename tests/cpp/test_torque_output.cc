// What leaves the controller: after a failure the last valid command is held
// for a bounded number of cycles, then the safe command (gravity
// compensation and damping); a rate limit bounds every change; the command
// is always finite and within the robot's torque limits.
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

using namespace orca;

namespace {

constexpr double kDt = 0.001;

/// The Panda holding a posture, with torque and acceleration limits that
/// can be made too small to hold it against gravity or let it fall.
struct PandaPosture {
    std::shared_ptr<robot::RobotModel> robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    optim::Controller controller{"c", robot};
    std::shared_ptr<task::JointAccelerationTask> posture;
    std::shared_ptr<constraint::JointTorqueLimitConstraint> torque_limits;
    std::shared_ptr<constraint::JointAccelerationLimitConstraint> acceleration_limits;
    Eigen::VectorXd q0 = Eigen::VectorXd::Constant(n, 0.1);

    PandaPosture()
    {
        posture = controller.addTask<task::JointAccelerationTask>("posture");
        posture->pid()->setProportionalGain(100.0);
        posture->pid()->setDerivativeGain(20.0);
        torque_limits = controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
        acceleration_limits = controller.addConstraint<constraint::JointAccelerationLimitConstraint>("acceleration");
        makeFeasible();
        controller.activateTasksAndConstraints();
        robot->setRobotState(q0, Eigen::VectorXd::Constant(n, 0.2));
    }
    /// The torques of this cycle's solution, before the output stage.
    Eigen::VectorXd solutionTorque() const
    {
        const auto t = controller.getControlVariableMapping().getSegment(optim::ControlVariable::JointTorque);
        return controller.getSolution().segment(t.start, t.size);
    }
    void makeInfeasible() // too weak to hold the arm against gravity, too slow to let it fall
    {
        torque_limits->setLimits(Eigen::VectorXd::Constant(n, -1e-3), Eigen::VectorXd::Constant(n, 1e-3));
        acceleration_limits->setLimits(Eigen::VectorXd::Constant(n, -1e-2), Eigen::VectorXd::Constant(n, 1e-2));
    }
    void makeFeasible()
    {
        torque_limits->setLimits(-robot->getJointTorqueMax(), robot->getJointTorqueMax());
        acceleration_limits->setLimits(Eigen::VectorXd::Constant(n, -1e3), Eigen::VectorXd::Constant(n, 1e3));
    }
};

} // namespace

TEST(TorqueOutput, HoldsTheLastCommandThenSendsGravityCompensationWithDamping)
{
    PandaPosture p;
    optim::FallbackPolicy policy;
    policy.hold_cycles = 3;
    policy.joint_damping = 2.0;
    p.controller.setFallbackPolicy(policy);
    ASSERT_TRUE(p.controller.update(0.0, kDt));
    EXPECT_EQ(p.controller.getCommandSource(), optim::CommandSource::Solution);
    const Eigen::VectorXd last_good = p.controller.getJointTorqueCommand();

    p.makeInfeasible();
    for (int cycle = 1; cycle <= 3; ++cycle) {
        EXPECT_FALSE(p.controller.update(cycle * kDt, kDt));
        EXPECT_EQ(p.controller.getReturnCode(), optim::ReturnCode::PrimalInfeasible);
        EXPECT_EQ(p.controller.getCommandSource(), optim::CommandSource::HeldCommand) << "cycle " << cycle;
        EXPECT_EQ(p.controller.getJointTorqueCommand(), last_good);
    }
    EXPECT_FALSE(p.controller.update(4 * kDt, kDt));
    EXPECT_EQ(p.controller.getCommandSource(), optim::CommandSource::SafeCommand);
    const Eigen::VectorXd safe =
        p.robot->getGeneralizedGravityTorques() - 2.0 * p.robot->getGeneralizedVelocity();
    EXPECT_LT((p.controller.getJointTorqueCommand() - safe).norm(), 1e-12 * safe.norm());

    // A NaN state on top: the gravity torques of the last valid state, undamped.
    Eigen::VectorXd bad = p.q0;
    bad[2] = std::numeric_limits<double>::quiet_NaN();
    p.robot->setRobotState(bad, Eigen::VectorXd::Zero(p.n));
    EXPECT_FALSE(p.controller.update(5 * kDt, kDt));
    EXPECT_EQ(p.controller.getReturnCode(), optim::ReturnCode::InvalidInput);
    EXPECT_EQ(p.controller.getCommandSource(), optim::CommandSource::SafeCommand);
    p.robot->setRobotState(p.q0, Eigen::VectorXd::Constant(p.n, 0.2));
    const Eigen::VectorXd gravity = p.robot->getGeneralizedGravityTorques();
    EXPECT_LT((p.controller.getJointTorqueCommand() - gravity).norm(), 1e-12 * gravity.norm());

    // Feasible again: the solution is sent at once (no rate limit set).
    p.makeFeasible();
    ASSERT_TRUE(p.controller.update(6 * kDt, kDt));
    EXPECT_EQ(p.controller.getCommandSource(), optim::CommandSource::Solution);
    EXPECT_LT((p.controller.getJointTorqueCommand() - p.solutionTorque()).norm(), 1e-12);
}

TEST(TorqueOutput, WithoutHoldTheSafeCommandComesAtTheFirstFailureAndRemovesGravityWhenAsked)
{
    PandaPosture p;
    p.controller.setFallbackPolicy({0, 0.0});
    p.controller.removeGravityTorquesFromSolution(true);
    ASSERT_TRUE(p.controller.update(0.0, kDt));
    p.makeInfeasible();
    EXPECT_FALSE(p.controller.update(kDt, kDt));
    EXPECT_EQ(p.controller.getCommandSource(), optim::CommandSource::SafeCommand);
    // The drives compensate gravity themselves: nothing is left to send.
    EXPECT_LT(p.controller.getJointTorqueCommand().norm(), 1e-12);
}

// As libfranka tests its limiter: changes inside the limit pass unchanged,
// changes beyond it are cut to the limit, and the output never exceeds it.
TEST(TorqueOutput, TheRateLimitBoundsEveryChangeAndPassesSmallOnes)
{
    PandaPosture p;
    const Eigen::VectorXd max_rate = Eigen::VectorXd::LinSpaced(p.n, 50.0, 200.0); // N.m/s
    p.controller.setTorqueRateLimit(max_rate);
    ASSERT_TRUE(p.controller.update(0.0, kDt)); // the first command is not limited
    EXPECT_LT((p.controller.getJointTorqueCommand() - p.solutionTorque()).norm(), 1e-12);

    // Small changes: the state drifts slowly, the command follows exactly.
    Eigen::VectorXd previous = p.controller.getJointTorqueCommand();
    for (int cycle = 1; cycle < 20; ++cycle) {
        p.robot->setRobotState(p.q0 + Eigen::VectorXd::Constant(p.n, 1e-5 * cycle), Eigen::VectorXd::Constant(p.n, 0.2));
        ASSERT_TRUE(p.controller.update(cycle * kDt, kDt));
        const Eigen::VectorXd& tau = p.controller.getJointTorqueCommand();
        ASSERT_TRUE(((tau - previous).cwiseAbs().array() < max_rate.array() * kDt).all()) << "the test moved too fast";
        EXPECT_LT((tau - p.solutionTorque()).norm(), 1e-12) << "cycle " << cycle;
        previous = tau;
    }
    // A jump of the posture target: the solution jumps by far more than the
    // limit; each step is cut to it, and the command reaches the solution.
    p.posture->setDesired(p.q0 + Eigen::VectorXd::Constant(p.n, 0.05), Eigen::VectorXd::Zero(p.n),
                          Eigen::VectorXd::Zero(p.n));
    bool limited = false, reached = false;
    for (int cycle = 20; cycle < 1000; ++cycle) {
        ASSERT_TRUE(p.controller.update(cycle * kDt, kDt));
        const Eigen::VectorXd& tau = p.controller.getJointTorqueCommand();
        const Eigen::ArrayXd step = (tau - previous).cwiseAbs().array();
        EXPECT_TRUE((step <= max_rate.array() * kDt * (1.0 + 1e-12)).all()) << "cycle " << cycle;
        limited = limited || ((step - max_rate.array() * kDt).abs() < 1e-12).any();
        reached = reached || (tau - p.solutionTorque()).norm() < 1e-12;
        previous = tau;
    }
    EXPECT_TRUE(limited) << "no step was at the limit: the test checked nothing";
    EXPECT_TRUE(reached);
}

// The QP knows the rate limit: held hard, the solution itself stays within
// rate x dt of the last command, so the output stage has nothing to cut; soft
// (the default), it pays for each step beyond and stays far closer than
// without the constraint.
TEST(TorqueOutput, TheQPKeepsTheRateLimitItself)
{
    double largest_step[3] = {0.0, 0.0, 0.0}; // without the constraint, soft, hard
    for (int variant = 0; variant < 3; ++variant) {
        PandaPosture p;
        const Eigen::VectorXd max_rate = Eigen::VectorXd::Constant(p.n, 100.0);
        p.controller.setTorqueRateLimit(max_rate);
        auto& constraint = *p.controller.getConstraint("TorqueRateLimit");
        EXPECT_TRUE(constraint.isSoft());
        if (variant == 0)
            constraint.deactivate();
        if (variant == 2)
            constraint.makeHard();
        ASSERT_TRUE(p.controller.update(0.0, kDt));
        p.posture->setDesired(p.q0 + Eigen::VectorXd::Constant(p.n, 0.05), Eigen::VectorXd::Zero(p.n),
                              Eigen::VectorXd::Zero(p.n));
        Eigen::VectorXd previous = p.controller.getJointTorqueCommand();
        for (int cycle = 1; cycle < 200; ++cycle) {
            ASSERT_TRUE(p.controller.update(cycle * kDt, kDt)) << "variant " << variant << " cycle " << cycle;
            largest_step[variant] = std::max(largest_step[variant], (p.solutionTorque() - previous).cwiseAbs().maxCoeff());
            previous = p.controller.getJointTorqueCommand();
        }
    }
    const double bound = 100.0 * kDt;
    EXPECT_GT(largest_step[0], 10.0 * bound) << "the posture's jump did not need a large step";
    EXPECT_LT(largest_step[1], 0.1 * largest_step[0]);
    EXPECT_LT(largest_step[2], bound * (1.0 + 1e-6));
}

TEST(TorqueOutput, TheCommandStaysWithinTheTorqueLimitsWhateverTheSolution)
{
    PandaPosture p;
    p.torque_limits->deactivate(); // the QP may ask for anything
    p.posture->pid()->setProportionalGain(1e6);
    p.posture->setDesired(p.q0 + Eigen::VectorXd::Constant(p.n, 1.0), Eigen::VectorXd::Zero(p.n),
                          Eigen::VectorXd::Zero(p.n));
    ASSERT_TRUE(p.controller.update(0.0, kDt));
    const Eigen::VectorXd& limit = p.robot->getJointTorqueMax();
    EXPECT_TRUE((p.solutionTorque().cwiseAbs().array() > limit.array()).any()) << "the solution stayed inside";
    EXPECT_TRUE((p.controller.getJointTorqueCommand().cwiseAbs().array() <= limit.array()).all());
    EXPECT_EQ(p.controller.getJointTorqueCommand(), p.solutionTorque().cwiseMax(-limit).cwiseMin(limit));
}

TEST(TorqueOutput, BadSettingsAreRefused)
{
    PandaPosture p;
    EXPECT_THROW(p.controller.setFallbackPolicy({-1, 0.0}), Error);
    EXPECT_THROW(p.controller.setFallbackPolicy({1, -2.0}), Error);
    EXPECT_THROW(p.controller.setFallbackPolicy({1, std::numeric_limits<double>::infinity()}), Error);
    EXPECT_THROW(p.controller.setTorqueRateLimit(Eigen::VectorXd::Ones(3)), Error);
    Eigen::VectorXd rate = Eigen::VectorXd::Ones(p.n);
    rate[4] = 0.0;
    EXPECT_THROW(p.controller.setTorqueRateLimit(rate), Error);
    rate[4] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(p.controller.setTorqueRateLimit(rate), Error);
    rate[4] = std::numeric_limits<double>::infinity(); // no limit on that joint
    EXPECT_NO_THROW(p.controller.setTorqueRateLimit(rate));
    EXPECT_NO_THROW(p.controller.setTorqueRateLimit(Eigen::VectorXd()));
}
