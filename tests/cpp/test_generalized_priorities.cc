// Generalized priorities (ResolutionStrategy::Generalized): one weighted QP,
// each task seeing the accelerations through its generalized projector.
// Checked against the strict cascade (priority 1), the weighted sum
// (priority 0), for a smooth torque command while two tasks exchange their
// priorities, and for the dynamics and the contacts on Talos.
#include "BalanceChecks.h"
#include "ConflictingPanda.h"
#include "TalosBalanceController.h"
#include "Backends.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

using namespace orca;
using test::ConflictingPanda;
using test::residual;

namespace {

constexpr double kDt = 0.001;
constexpr auto kGeneralized = optim::ResolutionStrategy::Generalized;

class GeneralizedPriorities : public ::testing::TestWithParam<optim::QPSolverImplType> {};

INSTANTIATE_TEST_SUITE_P(Backends, GeneralizedPriorities,
                         test::everyBackend(),
                         [](const auto& info) { return std::string(optim::toString(info.param)); });

/// Relative distance of two vectors.
double distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).norm() / (1.0 + b.norm()); }

} // namespace

TEST_P(GeneralizedPriorities, PriorityOneReproducesTheStrictHierarchy)
{
    // By default the priority levels give the pairwise priorities: the hand
    // (level 0) strictly above the posture (level 1).
    ConflictingPanda generalized(kGeneralized, GetParam());
    EXPECT_EQ(generalized.controller.getTaskPriority("hand", "posture"), 1.0);
    EXPECT_EQ(generalized.controller.getTaskPriority("posture", "hand"), 0.0);
    ASSERT_TRUE(generalized.controller.update(0.0, kDt)) << optim::toString(generalized.controller.getReturnCode());
    ConflictingPanda cascade(optim::ResolutionStrategy::MultiLevelWeighted, GetParam());
    ASSERT_TRUE(cascade.controller.update(0.0, kDt));
    ConflictingPanda alone(optim::ResolutionStrategy::OneLevelWeighted, GetParam(), true, false);
    ASSERT_TRUE(alone.controller.update(0.0, kDt));

    const Eigen::VectorXd& x = generalized.controller.getSolution();
    EXPECT_LT(std::abs(residual(*generalized.hand, x).norm() -
                       residual(*alone.hand, alone.controller.getSolution()).norm()),
              1e-6);
    // The posture spans every joint: the strict hierarchy's whole result.
    EXPECT_LT(distance(generalized.controller.getJointAccelerationCommand(),
                       cascade.controller.getJointAccelerationCommand()),
              1e-6);
    EXPECT_LT(distance(generalized.controller.getJointTorqueCommand(), cascade.controller.getJointTorqueCommand()),
              1e-6);
}

TEST_P(GeneralizedPriorities, PriorityZeroReproducesTheWeightedSum)
{
    ConflictingPanda generalized(kGeneralized, GetParam());
    generalized.controller.setTaskPriority("hand", "posture", 0.0);
    ASSERT_TRUE(generalized.controller.update(0.0, kDt)) << optim::toString(generalized.controller.getReturnCode());
    ConflictingPanda weighted(optim::ResolutionStrategy::OneLevelWeighted, GetParam());
    ASSERT_TRUE(weighted.controller.update(0.0, kDt));
    EXPECT_LT(distance(generalized.controller.getJointAccelerationCommand(),
                       weighted.controller.getJointAccelerationCommand()),
              1e-6);
    EXPECT_LT(distance(generalized.controller.getJointTorqueCommand(), weighted.controller.getJointTorqueCommand()),
              1e-6);
    // They conflict: weighted, the hand gives way.
    EXPECT_GT(residual(*generalized.hand, generalized.controller.getSolution()).norm(), 1e-3);
}

TEST_P(GeneralizedPriorities, APartialPriorityLiesBetween)
{
    // The hand's residual falls as its priority over the posture rises.
    double last = std::numeric_limits<double>::infinity();
    for (const double priority : {0.0, 0.5, 0.9, 1.0}) {
        ConflictingPanda generalized(kGeneralized, GetParam());
        generalized.controller.setTaskPriority("hand", "posture", priority);
        ASSERT_TRUE(generalized.controller.update(0.0, kDt));
        const double hand = residual(*generalized.hand, generalized.controller.getSolution()).norm();
        EXPECT_LT(hand, last) << "priority " << priority;
        last = hand;
    }
}

