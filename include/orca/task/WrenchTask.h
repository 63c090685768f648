#pragma once

#include <orca/math/Types.h>
#include <orca/servo/PIDController.h>
#include <orca/task/GenericTask.h>

#include <memory>
#include <string>

namespace orca::task {

/// A desired wrench at a frame. The task owns an external wrench w of X
/// (world axes, at the frame origin, [force; torque] in N and N.m, the wrench
/// the environment exerts on the robot, as in the dynamics equation) and
/// asks for
///   min || w - w_cmd ||^2,   w_cmd = w_des + Kp e + Ki integral(e),   e = w_des - w_measured
/// i.e. E = I, f = -w_cmd on its wrench. Without a measured wrench (or with
/// zero gains) the command is the desired wrench, feed-forward. The wrench
/// only exists physically where the frame touches something: pair the task
/// with a ContactExistenceConditionConstraint when the frame must not move.
class WrenchTask : public GenericTask {
public:
    explicit WrenchTask(std::string name);

    void setFrame(const std::string& frame);
    const std::string& getFrame() const { return frame_; }
    std::shared_ptr<common::PIDController> pid() { return pid_; }
    void setDesired(const math::Vector6d& wrench);
    const math::Vector6d& getDesired() const { return desired_; }
    /// The wrench measured at the frame (same convention), e.g. by a force sensor.
    void setCurrentWrench(const math::Vector6d& wrench);
    /// The wrench asked of the QP at the last update, and the one it gave.
    const math::Vector6d& getCommand() const { return command_; }
    const math::Vector6d& getWrench() const { return wrench_; }

    bool ownsExternalWrench() const override { return true; }
    int getExternalWrenchFrameIndex() const override { return frame_index_; }
    void setExternalWrenchSolution(const Eigen::Ref<const Eigen::VectorXd>& wrench) override { wrench_ = wrench; }

protected:
    void onResize() override;
    void onActivation() override;
    void onUpdateAffineFunction(double current_time, double dt) override;

private:
    std::string frame_;
    int frame_index_ = -1;
    std::shared_ptr<common::PIDController> pid_;
    math::Vector6d desired_ = math::Vector6d::Zero();
    math::Vector6d measured_ = math::Vector6d::Zero();
    bool has_measurement_ = false;
    math::Vector6d command_ = math::Vector6d::Zero();
    // Named, so that the PID binds to them without a temporary.
    math::Vector6d error_ = math::Vector6d::Zero();
    const math::Vector6d no_derivative_ = math::Vector6d::Zero(); // a measured wrench is too noisy to differentiate
    math::Vector6d wrench_ = math::Vector6d::Zero();
};

} // namespace orca::task
