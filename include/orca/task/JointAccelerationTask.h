#pragma once

#include <orca/servo/PIDController.h>
#include <orca/task/GenericTask.h>

#include <memory>

namespace orca::task {

/// Posture: tracks joint positions with a PD servo plus feed-forward,
///   min || dnu_j - a_des ||^2,  a_des = qdd_des + Kp (q_des - q) + Kd (qd_des - qd)
/// i.e. E = I, f = -a_des on the joint acceleration (rad/s^2 or m/s^2).
/// Until setDesired is called, the posture at activation is held.
class JointAccelerationTask : public GenericTask {
public:
    explicit JointAccelerationTask(std::string name);

    std::shared_ptr<common::PIDController> pid() { return pid_; }
    void setDesired(const Eigen::VectorXd& joint_pos, const Eigen::VectorXd& joint_vel,
                    const Eigen::VectorXd& joint_acc);
    const Eigen::VectorXd& getDesiredAcceleration() const { return desired_acc_; }

protected:
    void onResize() override;
    void onActivation() override;
    void onUpdateAffineFunction(double current_time, double dt) override;

private:
    std::shared_ptr<common::PIDController> pid_;
    Eigen::VectorXd q_des_, qd_des_, qdd_des_;
    Eigen::VectorXd position_error_, velocity_error_, desired_acc_;
    bool has_desired_ = false;
};

} // namespace orca::task
