// Joint position and velocity limits as viable acceleration bounds: the
// bounds keep every joint able to stop inside its limits (checked by
// simulating the braking), the QP stays feasible from any state inside the
// limits and even from states that cannot be saved, and a joint driven
// against its limits never crosses them.
#include "Backends.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

#include <algorithm>

using namespace orca;

namespace {
constexpr double kCapacity = 10.0; // rad/s^2
constexpr double kPeriod = 1e-3;

/// Brakes at the capacity from (q, qdot) with semi-implicit Euler steps
/// until the joint stops; returns the furthest position reached in the
/// direction of qdot.
double stoppingPosition(double q, double qdot, double A, double dt)
{
    const double direction = qdot >= 0.0 ? 1.0 : -1.0;
    double furthest = q;
    for (int k = 0; k < 100000 && qdot * direction > 0.0; ++k) {
        qdot -= direction * A * dt;
        q += dt * qdot;
        furthest = direction > 0 ? std::max(furthest, q) : std::min(furthest, q);
    }
    return furthest;
}

struct Limited {
    std::shared_ptr<robot::RobotModel> robot = test::loadRobot(test::kPandaUrdf);
    optim::Controller controller;
    std::shared_ptr<constraint::JointPositionLimitConstraint> position;
    std::shared_ptr<constraint::JointVelocityLimitConstraint> velocity;
    std::shared_ptr<task::JointAccelerationTask> posture;

    explicit Limited(optim::QPSolverImplType solver = optim::QPSolverImplType::proxqp)
        : controller("limited", robot, optim::ResolutionStrategy::OneLevelWeighted, solver)
    {
        const int n = robot->getNrOfDegreesOfFreedom();
        position = controller.addConstraint<constraint::JointPositionLimitConstraint>("position_limits");
        velocity = controller.addConstraint<constraint::JointVelocityLimitConstraint>("velocity_limits");
        auto acceleration = controller.addConstraint<constraint::JointAccelerationLimitConstraint>("acceleration_limits");
        position->setMaximumAcceleration(kCapacity);
        velocity->setMaximumAcceleration(kCapacity);
        acceleration->setLimits(Eigen::VectorXd::Constant(n, -kCapacity), Eigen::VectorXd::Constant(n, kCapacity));
        // A posture beyond every upper limit, with stiff gains: the task pushes
        // each joint outward as hard as it can.
        posture = controller.addTask<task::JointAccelerationTask>("posture");
        posture->pid()->setProportionalGain(400.0);
        posture->pid()->setDerivativeGain(5.0);
        posture->setDesired(robot->getJointPosMax().array() + 1.0, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
        robot->setRobotState(0.5 * (robot->getJointPosMin() + robot->getJointPosMax()), Eigen::VectorXd::Zero(n));
        controller.activateTasksAndConstraints();
    }
};

/// A random state inside the position and velocity limits from which
/// braking at the capacity stops inside the position limits.
void randomViableState(const robot::RobotModel& robot, std::mt19937& rng, Eigen::VectorXd& q, Eigen::VectorXd& qdot)
{
    const Eigen::VectorXd& q_min = robot.getJointPosMin();
    const Eigen::VectorXd& q_max = robot.getJointPosMax();
    const Eigen::VectorXd& v_max = robot.getJointVelMax();
    std::uniform_real_distribution<double> u(0.0, 1.0);
    q.resize(q_min.size());
    qdot.resize(q_min.size());
    for (Eigen::Index i = 0; i < q.size(); ++i) {
        do {
            q[i] = q_min[i] + (q_max[i] - q_min[i]) * u(rng);
            qdot[i] = v_max[i] * (2.0 * u(rng) - 1.0);
        } while (qdot[i] * qdot[i] > 2.0 * kCapacity * (qdot[i] > 0 ? q_max[i] - q[i] : q[i] - q_min[i]));
    }
}
} // namespace

TEST(JointLimits, BoundsKeepEveryJointAbleToStopInsideItsLimits)
{
    Limited setup;
    auto& robot = *setup.robot;
    const Eigen::VectorXd& q_min = robot.getJointPosMin();
    const Eigen::VectorXd& q_max = robot.getJointPosMax();
    const Eigen::VectorXd& v_max = robot.getJointVelMax();
    std::mt19937 rng(5);
    int near_limit = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        Eigen::VectorXd q, qdot;
        randomViableState(robot, rng, q, qdot);
        if (trial % 2 == 0) { // half of them close to a limit, about to need the bound
            const int i = trial % q.size();
            qdot[i] = std::abs(qdot[i]);
            q[i] = q_max[i] - 0.5 * qdot[i] * qdot[i] / kCapacity - 1e-4;
            ++near_limit;
        }
        robot.setRobotState(q, qdot);
        setup.position->update(0.0, kPeriod);
        setup.velocity->update(0.0, kPeriod);
        const Eigen::VectorXd lb =
            setup.position->getLowerBound().cwiseMax(setup.velocity->getLowerBound()).cwiseMax(-kCapacity);
        const Eigen::VectorXd ub =
            setup.position->getUpperBound().cwiseMin(setup.velocity->getUpperBound()).cwiseMin(kCapacity);
        for (Eigen::Index i = 0; i < q.size(); ++i) {
            ASSERT_LE(lb[i], ub[i]) << "joint " << i << " at q = " << q[i] << ", qdot = " << qdot[i];
            for (const double ddq : {lb[i], ub[i], 0.5 * (lb[i] + ub[i])}) {
                const double qdot_next = qdot[i] + kPeriod * ddq;
                const double q_next = q[i] + kPeriod * qdot_next;
                EXPECT_LE(std::abs(qdot_next), v_max[i] + 1e-9);
                const double stop = stoppingPosition(q_next, qdot_next, kCapacity, kPeriod);
                EXPECT_LE(stop, q_max[i] + 1e-9) << "joint " << i;
                EXPECT_GE(stop, q_min[i] - 1e-9) << "joint " << i;
            }
        }
    }
    EXPECT_EQ(near_limit, 1000);
}

