#pragma once

#include <orca/servo/PIDController.h>
#include <orca/task/GenericTask.h>

#include <Eigen/Core>

#include <memory>

namespace orca::task {

/// The centroidal angular momentum L (about the centre of mass, world axes,
/// kg.m^2/s) follows a reference:
///   min || Ag_L dnu + dAg_L nu - L_dot_des ||^2,   L_dot_des = L_dot_ref + Kp (L_ref - L)
/// i.e. E = Ag_L (the angular rows of the centroidal momentum matrix), f =
/// dAg_L nu - L_dot_des on the generalised acceleration. The reference is 0
/// by default, so the task damps the whole-body rotation at rate Kp (1/s) —
/// what keeps a humanoid's arms and torso from spinning its momentum away
/// while it balances.
class AngularMomentumTask : public GenericTask {
public:
    explicit AngularMomentumTask(std::string name);

    std::shared_ptr<common::PIDController> pid() { return pid_; }
    void setDesired(const Eigen::Vector3d& momentum, const Eigen::Vector3d& momentum_rate);
    const Eigen::Vector3d& getDesiredRate() const { return rate_cmd_; }

protected:
    void onResize() override;
    void onActivation() override;
    void onUpdateAffineFunction(double current_time, double dt) override;

private:
    std::shared_ptr<common::PIDController> pid_;
    Eigen::Vector3d momentum_des_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d rate_des_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d error_ = Eigen::Vector3d::Zero();
    const Eigen::Vector3d no_derivative_ = Eigen::Vector3d::Zero(); // a momentum has no measured rate
    Eigen::Vector3d rate_cmd_ = Eigen::Vector3d::Zero();
};

} // namespace orca::task
