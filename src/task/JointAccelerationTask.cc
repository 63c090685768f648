#include <orca/common/Error.h>
#include <orca/robot/RobotModel.h>
#include <orca/task/JointAccelerationTask.h>

namespace orca::task {

JointAccelerationTask::JointAccelerationTask(std::string name)
    : GenericTask(std::move(name), optim::ControlVariable::JointAcceleration)
    , pid_(std::make_shared<common::PIDController>())
{
}

void JointAccelerationTask::setDesired(const Eigen::VectorXd& joint_pos, const Eigen::VectorXd& joint_vel,
                                       const Eigen::VectorXd& joint_acc)
{
    const auto n = joint_pos.size();
    if (hasRobotModel() && n != robot().getNrOfDegreesOfFreedom())
        throw Error("JointAccelerationTask '" + getName() + "': desired joint positions have size " +
                    std::to_string(n) + ", expected " + std::to_string(robot().getNrOfDegreesOfFreedom()));
    if (joint_vel.size() != n || joint_acc.size() != n)
        throw Error("JointAccelerationTask '" + getName() + "': desired position, velocity and acceleration "
                    "have sizes " + std::to_string(n) + ", " + std::to_string(joint_vel.size()) + ", " +
                    std::to_string(joint_acc.size()) + ", expected all equal");
    if (!joint_pos.allFinite() || !joint_vel.allFinite() || !joint_acc.allFinite())
        throw Error("JointAccelerationTask '" + getName() + "': the desired values must be finite");
    q_des_ = joint_pos;
    qd_des_ = joint_vel;
    qdd_des_ = joint_acc;
    has_desired_ = true;
}

void JointAccelerationTask::onResize()
{
    const int ndof = robot().getNrOfDegreesOfFreedom();
    if (has_desired_ && q_des_.size() != ndof)
        throw Error("JointAccelerationTask '" + getName() + "': desired joint positions have size " +
                    std::to_string(q_des_.size()) + ", expected " + std::to_string(ndof));
    pid_->resize(ndof);
    position_error_.setZero(ndof);
    velocity_error_.setZero(ndof);
    desired_acc_.setZero(ndof);
    euclidianNorm().setIdentity(getVariableSize());
}

void JointAccelerationTask::onActivation()
{
    if (!has_desired_) {
        const int ndof = robot().getNrOfDegreesOfFreedom();
        setDesired(robot().getJointPos(), Eigen::VectorXd::Zero(ndof), Eigen::VectorXd::Zero(ndof));
    }
    pid_->reset();
}

void JointAccelerationTask::onUpdateAffineFunction(double, double dt)
{
    robot().getJointPosDifference(robot().getJointPos(), q_des_, position_error_);
    velocity_error_ = qd_des_ - robot().getJointVel();
    desired_acc_ = qdd_des_ + pid_->computeCommand(position_error_, velocity_error_, dt);
    euclidianNorm().f() = -desired_acc_;
}

} // namespace orca::task
