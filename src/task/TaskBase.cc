#include <orca/common/Error.h>
#include <orca/robot/RobotModel.h>
#include <orca/task/TaskBase.h>

#include <algorithm>
#include <cmath>

namespace orca::common {

TaskBase::TaskBase(std::string name, optim::ControlVariable variable)
    : name_(std::move(name))
    , variable_(variable)
{
    if (name_.empty())
        throw Error("a task or constraint needs a non-empty name");
}

TaskBase::~TaskBase() = default;

void TaskBase::setRobotModel(std::shared_ptr<robot::RobotModel> robot)
{
    if (!robot)
        throw Error("'" + name_ + "': the robot model is null");
    robot_ = std::move(robot);
}

void TaskBase::setControlVariableMapping(std::shared_ptr<const optim::ControlVariableMapping> mapping)
{
    mapping_ = std::move(mapping);
}

robot::RobotModel& TaskBase::robot() const
{
    if (!robot_)
        throw Error("'" + name_ + "' has no robot model: add it to a controller first");
    return *robot_;
}

const optim::ControlVariableMapping& TaskBase::mapping() const
{
    if (!mapping_)
        throw Error("'" + name_ + "' has no optimisation vector layout: add it to a controller first");
    return *mapping_;
}

void TaskBase::setCompositeVariables(const std::vector<optim::ControlVariable>& parts)
{
    if (variable_ != optim::ControlVariable::Composite)
        throw Error("'" + name_ + "' is written on " + optim::toString(variable_) +
                    ", not on a Composite variable");
    for (auto part : parts)
        if (part == optim::ControlVariable::Composite)
            throw Error("'" + name_ + "': a Composite variable cannot contain another Composite");
    composite_parts_ = parts;
    if (mapping_)
        resize();
}

void TaskBase::setExternalWrenchIndex(int index)
{
    wrench_index_ = index;
}

void TaskBase::gatherVariable(const Eigen::VectorXd& x, Eigen::VectorXd& value) const
{
    value.resize(variable_size_);
    int offset = 0;
    for (const auto& segment : segments_) {
        value.segment(offset, segment.size) = x.segment(segment.start, segment.size);
        offset += segment.size;
    }
}

void TaskBase::computeSegments()
{
    segments_.clear();
    const auto& layout = mapping();
    if (variable_ == optim::ControlVariable::Composite) {
        for (auto part : composite_parts_)
            segments_.push_back(layout.getSegment(part, wrench_index_));
    } else {
        segments_.push_back(layout.getSegment(variable_, wrench_index_));
    }
    variable_size_ = 0;
    for (const auto& segment : segments_)
        variable_size_ += segment.size;
}

void TaskBase::resize()
{
    if (!robot().isInitialized())
        throw Error("'" + name_ + "': the robot model has no URDF loaded");
    computeSegments();
    onResize();
}

bool TaskBase::isActive() const
{
    return state_ == TaskState::Activating || state_ == TaskState::Activated ||
           state_ == TaskState::Deactivating;
}

bool TaskBase::activate()
{
    if (state_ != TaskState::Init && state_ != TaskState::Deactivated && state_ != TaskState::Error)
        return false;
    try {
        if (segments_.empty())
            resize();
        onActivation();
    } catch (...) {
        state_ = TaskState::Error;
        ramp_factor_ = 0.0;
        throw;
    }
    ramp_elapsed_ = 0.0;
    ramp_factor_ = ramp_duration_ > 0.0 ? 0.0 : 1.0;
    enter(TaskState::Activating);
    if (ramp_duration_ <= 0.0)
        enter(TaskState::Activated);
    return true;
}

bool TaskBase::deactivate()
{
    if (state_ != TaskState::Activating && state_ != TaskState::Activated)
        return false;
    // Ramp down from wherever the activation ramp had reached: smoothstep is
    // symmetric (1 - s(u) = s(1 - u)), so mirroring the elapsed time keeps the
    // weight continuous.
    ramp_elapsed_ = state_ == TaskState::Activating ? ramp_duration_ - ramp_elapsed_ : 0.0;
    enter(TaskState::Deactivating);
    if (ramp_duration_ <= 0.0) {
        ramp_factor_ = 0.0;
        enter(TaskState::Deactivated);
    }
    return true;
}

void TaskBase::enter(TaskState state)
{
    state_ = state;
    const Callback* callback = nullptr;
    switch (state) {
    case TaskState::Activating: callback = &on_activation_; break;
    case TaskState::Activated: callback = &on_activated_; break;
    case TaskState::Deactivating: callback = &on_deactivation_; break;
    case TaskState::Deactivated: callback = &on_deactivated_; break;
    default: break;
    }
    if (callback && *callback)
        (*callback)();
}

void TaskBase::setRampDuration(double seconds)
{
    if (!(seconds >= 0.0) || !std::isfinite(seconds))
        throw Error("'" + name_ + "': ramp duration is " + std::to_string(seconds) +
                    " s, expected a finite value >= 0");
    ramp_duration_ = seconds;
}

void TaskBase::advanceRamp(double dt)
{
    if (state_ != TaskState::Activating && state_ != TaskState::Deactivating)
        return;
    if (std::isfinite(dt) && dt > 0.0)
        ramp_elapsed_ += dt;
    const double s = std::clamp(ramp_elapsed_ / ramp_duration_, 0.0, 1.0);
    const double smooth = s * s * (3.0 - 2.0 * s);
    if (state_ == TaskState::Activating) {
        ramp_factor_ = smooth;
        if (s >= 1.0)
            enter(TaskState::Activated);
    } else {
        ramp_factor_ = 1.0 - smooth;
        if (s >= 1.0)
            enter(TaskState::Deactivated);
    }
}

void TaskBase::update(double current_time, double dt)
{
    if (segments_.empty())
        resize();
    advanceRamp(dt);
    if (on_compute_begin_)
        on_compute_begin_(current_time, dt);
    onUpdate(current_time, dt);
    if (on_compute_end_)
        on_compute_end_(current_time, dt);
}

} // namespace orca::common
