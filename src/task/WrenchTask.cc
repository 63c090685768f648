#include <orca/common/Error.h>
#include <orca/robot/RobotModel.h>
#include <orca/task/WrenchTask.h>

namespace orca::task {

WrenchTask::WrenchTask(std::string name)
    : GenericTask(std::move(name), optim::ControlVariable::ExternalWrench)
    , pid_(std::make_shared<common::PIDController>(6))
{
    pid_->setProportionalGain(0.0);
    pid_->setDerivativeGain(0.0);
}

void WrenchTask::setFrame(const std::string& frame)
{
    const int index = hasRobotModel() ? robot().getFrameIndex(frame) : -1;
    frame_ = frame;
    frame_index_ = index;
}

void WrenchTask::setDesired(const math::Vector6d& wrench)
{
    if (!wrench.allFinite())
        throw Error("WrenchTask '" + getName() + "': the desired wrench must be finite");
    desired_ = wrench;
}

void WrenchTask::setCurrentWrench(const math::Vector6d& wrench)
{
    // Called in the loop: a bad measurement is ignored, not thrown.
    if (!wrench.allFinite())
        return;
    measured_ = wrench;
    has_measurement_ = true;
}

void WrenchTask::onResize()
{
    if (!frame_.empty())
        frame_index_ = robot().getFrameIndex(frame_);
    euclidianNorm().setIdentity(getVariableSize());
}

void WrenchTask::onActivation()
{
    if (frame_.empty())
        throw Error("WrenchTask '" + getName() + "' has no frame: call setFrame(frame) before activating");
    frame_index_ = robot().getFrameIndex(frame_);
    pid_->reset();
}

void WrenchTask::onUpdateAffineFunction(double, double dt)
{
    command_ = desired_;
    if (has_measurement_) {
        error_ = desired_ - measured_;
        command_ += pid_->computeCommand(error_, no_derivative_, dt);
    }
    euclidianNorm().f() = -command_;
}

} // namespace orca::task
