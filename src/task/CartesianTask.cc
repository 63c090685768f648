#include <orca/common/ConfigurationNode.h>
#include <orca/common/Error.h>
#include <orca/robot/RobotModel.h>
#include <orca/task/CartesianTask.h>

namespace orca::task {

CartesianTask::CartesianTask(std::string name)
    : GenericTask(std::move(name), optim::ControlVariable::GeneralisedAcceleration)
{
}

void CartesianTask::setServoController(std::shared_ptr<common::CartesianAccelerationPID> servo)
{
    if (!servo)
        throw Error("CartesianTask '" + getName() + "': the servo controller is null");
    servo_ = std::move(servo);
    if (hasRobotModel())
        attachServo();
}

void CartesianTask::attachServo()
{
    servo_->setRobotModel(getRobotModel());
    // A servo may get its frames after the task is added (from a
    // configuration): then they are checked when they are set.
    if (!servo_->getControlFrame().empty())
        servo_->resolveFrames();
}

void CartesianTask::configure(const common::ConfigurationNode& node)
{
    GenericTask::configure(node);
    // Frames are checked by the servo's configure, which reports them with their YAML path.
    if (!servo_)
        servo_ = std::make_shared<common::CartesianAccelerationPID>(getName() + "_servo");
    attachServo();
    servo_->configure(node.child("servo"));
}

void CartesianTask::onResize()
{
    if (servo_)
        attachServo();
    euclidianNorm().resize(6, getVariableSize());
}

void CartesianTask::onActivation()
{
    if (!servo_)
        throw Error("CartesianTask '" + getName() +
                    "' has no servo controller: call setServoController(CartesianAccelerationPID) before activating");
    attachServo();
    servo_->resolveFrames(); // throws if the servo still has no control frame
    servo_->pid()->reset();
}

void CartesianTask::onUpdateAffineFunction(double, double dt)
{
    const auto& a_des = servo_->computeCommand(dt);
    const int frame = servo_->getControlFrameIndex();
    robot().getFrameFreeFloatingJacobian(frame, euclidianNorm().E());
    euclidianNorm().f() = robot().getFrameBiasAcc(frame) - a_des;
}

} // namespace orca::task
