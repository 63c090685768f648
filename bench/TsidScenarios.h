#pragma once

// The two benchmark scenarios written with TSID (task-space inverse dynamics
// on Pinocchio), with the same tasks, gains, weights and limits as orca's,
// solved by TSID's eiquadprog-fast backend: the peer measured side by side.
// Built only with -DORCA_BENCH_TSID=ON (make bench TSID=1).
#include "PandaReachScenario.h"

#include <orca/orca.h>

#include <pinocchio/algorithm/joint-configuration.hpp>

#include <tsid/contacts/contact-6d.hpp>
#include <tsid/formulations/inverse-dynamics-formulation-acc-force.hpp>
#include <tsid/math/utils.hpp>
#include <tsid/robots/robot-wrapper.hpp>
#include <tsid/solvers/solver-HQP-base.hpp>
#include <tsid/solvers/solver-HQP-factory.hxx>
#include <tsid/tasks/task-actuation-bounds.hpp>
#include <tsid/tasks/task-angular-momentum-equality.hpp>
#include <tsid/tasks/task-com-equality.hpp>
#include <tsid/tasks/task-joint-posVelAcc-bounds.hpp>
#include <tsid/tasks/task-joint-posture.hpp>
#include <tsid/tasks/task-se3-equality.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace orca::bench {

inline std::vector<std::string> packageDirs()
{
    // package://example-robot-data/... resolves below the robots' share directory.
    const std::string panda = robot::resolvePackageUri(examples::PandaReachScenario::kUrdf);
    return {panda.substr(0, panda.find("/example-robot-data/")) };
}

/// What both TSID scenarios share: the formulation, the solver, and a cycle
/// that returns the torques.
class TsidScenario {
public:
    int variables() const { return formulation_->nVar(); }
    int equalities() const { return formulation_->nEq(); }
    int inequalities() const { return formulation_->nIn(); }

protected:
    void makeFormulation()
    {
        formulation_ = std::make_unique<tsid::InverseDynamicsFormulationAccForce>("tsid", *robot_, false);
    }
    void makeSolver()
    {
        solver_.reset(tsid::solvers::SolverHQPFactory::createNewSolver(tsid::solvers::SOLVER_HQP_EIQUADPROG_FAST,
                                                                       "eiquadprog-fast"));
        solver_->resize(formulation_->nVar(), formulation_->nEq(), formulation_->nIn());
    }
    /// State in (q, v), torque out; false when the solver fails.
    bool solve(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v)
    {
        const auto& data = formulation_->computeProblemData(t, q, v);
        const auto& solution = solver_->solve(data);
        if (solution.status != tsid::solvers::HQP_STATUS_OPTIMAL)
            return false;
        tau_ = formulation_->getActuatorForces(solution);
        dv_ = formulation_->getAccelerations(solution);
        return true;
    }

    std::unique_ptr<tsid::robots::RobotWrapper> robot_;
    std::unique_ptr<tsid::InverseDynamicsFormulationAccForce> formulation_;
    std::unique_ptr<tsid::solvers::SolverHQPBase> solver_;
    Eigen::VectorXd tau_, dv_;
};

