#pragma once

// The talos_balance controller of examples/talos_balance.yaml (two surface
// contacts with friction and centre-of-pressure limits, CoM, torso
// orientation, angular momentum, posture, torque, position and velocity
// limits) on a state that moves: the CoM sways sideways between the feet and
// the state follows the controller's own accelerations (integrated on the
// configuration manifold by Pinocchio), so the feet stay where the contacts
// hold them and the active set changes as in a real loop.
#include <orca/orca.h>

#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

namespace orca::bench {

class TalosBalanceBench {
public:
    /// With another strategy than OneLevelWeighted, three priority levels:
    /// the CoM, then the torso, then the momentum, the posture and the
    /// contact forces (Generalized: priorities 1 between them, from the levels).
    explicit TalosBalanceBench(const std::string& yaml_path, optim::QPSolverImplType solver,
                               optim::ResolutionStrategy strategy = optim::ResolutionStrategy::OneLevelWeighted)
    {
        // The scenario's controller, on the backend asked for.
        std::ifstream file(yaml_path);
        if (!file)
            throw Error("cannot open " + yaml_path);
        std::stringstream text;
        text << file.rdbuf();
        // Its controller only: the scenario part is the simulation's (read in Python).
        std::string yaml = text.str();
        yaml = yaml.substr(0, yaml.find("\nscenario:"));
        yaml = std::regex_replace(yaml, std::regex("qp_solver: *\\w+"),
                                  std::string("qp_solver: ") + optim::toString(solver) +
                                      "\n  resolution_strategy: " + optim::toString(strategy));
        auto configuration = common::ControllerConfiguration::fromString(yaml);
        robot = configuration.robot;
        controller = configuration.controller;

        pinocchio::urdf::buildModel(robot::resolvePackageUri(robot->getUrdfUrl()), pinocchio::JointModelFreeFlyer(),
                                    model_);
        q_ = pinocchio::neutral(model_);
        q_[2] = kBaseHeight;
        home_posture = configuration.home_posture;
        q_.tail(robot->getNrOfDegreesOfFreedom()) = home_posture;
        v_.setZero(model_.nv);
        setState();
        com_start_ = robot->getCenterOfMassPosition();
        com_ = std::dynamic_pointer_cast<task::CoMTask>(controller->getTask("com"));
        if (strategy != optim::ResolutionStrategy::OneLevelWeighted) {
            controller->getTask("torso")->setPriorityLevel(1);
            for (const char* name : {"momentum", "posture", "contact_forces"})
                controller->getTask(name)->setPriorityLevel(2);
        }
        controller->activateTasksAndConstraints();
    }

    /// The CoM reference at time t: +-4 cm sideways at 0.25 Hz.
    void setReference(double t)
    {
        constexpr double amplitude = 0.04, omega = 2.0 * 3.14159265358979323846 * 0.25;
        const Eigen::Vector3d lateral = Eigen::Vector3d::UnitY();
        com_->setDesired(com_start_ + amplitude * std::sin(omega * t) * lateral,
                         amplitude * omega * std::cos(omega * t) * lateral,
                         -amplitude * omega * omega * std::sin(omega * t) * lateral);
    }

    /// The measured state into the robot model.
    void setState()
    {
        const int n = robot->getNrOfDegreesOfFreedom();
        Eigen::Matrix4d world_H_base = Eigen::Matrix4d::Identity();
        const Eigen::Matrix3d R = Eigen::Quaterniond(q_[6], q_[3], q_[4], q_[5]).toRotationMatrix();
        world_H_base.topLeftCorner<3, 3>() = R;
        world_H_base.topRightCorner<3, 1>() = q_.head<3>();
        math::Vector6d base_velocity;
        base_velocity << R * v_.head<3>(), R * v_.segment<3>(3);
        joint_pos_ = q_.tail(n); // (named vectors: a block would be copied into a temporary)
        joint_vel_ = v_.tail(n);
        robot->setRobotState(world_H_base, joint_pos_, base_velocity, joint_vel_, Eigen::Vector3d(0, 0, -9.81));
    }

    /// Follows the accelerations of the last solution for dt.
    void integrate(double dt)
    {
        v_ += dt * controller->getSolution().head(model_.nv);
        q_ = pinocchio::integrate(model_, q_, dt * v_);
    }

    std::shared_ptr<robot::RobotModel> robot;
    std::shared_ptr<optim::Controller> controller;
    Eigen::VectorXd home_posture;
    static constexpr double kBaseHeight = 1.0223; // the soles on the floor, as in the scenario

private:
    pinocchio::Model model_;
    Eigen::VectorXd q_, v_, joint_pos_, joint_vel_;
    Eigen::Vector3d com_start_;
    std::shared_ptr<task::CoMTask> com_;
};

} // namespace orca::bench
