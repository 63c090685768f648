#include <orca/common/Error.h>
#include <orca/robot/RobotModel.h>
#include <orca/task/AngularMomentumTask.h>

namespace orca::task {

AngularMomentumTask::AngularMomentumTask(std::string name)
    : GenericTask(std::move(name), optim::ControlVariable::GeneralisedAcceleration)
    , pid_(std::make_shared<common::PIDController>(3))
{
}

void AngularMomentumTask::setDesired(const Eigen::Vector3d& momentum, const Eigen::Vector3d& momentum_rate)
{
    if (!momentum.allFinite() || !momentum_rate.allFinite())
        throw Error("AngularMomentumTask '" + getName() + "': the desired momentum and its rate must be finite");
    momentum_des_ = momentum;
    rate_des_ = momentum_rate;
}

void AngularMomentumTask::onResize()
{
    euclidianNorm().resize(3, getVariableSize());
}

void AngularMomentumTask::onActivation()
{
    pid_->reset();
}

void AngularMomentumTask::onUpdateAffineFunction(double, double dt)
{
    error_ = momentum_des_ - robot().getCentroidalMomentum().tail<3>();
    rate_cmd_ = rate_des_ + pid_->computeCommand(error_, no_derivative_, dt);
    euclidianNorm().E() = robot().getCentroidalMomentumMatrix().bottomRows<3>();
    euclidianNorm().f() = robot().getCentroidalMomentumBiasRate().tail<3>() - rate_cmd_;
}

} // namespace orca::task
