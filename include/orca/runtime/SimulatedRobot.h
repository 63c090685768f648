#pragma once

#include <orca/runtime/RobotInterface.h>

#include <Eigen/Core>

#include <memory>
#include <string>

namespace orca::runtime {

/// A robot bolted to the world for tests and `orca run`: its own model of the same
/// description, whose forward dynamics M ddq = tau - (C + G) integrates each
/// command over the loop's period (semi-implicit Euler, `substeps` steps).
/// The torque applied is the command's, through the drive its CommandMode
/// stands for: the torque itself, the joint impedance law
/// kp (q_des - q) + kd (dq_des - dq) + tau_ff, or position and velocity
/// servos with the controller's drive gains, evaluated at each substep and
/// clamped to the torque limits.
class SimulatedRobot final : public RobotInterface {
public:
    /// The description is loaded with a fixed base. orca::Error for one that
    /// does not load, a posture of the wrong size, a period <= 0 or substeps < 1.
    SimulatedRobot(const std::string& urdf_url, const Eigen::VectorXd& joint_pos, double period, int substeps = 1);
    ~SimulatedRobot() override;

    bool readState(robot::RobotModel& robot) override;
    void writeCommand(const optim::Controller& controller) override;

    const Eigen::VectorXd& jointPositions() const { return q_; }
    const Eigen::VectorXd& jointVelocities() const { return dq_; }

private:
    struct Dynamics;
    std::unique_ptr<Dynamics> dynamics_;
    double period_;
    int substeps_;
    Eigen::VectorXd q_, dq_, tau_;
};

} // namespace orca::runtime