/// The Panda: hand SE3 task (kp 100, kd 20, weight 1), posture (kp 25, kd 10,
/// weight 1e-4), torque limits, and position, velocity and acceleration
/// limits (acceleration 20), the target moving on the same circle, the
/// torques simulated by the same forward dynamics.
class TsidPandaReach : public TsidScenario {
public:
    /// `urdf`: a Panda whose fingers are two joints (TSID ignores <mimic>).
    explicit TsidPandaReach(const std::string& urdf)
        : simulation_(optim::QPSolverImplType::eiquadprog, urdf)
    {
        robot_ = std::make_unique<tsid::robots::RobotWrapper>(robot::resolvePackageUri(urdf), packageDirs(), false);
        makeFormulation();
        const auto& model = robot_->model();
        const int n = model.nv;
        hand_ = std::make_unique<tsid::tasks::TaskSE3Equality>("hand", *robot_, examples::PandaReachScenario::kHand);
        hand_->Kp(100.0 * Eigen::VectorXd::Ones(6));
        hand_->Kd(20.0 * Eigen::VectorXd::Ones(6));
        hand_->useLocalFrame(false); // the errors in world axes, as orca's servo
        formulation_->addMotionTask(*hand_, 1.0, 1);
        posture_ = std::make_unique<tsid::tasks::TaskJointPosture>("posture", *robot_);
        posture_->Kp(25.0 * Eigen::VectorXd::Ones(n));
        posture_->Kd(10.0 * Eigen::VectorXd::Ones(n));
        tsid::trajectories::TrajectorySample posture_reference(n);
        posture_reference.setValue(simulation_.q);
        posture_->setReference(posture_reference);
        formulation_->addMotionTask(*posture_, 1e-4, 1);
        torque_ = std::make_unique<tsid::tasks::TaskActuationBounds>("torque_limits", *robot_);
        torque_->setBounds(-model.effortLimit, model.effortLimit);
        formulation_->addActuationTask(*torque_, 1.0, 0);
        limits_ = std::make_unique<tsid::tasks::TaskJointPosVelAccBounds>("joint_limits", *robot_, 0.001, false);
        limits_->setPositionBounds(model.lowerPositionLimit, model.upperPositionLimit);
        limits_->setVelocityBounds(model.velocityLimit);
        limits_->setAccelerationBounds(Eigen::VectorXd::Constant(n, 20.0));
        formulation_->addMotionTask(*limits_, 1.0, 0);
        reference_.resize(12, 6);
        makeSolver();
    }

    void setReference(double t)
    {
        Eigen::Matrix4d target = simulation_.start_pose;
        target.topRightCorner<3, 1>() += 0.1 * Eigen::Vector3d(std::cos(t) - 1.0, std::sin(t), 0.0);
        tsid::math::SE3ToVector(pinocchio::SE3(target), reference_.pos);
        hand_->setReference(reference_);
    }
    bool cycle(double t) { return solve(t, simulation_.q, simulation_.v); }
    void advance(double dt) { simulation_.simulate(tau_, dt); }

private:
    examples::PandaReachScenario simulation_; // (its orca controller is unused here)
    std::unique_ptr<tsid::tasks::TaskSE3Equality> hand_;
    std::unique_ptr<tsid::tasks::TaskJointPosture> posture_;
    std::unique_ptr<tsid::tasks::TaskActuationBounds> torque_;
    std::unique_ptr<tsid::tasks::TaskJointPosVelAccBounds> limits_;
    tsid::trajectories::TrajectorySample reference_;
};

