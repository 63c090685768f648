#pragma once

#include <orca/controller/CommandMode.h>

#include <Eigen/Core>

#include <string>

namespace orca::optim {

/// The joint position, velocity and feed-forward commands of the modes
/// beside Torque (see CommandMode), made each cycle from the measured state,
/// the solution's joint accelerations and the torque command.
class DriveCommand {
public:
    /// ndof joints with their position, velocity and torque limits (+-inf:
    /// none), for the controller named `owner` (in error messages).
    void resize(const std::string& owner, int ndof, const Eigen::VectorXd& position_min,
                const Eigen::VectorXd& position_max, const Eigen::VectorXd& velocity_max,
                const Eigen::VectorXd& torque_max);

    /// A new mode starts from the measured state at its first command.
    void setMode(CommandMode mode);
    CommandMode mode() const { return mode_; }
    /// The drives' stiffness and damping (JointImpedance): ndof finite values
    /// >= 0, else orca::Error.
    void setGains(const Eigen::VectorXd& stiffness, const Eigen::VectorXd& damping);
    const Eigen::VectorXd& stiffness() const { return stiffness_; }
    const Eigen::VectorXd& damping() const { return damping_; }
    /// The most a position (rad or m) or velocity (rad/s or m/s) command
    /// moves per cycle; +inf for no limit. orca::Error for a value <= 0.
    void setMaximumStep(const Eigen::VectorXd& step);
    const Eigen::VectorXd& maximumStep() const { return max_step_; }

    /// This cycle's commands from the measured state (q, dq), the joint
    /// accelerations ddq (zero after a failed cycle: `solved` false) and the
    /// torque command tau.
    void update(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                const Eigen::VectorXd& tau, bool solved, double dt);

    /// What the drives apply at the state (q, dq) for the last commands, by
    /// mode: the torque command `tau`, the impedance law kp (q_des - q) +
    /// kd (dq_des - dq) + tau_ff, a position servo kp (q_des - q) +
    /// kd (dq_des - dq), a velocity servo kd (dq_des - dq); within the torque
    /// limits. (For the simulations of the drives.)
    void driveTorque(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& tau,
                     Eigen::Ref<Eigen::VectorXd> out) const;

    const Eigen::VectorXd& position() const { return position_; }
    const Eigen::VectorXd& velocity() const { return velocity_; }
    const Eigen::VectorXd& feedforward() const { return feedforward_; }

private:
    void impedance(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                   const Eigen::VectorXd& tau, bool solved, double dt);
    void position(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq, bool solved,
                  double dt);
    void velocity(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq, bool solved,
                  double dt);

    std::string owner_;
    CommandMode mode_ = CommandMode::Torque;
    Eigen::VectorXd position_min_, position_max_, velocity_max_, torque_max_;
    Eigen::VectorXd stiffness_, damping_, max_step_;
    Eigen::VectorXd position_, velocity_, feedforward_;
    bool started_ = false; ///< the mode's first command went out (position and velocity integrate from it)
};

} // namespace orca::optim
