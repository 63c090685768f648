#include <orca/common/Error.h>
#include <orca/math/SE3Error.h>
#include <orca/robot/RobotModel.h>
#include <orca/servo/CartesianAccelerationPID.h>

#include <Eigen/LU>

namespace orca::common {

namespace {
math::Vector6d rotateTwist(const Eigen::Matrix3d& R, const math::Vector6d& twist)
{
    math::Vector6d rotated;
    rotated << R * twist.head<3>(), R * twist.tail<3>();
    return rotated;
}
} // namespace

CartesianAccelerationPID::CartesianAccelerationPID(std::string name)
    : name_(std::move(name))
    , pid_(std::make_shared<PIDController>(6))
{
}

void CartesianAccelerationPID::setRobotModel(std::shared_ptr<robot::RobotModel> robot)
{
    robot_ = std::move(robot);
    control_index_ = -1;
    base_index_ = -1;
}

void CartesianAccelerationPID::setControlFrame(const std::string& frame)
{
    // Checked now (orca::Error), so that the control loop never looks a name up.
    const int index = robot_ ? robot_->getFrameIndex(frame) : -1;
    control_frame_ = frame;
    control_index_ = index;
}

void CartesianAccelerationPID::setBaseFrame(const std::string& frame)
{
    const int index = robot_ && !frame.empty() ? robot_->getFrameIndex(frame) : -1;
    base_frame_ = frame;
    base_index_ = index;
}

void CartesianAccelerationPID::setDesired(const Eigen::Matrix4d& pose, const math::Vector6d& velocity,
                                          const math::Vector6d& acceleration)
{
    if (!pose.allFinite() || !velocity.allFinite() || !acceleration.allFinite())
        throw Error("CartesianAccelerationPID '" + name_ + "': the desired pose, velocity and acceleration must be finite");
    desired_pose_ = pose;
    desired_velocity_ = velocity;
    desired_acceleration_ = acceleration;
    has_desired_ = true;
}

void CartesianAccelerationPID::setDesiredPose(const Eigen::Matrix4d& pose)
{
    setDesired(pose, math::Vector6d::Zero(), math::Vector6d::Zero());
}

void CartesianAccelerationPID::resolveFrames()
{
    if (!robot_)
        throw Error("CartesianAccelerationPID '" + name_ + "' has no robot: give it to a CartesianTask in a controller");
    if (control_frame_.empty())
        throw Error("CartesianAccelerationPID '" + name_ + "': no control frame, call setControlFrame(frame)");
    control_index_ = robot_->getFrameIndex(control_frame_);
    base_index_ = base_frame_.empty() ? -1 : robot_->getFrameIndex(base_frame_);
}

void CartesianAccelerationPID::setDesiredToCurrentPose()
{
    resolveFrames();
    Eigen::Matrix4d base_pose = Eigen::Matrix4d::Identity();
    if (base_index_ >= 0)
        base_pose = robot_->getTransform(base_index_);
    setDesiredPose(base_pose.inverse() * robot_->getTransform(control_index_));
}

const math::Vector6d& CartesianAccelerationPID::computeCommand(double dt)
{
    // Frames are resolved when the task is activated; without them there is
    // nothing to servo (and nothing may throw here).
    if (control_index_ < 0) {
        command_.setZero();
        return command_;
    }
    if (!has_desired_)
        setDesiredToCurrentPose();

    const Eigen::Matrix4d current = robot_->getTransform(control_index_);
    math::Vector6d desired_velocity = desired_velocity_;
    math::Vector6d desired_acceleration = desired_acceleration_;
    if (base_index_ >= 0) {
        const Eigen::Matrix4d base_pose = robot_->getTransform(base_index_);
        const Eigen::Matrix3d R = base_pose.topLeftCorner<3, 3>();
        desired_world_.noalias() = base_pose * desired_pose_;
        desired_velocity = rotateTwist(R, desired_velocity_);
        desired_acceleration = rotateTwist(R, desired_acceleration_);
    } else {
        desired_world_ = desired_pose_;
    }
    error_ = math::poseError(desired_world_, current);
    error_derivative_ = desired_velocity - robot_->getFrameVelocity(control_index_);
    command_ = desired_acceleration + pid_->computeCommand(error_, error_derivative_, dt);
    return command_;
}

} // namespace orca::common
