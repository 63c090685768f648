#pragma once

#include <orca/math/Types.h>
#include <orca/servo/PIDController.h>

#include <Eigen/Core>

#include <memory>
#include <string>

namespace orca::robot {
class RobotModel;
}

namespace orca::common {

/// Desired acceleration of a control frame from a pose reference:
///   a_des = a_ff + Kp e + Kd (v_des - v) + Ki integral(e)
/// with e = [p_des - p ; log3(R_des R')] (see math::poseError), everything
/// 6-D [linear; angular] at the control frame origin in world axes (m, rad, s).
///
/// The reference (pose, twist, acceleration) is given in the base frame
/// (world when none is set) and mapped to world axes with the base frame's
/// current pose; the base frame's own motion is not fed forward.
class CartesianAccelerationPID {
public:
    explicit CartesianAccelerationPID(std::string name);

    const std::string& getName() const { return name_; }
    void setRobotModel(std::shared_ptr<robot::RobotModel> robot);
    /// The robot its frames are looked up in; nullptr until it is given one.
    const std::shared_ptr<robot::RobotModel>& getRobotModel() const { return robot_; }

    void setControlFrame(const std::string& frame);
    const std::string& getControlFrame() const { return control_frame_; }
    /// Frame the reference is expressed in; empty means the world.
    void setBaseFrame(const std::string& frame);
    const std::string& getBaseFrame() const { return base_frame_; }

    std::shared_ptr<PIDController> pid() { return pid_; }

    /// Pose as base_H_desired (4x4), twist and acceleration [linear; angular].
    void setDesired(const Eigen::Matrix4d& pose, const math::Vector6d& velocity,
                    const math::Vector6d& acceleration);
    void setDesiredPose(const Eigen::Matrix4d& pose);
    /// Sets the reference to the control frame's current pose, at rest.
    void setDesiredToCurrentPose();

    /// Checks the frames against the robot (throws orca::Error) and caches their indices.
    void resolveFrames();
    int getControlFrameIndex() const { return control_index_; }

    /// One cycle at the robot's current state; no allocation.
    const math::Vector6d& computeCommand(double dt);
    const math::Vector6d& getCommand() const { return command_; }
    const math::Vector6d& getPoseError() const { return error_; }
    /// world_H_desired used by the last computeCommand.
    const Eigen::Matrix4d& getDesiredPoseInWorld() const { return desired_world_; }

private:
    std::string name_;
    std::shared_ptr<robot::RobotModel> robot_;
    std::string control_frame_;
    std::string base_frame_;
    int control_index_ = -1;
    int base_index_ = -1;
    std::shared_ptr<PIDController> pid_;

    Eigen::Matrix4d desired_pose_ = Eigen::Matrix4d::Identity();
    math::Vector6d desired_velocity_ = math::Vector6d::Zero();
    math::Vector6d desired_acceleration_ = math::Vector6d::Zero();
    bool has_desired_ = false;

    Eigen::Matrix4d desired_world_ = Eigen::Matrix4d::Identity();
    math::Vector6d error_ = math::Vector6d::Zero();
    math::Vector6d error_derivative_ = math::Vector6d::Zero();
    math::Vector6d command_ = math::Vector6d::Zero();
};

} // namespace orca::common