/// Talos as in examples/talos_balance.yaml: two 6-D contacts (friction 0.8,
/// the sole's corners, normal force 5 to 2000 N, force regularisation 1e-7),
/// CoM (kp 50, kd 14, weight 1), torso orientation (kp 30, kd 11, weight 0.1),
/// angular momentum (kp 5, weight 1e-3), posture (kp 20, kd 9, weight 1e-2),
/// torque, position and velocity limits; the same CoM sway, the state
/// following the solution's accelerations.
class TsidTalosBalance : public TsidScenario {
public:
    TsidTalosBalance(const Eigen::VectorXd& home_posture, double base_height)
    {
        const std::string urdf =
            robot::resolvePackageUri("package://example-robot-data/robots/talos_data/robots/talos_reduced_box.urdf");
        robot_ = std::make_unique<tsid::robots::RobotWrapper>(urdf, packageDirs(), pinocchio::JointModelFreeFlyer(),
                                                              false);
        makeFormulation();
        const auto& model = robot_->model();
        const int na = robot_->na();
        q_ = pinocchio::neutral(model);
        q_[2] = base_height;
        q_.tail(na) = home_posture;
        v_.setZero(model.nv);

        Eigen::Matrix<double, 3, 4> corners;
        corners << 0.09, 0.09, -0.09, -0.09, 0.05, -0.05, 0.05, -0.05, 0.0, 0.0, 0.0, 0.0;
        for (const std::string foot : {"left_sole_link", "right_sole_link"}) {
            auto contact = std::make_unique<tsid::contacts::Contact6d>(foot, *robot_, foot, corners,
                                                                      Eigen::Vector3d::UnitZ(), 0.8, 5.0, 2000.0);
            contact->Kp(Eigen::VectorXd::Zero(6));
            contact->Kd(Eigen::VectorXd::Zero(6));
            formulation_->computeProblemData(0.0, q_, v_);
            contact->setReference(robot_->framePosition(formulation_->data(), model.getFrameId(foot)));
            formulation_->addRigidContact(*contact, 1e-7);
            contacts_.push_back(std::move(contact));
        }
        formulation_->computeProblemData(0.0, q_, v_);
        com_start_ = robot_->com(formulation_->data());
        com_ = std::make_unique<tsid::tasks::TaskComEquality>("com", *robot_);
        com_->Kp(50.0 * Eigen::VectorXd::Ones(3));
        com_->Kd(14.0 * Eigen::VectorXd::Ones(3));
        formulation_->addMotionTask(*com_, 1.0, 1);
        torso_ = std::make_unique<tsid::tasks::TaskSE3Equality>("torso", *robot_, "torso_2_link");
        torso_->Kp(30.0 * Eigen::VectorXd::Ones(6));
        torso_->Kd(11.0 * Eigen::VectorXd::Ones(6));
        torso_->setMask((Eigen::VectorXd(6) << 0, 0, 0, 1, 1, 1).finished());
        torso_->setReference(robot_->framePosition(formulation_->data(), model.getFrameId("torso_2_link")));
        formulation_->addMotionTask(*torso_, 0.1, 1);
        momentum_ = std::make_unique<tsid::tasks::TaskAMEquality>("momentum", *robot_);
        momentum_->Kp(5.0 * Eigen::VectorXd::Ones(3));
        momentum_->Kd(Eigen::VectorXd::Zero(3));
        formulation_->addMotionTask(*momentum_, 1e-3, 1);
        posture_ = std::make_unique<tsid::tasks::TaskJointPosture>("posture", *robot_);
        posture_->Kp(20.0 * Eigen::VectorXd::Ones(na));
        posture_->Kd(9.0 * Eigen::VectorXd::Ones(na));
        tsid::trajectories::TrajectorySample posture_reference(na);
        posture_reference.setValue(home_posture);
        posture_->setReference(posture_reference);
        formulation_->addMotionTask(*posture_, 1e-2, 1);
        torque_ = std::make_unique<tsid::tasks::TaskActuationBounds>("torque_limits", *robot_);
        torque_->setBounds(-model.effortLimit.tail(na), model.effortLimit.tail(na));
        formulation_->addActuationTask(*torque_, 1.0, 0);
        limits_ = std::make_unique<tsid::tasks::TaskJointPosVelAccBounds>("joint_limits", *robot_, 0.001, false);
        limits_->setPositionBounds(model.lowerPositionLimit.tail(na), model.upperPositionLimit.tail(na));
        limits_->setVelocityBounds(model.velocityLimit.tail(na));
        limits_->setAccelerationBounds(Eigen::VectorXd::Constant(na, 20.0));
        formulation_->addMotionTask(*limits_, 1.0, 0);
        com_reference_.resize(3);
        makeSolver();
    }

    void setReference(double t)
    {
        constexpr double amplitude = 0.04, omega = 2.0 * 3.14159265358979323846 * 0.25;
        const Eigen::Vector3d lateral = Eigen::Vector3d::UnitY();
        com_reference_.setValue(com_start_ + amplitude * std::sin(omega * t) * lateral);
        com_reference_.setDerivative(amplitude * omega * std::cos(omega * t) * lateral);
        com_reference_.setSecondDerivative(-amplitude * omega * omega * std::sin(omega * t) * lateral);
        com_->setReference(com_reference_);
    }
    bool cycle(double t) { return solve(t, q_, v_); }
    void advance(double dt)
    {
        v_ += dt * dv_;
        q_ = pinocchio::integrate(robot_->model(), q_, dt * v_);
    }

private:
    Eigen::VectorXd q_, v_;
    Eigen::Vector3d com_start_;
    std::vector<std::unique_ptr<tsid::contacts::Contact6d>> contacts_;
    std::unique_ptr<tsid::tasks::TaskComEquality> com_;
    std::unique_ptr<tsid::tasks::TaskSE3Equality> torso_;
    std::unique_ptr<tsid::tasks::TaskAMEquality> momentum_;
    std::unique_ptr<tsid::tasks::TaskJointPosture> posture_;
    std::unique_ptr<tsid::tasks::TaskActuationBounds> torque_;
    std::unique_ptr<tsid::tasks::TaskJointPosVelAccBounds> limits_;
    tsid::trajectories::TrajectorySample com_reference_;
};

} // namespace orca::bench
