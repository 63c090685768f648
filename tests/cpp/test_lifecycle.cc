// The lifecycle seen from outside: callbacks in order, a task removed only
// when its ramp has ended, an activation that fails leaves Error, and the
// torque command stays continuous while tasks come and go.
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace orca;

namespace {
constexpr double kPeriod = 1e-3;

struct Panda {
    std::shared_ptr<robot::RobotModel> robot = test::loadRobot(test::kPandaUrdf);
    optim::Controller controller{"panda", robot};
    std::shared_ptr<task::CartesianTask> hand;
    std::shared_ptr<task::JointAccelerationTask> posture;

    Panda()
    {
        const int n = robot->getNrOfDegreesOfFreedom();
        const Eigen::VectorXd q = 0.5 * (robot->getJointPosMin() + robot->getJointPosMax());
        robot->setRobotState(q, Eigen::VectorXd::Zero(n));
        posture = controller.addTask<task::JointAccelerationTask>("posture");
        posture->pid()->setProportionalGain(25.0);
        posture->pid()->setDerivativeGain(10.0);
        posture->setWeight(1e-3);
        hand = controller.addTask<task::CartesianTask>("hand");
        auto servo = std::make_shared<common::CartesianAccelerationPID>("hand_servo");
        servo->setControlFrame("panda_hand");
        servo->pid()->setProportionalGain(100.0);
        servo->pid()->setDerivativeGain(20.0);
        hand->setServoController(servo);
        controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque_limits");
        // A target 20 cm away: the task asks for a large acceleration at once.
        Eigen::Matrix4d target = robot->getTransform("panda_hand");
        target(0, 3) += 0.2;
        servo->setDesired(target, math::Vector6d::Zero(), math::Vector6d::Zero());
    }
};
} // namespace

TEST(Lifecycle, CallbacksFollowTheStates)
{
    Panda panda;
    std::vector<std::string> calls;
    auto& hand = *panda.hand;
    hand.onActivationCallback([&] { calls.push_back("activation"); });
    hand.onActivatedCallback([&] { calls.push_back("activated"); });
    hand.onDeactivationCallback([&] { calls.push_back("deactivation"); });
    hand.onDeactivatedCallback([&] { calls.push_back("deactivated"); });
    int begins = 0, ends = 0;
    std::string cycle; // U: controller begin, b / e: the task's compute begin / end, E: controller end
    hand.onComputeBeginCallback([&](double, double) { ++begins; cycle += 'b'; });
    hand.onComputeEndCallback([&](double, double) { ++ends; cycle += 'e'; });
    int controller_begins = 0, controller_ends = 0;
    panda.controller.onUpdateBeginCallback([&](double t, double dt) {
        EXPECT_DOUBLE_EQ(dt, kPeriod);
        EXPECT_NEAR(t, controller_begins * kPeriod, 1e-12);
        ++controller_begins;
        cycle += 'U';
    });
    panda.controller.onUpdateEndCallback([&](double, double) { ++controller_ends; cycle += 'E'; });
    hand.setRampDuration(0.01);
    panda.controller.activateTasksAndConstraints();
    EXPECT_EQ(calls, std::vector<std::string>{"activation"});
    int k = 0;
    for (; k < 20; ++k)
        ASSERT_TRUE(panda.controller.update(k * kPeriod, kPeriod));
    EXPECT_EQ(calls, (std::vector<std::string>{"activation", "activated"}));
    hand.deactivate();
    for (; k < 40; ++k)
        ASSERT_TRUE(panda.controller.update(k * kPeriod, kPeriod));
    EXPECT_EQ(calls, (std::vector<std::string>{"activation", "activated", "deactivation", "deactivated"}));
    // Computed while active, ramps included, not after.
    EXPECT_EQ(begins, ends);
    EXPECT_GE(begins, 20);
    EXPECT_LT(begins, 40);
    EXPECT_EQ(controller_begins, 40);
    EXPECT_EQ(controller_ends, 40);
}

