#pragma once

// The Panda reaching scenario shared by the example and the benchmark: a
// controller (Cartesian reach, posture, torque, position, velocity and
// acceleration limits) on
// a Panda from example-robot-data, and a simulation of the same robot that
// integrates Pinocchio's forward dynamics (semi-implicit Euler), its finger
// joints coupled as the description's <mimic> says.
#include <orca/orca.h>

#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <Eigen/Cholesky>
#include <pinocchio/parsers/urdf.hpp>

#include <memory>
#include <optional>
#include <string>

namespace orca::examples {

class PandaReachScenario {
public:
    static constexpr const char* kUrdf = "package://example-robot-data/robots/panda_description/urdf/panda.urdf";
    static constexpr const char* kHand = "panda_hand";

    /// `urdf`: the Panda's description (the benchmark also gives one whose
    /// two fingers are independent joints, as TSID reads the Panda).
    explicit PandaReachScenario(optim::QPSolverImplType solver = optim::QPSolverImplType::eiquadprog,
                                const std::string& urdf = kUrdf)
        : robot(std::make_shared<robot::RobotModel>("panda"))
    {
        robot->loadModelFromFile(urdf);
        const int ndof = robot->getNrOfDegreesOfFreedom();
        pinocchio::urdf::buildModel(robot::resolvePackageUri(urdf), sim_model_, false, /*mimic=*/true);
        sim_data_.emplace(sim_model_); // built in place: a copied fresh Data reads uninitialised members
        q.setConstant(ndof, 0.02); // the fingers (one joint or two) 2 cm open
        q.head<7>() << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
        v.setZero(ndof);
        robot->setRobotState(q, v);
        start_pose = robot->getTransform(kHand);

        controller = std::make_unique<optim::Controller>("controller", robot, optim::ResolutionStrategy::OneLevelWeighted,
                                                         solver);
        servo = std::make_shared<common::CartesianAccelerationPID>("hand_servo");
        servo->setControlFrame(kHand);
        servo->pid()->setProportionalGain(100.0);
        servo->pid()->setDerivativeGain(20.0);
        servo->setDesiredPose(start_pose);
        controller->addTask<task::CartesianTask>("reach")->setServoController(servo);

        // Posture in the arm's null space (a small weight, so it yields to the reach).
        auto posture = controller->addTask<task::JointAccelerationTask>("posture");
        posture->setWeight(1e-4);
        posture->pid()->setProportionalGain(25.0);
        posture->pid()->setDerivativeGain(10.0);
        posture->setDesired(q, Eigen::VectorXd::Zero(ndof), Eigen::VectorXd::Zero(ndof));

        controller->addConstraint<constraint::JointTorqueLimitConstraint>("torque_limits");
        controller->addConstraint<constraint::JointAccelerationLimitConstraint>("acceleration_limits")
            ->setLimits(Eigen::VectorXd::Constant(ndof, -20.0), Eigen::VectorXd::Constant(ndof, 20.0));
        controller->addConstraint<constraint::JointPositionLimitConstraint>("position_limits")
            ->setMaximumAcceleration(20.0);
        controller->addConstraint<constraint::JointVelocityLimitConstraint>("velocity_limits")
            ->setMaximumAcceleration(20.0);
        controller->activateTasksAndConstraints();
    }

    /// Applies tau to the simulated robot for dt.
    void simulate(const Eigen::VectorXd& tau, double dt)
    {
        // M ddq = tau - (C + G), with M from the CRBA (Pinocchio's ABA does not
        // take mimic joints). Through Eigen::Ref, the argument types Pinocchio's
        // library instantiates: any other type compiles each algorithm here.
        using ConstRef = Eigen::Ref<const Eigen::VectorXd>;
        pinocchio::crba(sim_model_, *sim_data_, ConstRef(q), pinocchio::Convention::WORLD);
        sim_data_->M.triangularView<Eigen::StrictlyLower>() = sim_data_->M.transpose();
        const Eigen::VectorXd& bias = pinocchio::nonLinearEffects(sim_model_, *sim_data_, ConstRef(q), ConstRef(v));
        const Eigen::VectorXd ddq = sim_data_->M.ldlt().solve(tau - bias);
        v += dt * ddq;
        q += dt * v;
    }

    std::shared_ptr<robot::RobotModel> robot;
    std::unique_ptr<optim::Controller> controller;
    std::shared_ptr<common::CartesianAccelerationPID> servo;
    Eigen::Matrix4d start_pose;
    Eigen::VectorXd q, v; ///< the simulated state

private:
    pinocchio::Model sim_model_;
    std::optional<pinocchio::Data> sim_data_;
};

} // namespace orca::examples
