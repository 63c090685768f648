#include "optim/PriorityView.h"

namespace orca::optim {

namespace {
/// Only dnu when the task is on dnu alone (fewer columns to map), else all of X.
ControlVariable viewedVariable(const task::GenericTask& task)
{
    const int nv = task.mapping().getSegment(ControlVariable::GeneralisedAcceleration).size;
    for (const auto& segment : task.getSegments())
        if (segment.size > 0 && segment.start + segment.size > nv)
            return ControlVariable::X;
    return ControlVariable::GeneralisedAcceleration;
}
} // namespace

PriorityView::PriorityView(const task::GenericTask& task)
    : GenericTask(task.getName() + " (seen through its priorities)", viewedVariable(task))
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

void PriorityView::see(const Eigen::MatrixXd& seen_on_acceleration, const Eigen::MatrixXd& on_rest,
                       const Eigen::VectorXd& offset)
{
    auto& norm = euclidianNorm();
    const auto nv = seen_on_acceleration.cols();
    norm.E().leftCols(nv) = seen_on_acceleration;
    if (norm.E().cols() > nv)
        norm.E().rightCols(on_rest.cols()) = on_rest;
    norm.f() = offset;
    setWeight(task_.getEffectiveWeight());
    update(0.0, 0.0); // the cached quadratic cost is stale
}

} // namespace orca::optim
