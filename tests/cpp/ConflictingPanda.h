#pragma once

// Two conflicting tasks on the Panda, for the priority tests.
#include "TestRobots.h"

#include <orca/orca.h>

namespace orca::test {

/// The task's W^1/2 (E x + f) at the full vector x.
inline Eigen::VectorXd residual(const task::GenericTask& task, const Eigen::VectorXd& x)
{
    Eigen::VectorXd value(task.getVariableSize());
    int offset = 0;
    for (const auto& segment : task.getSegments()) {
        value.segment(offset, segment.size) = x.segment(segment.start, segment.size);
        offset += segment.size;
    }
    const auto& norm = task.getEuclidianNorm();
    return norm.getNormWeights().cwiseSqrt().asDiagonal() * (norm.E() * value + norm.f());
}

/// The Panda at rest, its hand asked to move 10 cm in x (position only) and
/// its posture to bend every joint by 0.5 rad: they conflict.
struct ConflictingPanda {
    std::shared_ptr<robot::RobotModel> robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    optim::Controller controller;
    std::shared_ptr<task::CartesianTask> hand;
    std::shared_ptr<task::JointAccelerationTask> posture;

    ConflictingPanda(optim::ResolutionStrategy strategy, optim::QPSolverImplType solver, bool with_hand = true,
                     bool with_posture = true)
        : controller("c", robot, strategy, solver)
    {
        const Eigen::VectorXd q0 = 0.5 * (robot->getJointPosMin() + robot->getJointPosMax());
        robot->setRobotState(q0, Eigen::VectorXd::Zero(n));
        if (with_hand) {
            auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
            servo->setControlFrame("panda_hand");
            servo->pid()->setProportionalGain(100.0);
            Eigen::Matrix4d target = robot->getTransform("panda_hand");
            target(0, 3) += 0.1;
            servo->setDesiredPose(target);
            hand = controller.addTask<task::CartesianTask>("hand");
            hand->setServoController(servo);
            hand->setSelection((math::Vector6d() << 1, 1, 1, 0, 0, 0).finished());
            hand->setPriorityLevel(0);
        }
        if (with_posture) {
            posture = controller.addTask<task::JointAccelerationTask>("posture");
            posture->pid()->setProportionalGain(50.0);
            posture->setDesired(q0.array() + 0.5, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
            posture->setPriorityLevel(1);
        }
        controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque_limits");
        controller.activateTasksAndConstraints();
    }
};

} // namespace orca::test