TEST(Lifecycle, RemovalWaitsForTheEndOfTheRamp)
{
    Panda panda;
    panda.hand->setRampDuration(0.05);
    panda.controller.activateTasksAndConstraints();
    for (int k = 0; k < 60; ++k)
        ASSERT_TRUE(panda.controller.update(k * kPeriod, kPeriod));
    ASSERT_EQ(panda.hand->getState(), common::TaskState::Activated);
    panda.controller.removeTask("hand");
    EXPECT_EQ(panda.hand->getState(), common::TaskState::Deactivating);
    EXPECT_NO_THROW(panda.controller.getTask("hand")); // still there while it ramps down
    double previous = panda.hand->getRampFactor();
    int k = 60;
    for (; panda.hand->getState() == common::TaskState::Deactivating; ++k) {
        ASSERT_TRUE(panda.controller.update(k * kPeriod, kPeriod));
        EXPECT_LE(panda.hand->getRampFactor(), previous);
        previous = panda.hand->getRampFactor();
        ASSERT_LT(k, 200);
    }
    EXPECT_NEAR((k - 60) * kPeriod, 0.05, 1.5e-3);
    ASSERT_TRUE(panda.controller.update(k * kPeriod, kPeriod));
    EXPECT_THROW(panda.controller.getTask("hand"), Error);
}

TEST(Lifecycle, AFailedActivationLeavesErrorAndCanBeRetried)
{
    Panda panda;
    auto orphan = panda.controller.addTask<task::CartesianTask>("no_servo");
    EXPECT_THROW(orphan->activate(), Error);
    EXPECT_EQ(orphan->getState(), common::TaskState::Error);
    EXPECT_FALSE(orphan->isActive());
    auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
    servo->setControlFrame("panda_link5");
    orphan->setServoController(servo);
    EXPECT_TRUE(orphan->activate());
    EXPECT_EQ(orphan->getState(), common::TaskState::Activated);
}

TEST(Lifecycle, TorqueStaysContinuousWhileATaskRampsInAndOut)
{
    // The state is held still: every change of the torque comes from the
    // task's weight. Without a ramp the first cycle jumps; with one the
    // change per cycle stays bounded, and shrinks as the ramp lengthens.
    const auto largest_step = [](double ramp) {
        Panda panda;
        panda.hand->setRampDuration(ramp);
        for (const char* name : {"DynamicsEquation", "torque_limits"})
            panda.controller.getConstraint(name)->activate();
        panda.controller.getTask("GlobalRegularisation")->activate();
        panda.posture->activate();
        int k = 0;
        for (; k < 5; ++k)
            EXPECT_TRUE(panda.controller.update(k * kPeriod, kPeriod));
        Eigen::VectorXd previous = panda.controller.getJointTorqueCommand();
        double largest = 0.0;
        panda.hand->activate();
        for (int end = k + 1000; k < end; ++k) {
            if (k == end - 500)
                panda.hand->deactivate();
            EXPECT_TRUE(panda.controller.update(k * kPeriod, kPeriod));
            const Eigen::VectorXd& torque = panda.controller.getJointTorqueCommand();
            largest = std::max(largest, (torque - previous).cwiseAbs().maxCoeff());
            previous = torque;
        }
        return largest;
    };
    const double with_ramp = largest_step(0.3);
    const double without_ramp = largest_step(0.0);
    // Measured: 2.8 N.m per cycle with a 0.3 s ramp, 0.85 with 1 s, 79 without.
    // Most of the change happens while the hand's weight passes the
    // posture's (1e-3), early in the ramp: a longer ramp spreads it.
    EXPECT_LT(with_ramp, 4.0) << "N.m per cycle";
    EXPECT_GT(without_ramp, 15.0 * with_ramp);
    EXPECT_LT(largest_step(1.0), 0.4 * with_ramp);
}

TEST(Lifecycle, ActivatingAgainCancelsAPendingRemoval)
{
    Panda panda;
    panda.hand->setRampDuration(0.02);
    panda.controller.activateTasksAndConstraints();
    int k = 0;
    for (; k < 30; ++k)
        ASSERT_TRUE(panda.controller.update(k * kPeriod, kPeriod));
    panda.controller.removeTask("hand");
    ASSERT_TRUE(panda.controller.update(k++ * kPeriod, kPeriod));
    // Mid-ramp: deactivating, so activate() refuses; once deactivated it may come back.
    EXPECT_FALSE(panda.hand->activate());
    for (; panda.hand->getState() == common::TaskState::Deactivating; ++k)
        ASSERT_TRUE(panda.controller.update(k * kPeriod, kPeriod));
    EXPECT_TRUE(panda.hand->activate());
    for (int end = k + 50; k < end; ++k)
        ASSERT_TRUE(panda.controller.update(k * kPeriod, kPeriod));
    EXPECT_NO_THROW(panda.controller.getTask("hand"));
    EXPECT_EQ(panda.hand->getState(), common::TaskState::Activated);
}
