// The real-time loop: a fixed period on absolute deadlines, its timing
// measured, overruns counted and skipped, a failed read counted, the solver
// given a budget; the simulated robot holding a posture through every
// command mode's drive.
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <sched.h>

using namespace orca;

namespace {

constexpr double kPeriod = 0.001;

struct HoldingPanda {
    std::shared_ptr<robot::RobotModel> robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    const Eigen::VectorXd home = (Eigen::VectorXd(8) << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02).finished();
    optim::Controller controller{"c", robot};
    runtime::SimulatedRobot simulated{test::kPandaUrdf, home, kPeriod, 4};

    HoldingPanda()
    {
        auto posture = controller.addTask<task::JointAccelerationTask>("posture");
        posture->pid()->setProportionalGain(100.0);
        posture->pid()->setDerivativeGain(20.0);
        posture->setDesired(home, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
        controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
        controller.activateTasksAndConstraints();
    }
};

/// An interface that takes `delay` in each read, and fails the reads asked.
struct SlowRobot : runtime::RobotInterface {
    runtime::RobotInterface& inner;
    std::chrono::microseconds delay;
    int reads = 0, fail_from = 1 << 30;
    SlowRobot(runtime::RobotInterface& robot, std::chrono::microseconds d) : inner(robot), delay(d) {}
    bool readState(robot::RobotModel& robot) override
    {
        std::this_thread::sleep_for(delay);
        return reads++ < fail_from && inner.readState(robot);
    }
    void writeCommand(const optim::Controller& controller) override { inner.writeCommand(controller); }
};

} // namespace

TEST(RealTimeLoop, KeepsItsPeriodMeasuresItsCyclesAndHoldsThePosture)
{
    HoldingPanda p;
    runtime::RealTimeLoop loop(p.controller, *p.robot, p.simulated, kPeriod);
    const auto begin = std::chrono::steady_clock::now();
    const runtime::LoopReport report = loop.run(300);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    EXPECT_EQ(report.cycles, 300);
    EXPECT_EQ(report.failed_cycles, 0);
    // Absolute deadlines: 300 periods take 0.3 s, not 0.3 s plus the work.
    EXPECT_GT(seconds, 0.299);
    EXPECT_LT(seconds, 0.35 + kPeriod * report.missed_periods);
    for (const auto& s : {report.jitter, report.compute, report.cycle}) {
        EXPECT_LE(s.median, s.p99);
        EXPECT_LE(s.p99, s.max);
    }
    EXPECT_GT(report.compute.median, 0.0);
    EXPECT_LE(report.compute.median, report.cycle.median);
    // The solver was given half the period.
    EXPECT_DOUBLE_EQ(p.controller.getSolver().getTimeBudget(), 0.5 * kPeriod);
    EXPECT_LT((p.simulated.jointPositions() - p.home).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(RealTimeLoop, CountsOverrunsSkipsMissedPeriodsAndFailedReads)
{
    HoldingPanda p;
    SlowRobot slow(p.simulated, std::chrono::microseconds(2500));
    runtime::RealTimeLoop loop(p.controller, *p.robot, slow, kPeriod);
    runtime::LoopReport report = loop.run(20);
    // Each cycle takes 2.5 periods: it ends after the next period's start.
    EXPECT_EQ(report.overruns, 20);
    EXPECT_GE(report.missed_periods, 20);
    EXPECT_EQ(report.failed_cycles, 0);
    EXPECT_GT(report.cycle.median, 2500.0);

    HoldingPanda q;
    SlowRobot failing(q.simulated, std::chrono::microseconds(0));
    failing.fail_from = 10;
    runtime::RealTimeLoop second(q.controller, *q.robot, failing, kPeriod);
    report = second.run(30);
    EXPECT_EQ(report.failed_cycles, 20);
}

TEST(RealTimeLoop, ThePolicyObtainedIsSaidAndBadArgumentsAreRefused)
{
    HoldingPanda p;
    runtime::RealTimeLoop loop(p.controller, *p.robot, p.simulated, kPeriod);
    loop.requestRealTime(10);
    const auto report = loop.run(5);
    sched_param normal{};
    sched_setscheduler(0, SCHED_OTHER, &normal); // the other tests run as before
    // Either granted or refused with the reason: never silent.
    EXPECT_TRUE(report.scheduling == "SCHED_FIFO, priority 10" ||
                report.scheduling.rfind("default (SCHED_FIFO refused: ", 0) == 0)
        << report.scheduling;
    EXPECT_THROW(runtime::RealTimeLoop(p.controller, *p.robot, p.simulated, 0.0), Error);
    EXPECT_THROW(loop.run(0), Error);
    EXPECT_THROW(loop.requestRealTime(100), Error);
    EXPECT_THROW(loop.setSolveBudgetFraction(1.5), Error);
    EXPECT_THROW(runtime::SimulatedRobot(test::kPandaUrdf, Eigen::VectorXd::Zero(3), kPeriod), Error);
    EXPECT_THROW(runtime::SimulatedRobot(test::kPandaUrdf, p.home, kPeriod, 0), Error);
}

TEST(SimulatedRobot, HoldsThePostureThroughEveryCommandModesDrive)
{
    for (const auto mode : {optim::CommandMode::Torque, optim::CommandMode::JointImpedance,
                            optim::CommandMode::JointPosition, optim::CommandMode::JointVelocity}) {
        HoldingPanda p;
        p.controller.setCommandMode(mode);
        // Stiff servos on the big joints, softer on the light wrist and fingers
        // (as tests/python/test_command_modes.py gives MuJoCo's).
        Eigen::VectorXd kp(8), kd(8);
        kp << 1e4, 1e4, 1e4, 1e4, 3000, 3000, 600, 1000;
        kd << 150, 150, 150, 150, 18, 18, 3, 5;
        p.controller.setDriveGains(kp, kd);
        for (int k = 0; k < 1000; ++k) {
            ASSERT_TRUE(p.simulated.readState(*p.robot));
            ASSERT_TRUE(p.controller.update(k * kPeriod, kPeriod)) << optim::toString(mode);
            p.simulated.writeCommand(p.controller);
        }
        EXPECT_LT((p.simulated.jointPositions() - p.home).cwiseAbs().maxCoeff(), 2e-3) << optim::toString(mode);
    }
}
