#include "optim/PriorityView.h"

namespace orca::optim {

PriorityView::PriorityView(const task::GenericTask& task)
    : GenericTask(task.getName() + " (seen through its priorities)", ControlVariable::X)
    , task_(task)
{
}

void PriorityView::follow(std::shared_ptr<const ControlVariableMapping> mapping)
{
    setRobotModel(task_.getRobotModel());
    setControlVariableMapping(std::move(mapping));
    resize();
    activate(); // no ramp: the weight below carries the task's own
}

void PriorityView::onResize()
{
    euclidianNorm().resize(task_.getEuclidianNorm().rows(), getVariableSize());
}

void PriorityView::see(const Eigen::MatrixXd& projector, const Eigen::MatrixXd& on_acceleration,
                       const Eigen::MatrixXd& on_rest, const Eigen::VectorXd& offset,
                       const Eigen::VectorXd& desired)
{
    auto& norm = euclidianNorm();
    const auto nv = projector.rows();
    norm.E().leftCols(nv).noalias() = on_acceleration * projector;
    norm.E().rightCols(on_rest.cols()) = on_rest;
    norm.f() = offset;
    norm.f().noalias() += on_acceleration * desired;
    norm.f().noalias() -= norm.E().leftCols(nv) * desired;
    setWeight(task_.getEffectiveWeight());
    update(0.0, 0.0); // the cached quadratic cost is stale
}

} // namespace orca::optim
