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
    if (hasRobotModel()) {
        servo_->setRobotModel(getRobotModel());
        servo_->resolveFrames();
    }
}

void CartesianTask::configure(const common::ConfigurationNode& node)
{
    GenericTask::configure(node);
    // Frames are checked by the servo's configure, which reports them with their YAML path.
    if (!servo_)
        servo_ = std::make_shared<common::CartesianAccelerationPID>(getName() + "_servo");
    servo_->setRobotModel(getRobotModel());
    servo_->configure(node.child("servo"));
}

void CartesianTask::onResize()
{
    // The servo may come after the task is added; frames are then checked at activation.
    if (servo_) {
        servo_->setRobotModel(getRobotModel());
        servo_->resolveFrames();
    }
    euclidianNorm().resize(6, getVariableSize());
}

void CartesianTask::onActivation()
{
    if (!servo_)
        throw Error("CartesianTask '" + getName() +
                    "' has no servo controller: call setServoController(CartesianAccelerationPID) before activating");
    servo_->setRobotModel(getRobotModel());
    servo_->resolveFrames();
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
