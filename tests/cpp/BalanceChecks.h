#pragma once

// What every solution of the Talos balance controller must satisfy, whatever
// its tasks and priorities, and a state to check it at.
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace orca::test {

/// Talos, floating, its base 1 m up, every joint at 0 and moving at 0.1 rad/s.
inline std::shared_ptr<robot::RobotModel> movingTalos()
{
    auto robot = loadRobot(kTalosUrdf, robot::BaseType::Floating);
    const int n = robot->getNrOfDegreesOfFreedom();
    Eigen::Matrix4d base = Eigen::Matrix4d::Identity();
    base(2, 3) = 1.0;
    robot->setRobotState(base, Eigen::VectorXd::Zero(n), math::Vector6d::Zero(), 0.1 * Eigen::VectorXd::Ones(n),
                         Eigen::Vector3d(0, 0, -9.81));
    return robot;
}

/// M dnu + C + G = S tau + sum J' w, tau_fb = 0, both feet held still, the
/// minimum normal force (10 N) and friction (0.6) at the controller's last
/// solution. Returns dnu.
inline Eigen::VectorXd expectBalanceConsistent(const optim::Controller& controller, robot::RobotModel& robot)
{
    const auto& mapping = controller.getControlVariableMapping();
    const Eigen::VectorXd& x = controller.getSolution();
    const int nv = robot.getGeneralizedVelocitySize();
    const Eigen::VectorXd dnu = x.segment(mapping.getIndex(optim::ControlVariable::GeneralisedAcceleration), nv);
    const Eigen::VectorXd tau = x.segment(mapping.getIndex(optim::ControlVariable::GeneralisedTorque), nv);
    Eigen::VectorXd rhs = tau;
    for (const std::string foot : {"left_sole_link", "right_sole_link"}) {
        auto contact = std::dynamic_pointer_cast<constraint::Contact>(controller.getConstraint(foot));
        const Eigen::MatrixXd J = robot.getFrameFreeFloatingJacobian(foot);
        rhs += J.transpose() * contact->getWrench();
        EXPECT_LT((J * dnu + robot.getFrameBiasAcc(foot)).norm(), 1e-6) << foot;
        const auto& w = contact->getWrench();
        EXPECT_GE(w[2], 10.0 - 1e-6) << foot;
        EXPECT_LE(std::hypot(w[0], w[1]), 0.6 * w[2] + 1e-6) << foot;
    }
    const Eigen::VectorXd lhs = robot.getMassMatrix() * dnu + robot.getGeneralizedBiasForces();
    EXPECT_LT((lhs - rhs).norm(), 1e-6 * (1.0 + lhs.norm()));
    EXPECT_LT(tau.head(6).norm(), 1e-9);
    return dnu;
}

} // namespace orca::test
