// After the first cycle with a given set of tasks and constraints, orca's own
// part of Controller::update makes no heap allocation. Counted with a
// malloc/calloc/realloc hook (Eigen and Pinocchio allocate through them), in a
// test binary of its own so that the hook sees nothing else.
#include "HeapAllocationCounter.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

using namespace orca;

// eiquadprog's fast variant allocates nothing once sized, so with it the
// count is orca's own. (ProxSuite's update and qpOASES' hot start allocate
// inside the libraries: see the benchmark.)
TEST(Allocations, NonePerCycleAfterTheFirst)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    std::mt19937 rng(5);
    test::setRandomState(*robot, rng);
    optim::Controller controller("c", robot, optim::ResolutionStrategy::OneLevelWeighted,
                                 optim::QPSolverImplType::eiquadprog);
    auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
    servo->setControlFrame("arm_left_7_link");
    servo->pid()->setProportionalGain(50.0);
    servo->pid()->setDerivativeGain(10.0);
    controller.addTask<task::CartesianTask>("hand")->setServoController(servo);
    auto posture = controller.addTask<task::JointAccelerationTask>("posture");
    posture->pid()->setProportionalGain(10.0);
    posture->setRampDuration(0.01); // ramping must not allocate either
    controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
    controller.activateTasksAndConstraints();

    const int n = robot->getNrOfDegreesOfFreedom();
    const Eigen::VectorXd q0 = robot->getJointPos();
    Eigen::VectorXd q = q0, qd = Eigen::VectorXd::Zero(n);
    Eigen::Matrix4d base = Eigen::Matrix4d::Identity();
    math::Vector6d base_velocity = math::Vector6d::Zero();
    const Eigen::Vector3d gravity(0, 0, -9.81);
    ASSERT_TRUE(controller.update(0.0, 0.001));

    long allocations = 0;
    int successes = 0;
    for (int k = 1; k <= 200; ++k) {
        // The state moves, so every cycle recomputes the model.
        q = q0 + 0.05 * std::sin(0.01 * k) * Eigen::VectorXd::Ones(n);
        qd.setConstant(0.5 * std::cos(0.01 * k));
        base(2, 3) = 0.01 * k;
        const long before = test::heap_allocations.load();
        robot->setRobotState(base, q, base_velocity, qd, gravity);
        successes += controller.update(k * 0.001, 0.001) ? 1 : 0;
        allocations += test::heap_allocations.load() - before;
    }
    EXPECT_EQ(successes, 200);
    EXPECT_EQ(allocations, 0) << "heap allocations in 200 cycles";
}
