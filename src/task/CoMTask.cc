#include <orca/common/Error.h>
#include <orca/robot/RobotModel.h>
#include <orca/task/CoMTask.h>

namespace orca::task {

CoMTask::CoMTask(std::string name)
    : GenericTask(std::move(name), optim::ControlVariable::GeneralisedAcceleration)
    , pid_(std::make_shared<common::PIDController>(3))
{
}

void CoMTask::setDesired(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                         const Eigen::Vector3d& acceleration)
{
    if (!position.allFinite() || !velocity.allFinite() || !acceleration.allFinite())
        throw Error("CoMTask '" + getName() + "': the desired position, velocity and acceleration must be finite");
    position_des_ = position;
    velocity_des_ = velocity;
    acceleration_des_ = acceleration;
    has_desired_ = true;
}

void CoMTask::onResize()
{
    euclidianNorm().resize(3, getVariableSize());
}

void CoMTask::onActivation()
{
    if (!has_desired_)
        setDesired(robot().getCenterOfMassPosition(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    pid_->reset();
}

void CoMTask::onUpdateAffineFunction(double, double dt)
{
    position_error_ = position_des_ - robot().getCenterOfMassPosition();
    velocity_error_ = velocity_des_ - robot().getCenterOfMassVelocity();
    acceleration_cmd_ = acceleration_des_ + pid_->computeCommand(position_error_, velocity_error_, dt);
    euclidianNorm().E() = robot().getCenterOfMassJacobian();
    euclidianNorm().f() = robot().getCenterOfMassBiasAcc() - acceleration_cmd_;
}

} // namespace orca::task
