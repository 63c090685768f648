#pragma once

#include <orca/servo/PIDController.h>
#include <orca/task/GenericTask.h>

#include <Eigen/Core>

#include <memory>

namespace orca::task {

/// Tracks the centre of mass with a PD servo plus feed-forward:
///   min || Jcom dnu + dJcom nu - a_des ||^2,
///   a_des = a_ff + Kp (c_des - c) + Kd (v_des - v)
/// i.e. E = Jcom, f = dJcom nu - a_des on the generalised acceleration
/// (world axes, m/s^2). Until setDesired is called, the CoM at activation is held.
class CoMTask : public GenericTask {
public:
    explicit CoMTask(std::string name);

    std::shared_ptr<common::PIDController> pid() { return pid_; }
    void setDesired(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                    const Eigen::Vector3d& acceleration);
    const Eigen::Vector3d& getDesiredPosition() const { return position_des_; }
    const Eigen::Vector3d& getDesiredAcceleration() const { return acceleration_cmd_; }
    /// c_des - c at the last update.
    const Eigen::Vector3d& getPositionError() const { return position_error_; }

protected:
    void onResize() override;
    void onActivation() override;
    void onUpdateAffineFunction(double current_time, double dt) override;

private:
    std::shared_ptr<common::PIDController> pid_;
    Eigen::Vector3d position_des_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity_des_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d acceleration_des_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d position_error_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity_error_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d acceleration_cmd_ = Eigen::Vector3d::Zero();
    bool has_desired_ = false;
};

} // namespace orca::task