TEST(JointLimits, BoundsAreTheCapacityFarFromTheLimits)
{
    Limited setup;
    auto& robot = *setup.robot;
    const int n = robot.getNrOfDegreesOfFreedom();
    robot.setRobotState(0.5 * (robot.getJointPosMin() + robot.getJointPosMax()), Eigen::VectorXd::Zero(n));
    setup.position->update(0.0, kPeriod);
    EXPECT_TRUE((setup.position->getUpperBound().array() > kCapacity).all());
    EXPECT_TRUE((setup.position->getLowerBound().array() < -kCapacity).all());
    // At rest on the upper limit nothing may push further out.
    robot.setRobotState(robot.getJointPosMax(), Eigen::VectorXd::Zero(n));
    setup.position->update(0.0, kPeriod);
    EXPECT_LT(setup.position->getUpperBound().cwiseAbs().maxCoeff(), 1e-9);
}

class JointLimitsFeasibility : public ::testing::TestWithParam<optim::QPSolverImplType> {};

TEST_P(JointLimitsFeasibility, QPStaysFeasibleInsideAndAtTheLimitsMovingOutwardAtFullSpeed)
{
    Limited setup(GetParam());
    auto& robot = *setup.robot;
    const int n = robot.getNrOfDegreesOfFreedom();
    std::mt19937 rng(6);
    for (int trial = 0; trial < 300; ++trial) {
        Eigen::VectorXd q = test::randomWithin(robot.getJointPosMin(), robot.getJointPosMax(), rng);
        Eigen::VectorXd qdot = robot.getJointVelMax().cwiseProduct(test::randomVector(n, rng));
        if (trial % 3 == 1) { // on the upper limits, leaving them at full speed: no braking can save it
            q = robot.getJointPosMax();
            qdot = robot.getJointVelMax();
        } else if (trial % 3 == 2) {
            q = robot.getJointPosMin();
            qdot = -robot.getJointVelMax();
        }
        robot.setRobotState(q, qdot);
        ASSERT_TRUE(setup.controller.update(trial * kPeriod, kPeriod))
            << "trial " << trial << ": " << optim::toString(setup.controller.getReturnCode());
        const Eigen::VectorXd& ddq = setup.controller.getJointAccelerationCommand();
        EXPECT_LE(ddq.cwiseAbs().maxCoeff(), kCapacity + 1e-6);
        if (trial % 3 == 1) { // every joint brakes as hard as it can
            EXPECT_LT((ddq.array() + kCapacity).abs().maxCoeff(), 1e-5);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Backends, JointLimitsFeasibility,
                         test::everyBackend(),
                         [](const auto& info) { return std::string(optim::toString(info.param)); });

TEST(JointLimits, AJointDrivenAgainstItsLimitsNeverCrossesThem)
{
    // The acceleration command integrated exactly as a 1 kHz torque loop with
    // a perfect inverse dynamics would (semi-implicit Euler), from random
    // viable starts, with the posture task pulling beyond every limit.
    Limited setup(optim::QPSolverImplType::eiquadprog);
    auto& robot = *setup.robot;
    const int n = robot.getNrOfDegreesOfFreedom();
    std::mt19937 rng(7);
    double closest = 1e9;
    for (int run = 0; run < 4; ++run) {
        Eigen::VectorXd q, qdot;
        randomViableState(robot, rng, q, qdot);
        const Eigen::VectorXd beyond = Eigen::VectorXd::Constant(n, run % 2 ? 1.0 : -1.0);
        const Eigen::VectorXd target = (run % 2 ? robot.getJointPosMax() : robot.getJointPosMin()) + beyond;
        setup.posture->setDesired(target, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
        for (int k = 0; k < 2000; ++k) {
            robot.setRobotState(q, qdot);
            ASSERT_TRUE(setup.controller.update(k * kPeriod, kPeriod));
            qdot += kPeriod * setup.controller.getJointAccelerationCommand();
            q += kPeriod * qdot;
            ASSERT_TRUE((q.array() <= robot.getJointPosMax().array() + 1e-9).all()) << "run " << run << " cycle " << k;
            ASSERT_TRUE((q.array() >= robot.getJointPosMin().array() - 1e-9).all()) << "run " << run << " cycle " << k;
            ASSERT_TRUE((qdot.cwiseAbs().array() <= robot.getJointVelMax().array() + 1e-9).all());
            closest = std::min({closest, (robot.getJointPosMax() - q).minCoeff(), (q - robot.getJointPosMin()).minCoeff()});
        }
    }
    // The joints did reach their limits: the bounds, not the task, held them.
    EXPECT_LT(closest, 1e-3);
}
