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

void CartesianTask::setSelection(const math::Vector6d& selection)
{
    std::vector<int> rows;
    for (int i = 0; i < 6; ++i) {
        if (selection[i] != 0.0 && selection[i] != 1.0)
            throw Error("CartesianTask '" + getName() + "': selection entries must be 0 or 1, found " +
                        std::to_string(selection[i]));
        if (selection[i] == 1.0)
            rows.push_back(i);
    }
    if (rows.empty())
        throw Error("CartesianTask '" + getName() + "': the selection keeps no axis");
    selection_ = selection;
    selected_rows_ = rows;
    if (hasRobotModel() && !getSegments().empty())
        resize();
}

void CartesianTask::attachServo()
{
    servo_->setRobotModel(getRobotModel());
    // A servo may get its frames after the task is added (from a
    // configuration): then they are checked when they are set.
    if (!servo_->getControlFrame().empty())
        servo_->resolveFrames();
}

void CartesianTask::onResize()
{
    if (servo_)
        attachServo();
    euclidianNorm().resize(static_cast<int>(selected_rows_.size()), getVariableSize());
    J_.setZero(6, getVariableSize());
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
    if (selected_rows_.size() == 6) {
        robot().getFrameFreeFloatingJacobian(frame, euclidianNorm().E());
        euclidianNorm().f() = robot().getFrameBiasAcc(frame) - a_des;
        return;
    }
    robot().getFrameFreeFloatingJacobian(frame, J_);
    const math::Vector6d f = robot().getFrameBiasAcc(frame) - a_des;
    for (std::size_t r = 0; r < selected_rows_.size(); ++r) {
        euclidianNorm().E().row(r) = J_.row(selected_rows_[r]);
        euclidianNorm().f()[r] = f[selected_rows_[r]];
    }
}

} // namespace orca::task