/// Runs the Panda for 0.8 s on its own commanded accelerations (explicit
/// Euler), the hand over the posture, and from t = 0.2 s makes the posture
/// strictly higher over `duration`; returns the largest torque step of one
/// cycle during the exchange and leaves the controller at the end.
double largestTorqueStep(ConflictingPanda& panda, double duration)
{
    auto& robot = *panda.robot;
    Eigen::VectorXd q = robot.getJointPos(), v = robot.getJointVel();
    Eigen::VectorXd last = Eigen::VectorXd::Zero(panda.n);
    double largest = 0.0;
    for (int k = 0; k < 800; ++k) {
        const double t = k * kDt;
        if (k == 200)
            panda.controller.exchangeTaskPriorities("hand", "posture", duration);
        robot.setRobotState(q, v);
        EXPECT_TRUE(panda.controller.update(t, kDt)) << "t " << t;
        const Eigen::VectorXd& tau = panda.controller.getJointTorqueCommand();
        EXPECT_TRUE(tau.allFinite());
        if (k >= 200)
            largest = std::max(largest, (tau - last).cwiseAbs().maxCoeff());
        last = tau;
        const Eigen::VectorXd& a = panda.controller.getJointAccelerationCommand();
        q += kDt * v;
        v += kDt * a;
    }
    return largest;
}

TEST_P(GeneralizedPriorities, AnExchangeOverADurationKeepsTheTorqueContinuous)
{
    ConflictingPanda sudden(kGeneralized, GetParam());
    const double jump = largestTorqueStep(sudden, 0.0);
    ConflictingPanda smooth(kGeneralized, GetParam());
    const double step = largestTorqueStep(smooth, 0.5);
    EXPECT_FALSE(smooth.controller.priorityTransitionInProgress());
    EXPECT_EQ(smooth.controller.getTaskPriority("posture", "hand"), 1.0);
    EXPECT_EQ(smooth.controller.getTaskPriority("hand", "posture"), 0.0);
    // Exchanged at once, the torque jumps (by 83 N.m); over 0.5 s (500
    // cycles) it moves by a small part of that per cycle (about 1 N.m, what
    // the motion itself gives at fixed priorities).
    EXPECT_GT(jump, 10.0) << "the exchange must matter for this test to mean anything";
    EXPECT_LT(step, 0.02 * jump) << "largest step " << step << " N.m, sudden jump " << jump << " N.m";

    // Now the posture is strictly above, and it spans every joint: the hand is
    // left nothing, the posture gets what it asks.
    const Eigen::VectorXd a_p = -smooth.posture->getf();
    EXPECT_LT(distance(smooth.controller.getJointAccelerationCommand(), a_p), 1e-6);
}

TEST(GeneralizedPriorities, BadPrioritiesAreRefused)
{
    ConflictingPanda generalized(kGeneralized, optim::QPSolverImplType::eiquadprog);
    auto& c = generalized.controller;
    EXPECT_THROW(c.setTaskPriority("hand", "nope", 1.0), Error);
    EXPECT_THROW(c.setTaskPriority("hand", "hand", 1.0), Error);
    EXPECT_THROW(c.setTaskPriority("hand", "posture", 1.5), Error);
    EXPECT_THROW(c.setTaskPriority("hand", "posture", std::nan("")), Error);
    EXPECT_THROW(c.setTaskPriority("hand", "posture", 1.0, -1.0), Error);
    EXPECT_THROW(c.setTaskPriority("GlobalRegularisation", "posture", 1.0), Error);
    ConflictingPanda weighted(optim::ResolutionStrategy::OneLevelWeighted, optim::QPSolverImplType::eiquadprog);
    try {
        weighted.controller.setTaskPriority("hand", "posture", 1.0);
        FAIL() << "expected orca::Error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("Generalized"), std::string::npos) << e.what();
    }
}

TEST_P(GeneralizedPriorities, TalosKeepsTheDynamicsAndTheContactsUnderPartialPriorities)
{
    auto robot = test::movingTalos();
    const auto solve = [&](optim::ResolutionStrategy strategy) {
        auto controller = test::talosBalanceController(robot, GetParam(), true, strategy);
        if (strategy == kGeneralized) {
            // The CoM strictly above the torso and the posture, the torso half above the posture.
            controller->setTaskPriority("com", "torso", 1.0);
            controller->setTaskPriority("com", "posture", 1.0);
            controller->setTaskPriority("torso", "posture", 0.5);
        }
        EXPECT_TRUE(controller->update(0.0, kDt)) << optim::toString(controller->getReturnCode());
        return test::expectBalanceConsistent(*controller, *robot);
    };
    // The priorities change the motion (the posture gives way to the others).
    const Eigen::VectorXd weighted = solve(optim::ResolutionStrategy::OneLevelWeighted);
    const Eigen::VectorXd prioritised = solve(kGeneralized);
    EXPECT_GT((weighted - prioritised).norm(), 1e-3);
}
