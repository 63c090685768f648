// A Panda arm reaching a Cartesian target under ORCA's torque control.
//
// The robot is simulated by integrating Pinocchio's forward dynamics (ABA)
// at 1 kHz; each cycle the controller gets the measured state and returns
// the joint torques, which the simulation applies as they are.
//
//   panda_reach [--duration S] [--max-final-error M]
//
// prints the end-effector error over time; with --max-final-error it exits
// with status 1 when the final position error exceeds M metres.
#include <orca/orca.h>

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace orca;

int main(int argc, char** argv)
{
    double duration = 3.0;
    double max_final_error = -1.0;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string arg = argv[i];
        if (arg == "--duration")
            duration = std::atof(argv[i + 1]);
        else if (arg == "--max-final-error")
            max_final_error = std::atof(argv[i + 1]);
        else {
            std::fprintf(stderr, "unknown option %s\nusage: %s [--duration S] [--max-final-error M]\n", argv[i], argv[0]);
            return 2;
        }
    }

    const std::string urdf = "package://example-robot-data/robots/panda_description/urdf/panda.urdf";
    const std::string hand = "panda_hand";
    const double dt = 0.001;

    // The controller's model of the robot.
    auto robot = std::make_shared<robot::RobotModel>("panda");
    robot->loadModelFromFile(urdf);
    const int ndof = robot->getNrOfDegreesOfFreedom();

    // The simulated robot, integrated with Pinocchio's forward dynamics.
    pinocchio::Model sim_model;
    pinocchio::urdf::buildModel(robot::resolvePackageUri(urdf), sim_model);
    pinocchio::Data sim_data(sim_model);
    Eigen::VectorXd q(ndof), v = Eigen::VectorXd::Zero(ndof);
    q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02, 0.02;
    robot->setRobotState(q, v);

    optim::Controller controller("controller", robot, optim::ResolutionStrategy::OneLevelWeighted,
                                 optim::QPSolverImplType::proxqp);

    auto servo = std::make_shared<common::CartesianAccelerationPID>("hand_servo");
    servo->setControlFrame(hand);
    servo->pid()->setProportionalGain(100.0);
    servo->pid()->setDerivativeGain(20.0);
    Eigen::Matrix4d target = robot->getTransform(hand);
    target.topRightCorner<3, 1>() += Eigen::Vector3d(0.10, 0.15, -0.10);
    servo->setDesired(target, math::Vector6d::Zero(), math::Vector6d::Zero());
    auto reach = controller.addTask<task::CartesianTask>("reach");
    reach->setServoController(servo);

    // Posture in the arm's null space (a small weight, so it yields to the reach).
    auto posture = controller.addTask<task::JointAccelerationTask>("posture");
    posture->setWeight(1e-4);
    posture->pid()->setProportionalGain(25.0);
    posture->pid()->setDerivativeGain(10.0);
    posture->setDesired(q, Eigen::VectorXd::Zero(ndof), Eigen::VectorXd::Zero(ndof));

    controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque_limits");
    auto acceleration_limits = controller.addConstraint<constraint::JointAccelerationLimitConstraint>("acceleration_limits");
    acceleration_limits->setLimits(Eigen::VectorXd::Constant(ndof, -20.0), Eigen::VectorXd::Constant(ndof, 20.0));

    controller.activateTasksAndConstraints();

    double position_error = 0.0, orientation_error = 0.0;
    int failures = 0;
    const int steps = static_cast<int>(duration / dt + 0.5);
    std::printf("%8s %18s %20s\n", "time [s]", "position err [mm]", "orientation err [rad]");
    for (int k = 0; k <= steps; ++k) {
        const double t = k * dt;
        robot->setRobotState(q, v);
        if (!controller.update(t, dt))
            ++failures;
        const Eigen::VectorXd& tau = controller.getJointTorqueCommand();

        const math::Vector6d error = math::poseError(target, robot->getTransform(hand));
        position_error = error.head<3>().norm();
        orientation_error = error.tail<3>().norm();
        if (k % 250 == 0)
            std::printf("%8.3f %18.4f %20.6f\n", t, 1e3 * position_error, orientation_error);

        // Semi-implicit Euler on the forward dynamics.
        const Eigen::VectorXd ddq = pinocchio::aba(sim_model, sim_data, q, v, tau);
        v += dt * ddq;
        q += dt * v;
    }
    std::printf("final position error %.4f mm, orientation error %.2e rad, %d solver failures\n",
                1e3 * position_error, orientation_error, failures);
    if (max_final_error >= 0.0 && (position_error > max_final_error || failures > 0)) {
        std::printf("FAILED: expected a final position error below %.4f mm and no failure\n", 1e3 * max_final_error);
        return 1;
    }
    return 0;
}
