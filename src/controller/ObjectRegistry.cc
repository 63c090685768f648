#include "controller/ObjectRegistry.h"

#include <orca/common/Error.h>
#include <orca/robot/RobotModel.h>

#include <algorithm>

namespace orca::optim {

namespace {
template <class Object>
auto findByName(const std::vector<std::shared_ptr<Object>>& objects, const std::string& name)
{
    return std::find_if(objects.begin(), objects.end(), [&](const auto& o) { return o->getName() == name; });
}

template <class Object>
std::string listNames(const std::vector<std::shared_ptr<Object>>& objects)
{
    std::string names;
    for (const auto& o : objects)
        names += (names.empty() ? "" : ", ") + o->getName();
    return names.empty() ? "none" : names;
}
} // namespace

ObjectRegistry::ObjectRegistry(std::string owner, std::shared_ptr<robot::RobotModel> robot,
                               std::shared_ptr<ControlVariableMapping> mapping)
    : owner_(std::move(owner))
    , robot_(std::move(robot))
    , mapping_(std::move(mapping))
{
}

bool ObjectRegistry::isBuiltIn(const common::TaskBase& object) const
{
    return std::find(built_in_.begin(), built_in_.end(), &object) != built_in_.end();
}

void ObjectRegistry::attach(common::TaskBase& object)
{
    object.setRobotModel(robot_);
    object.setControlVariableMapping(mapping_);
    if (!object.ownsExternalWrench()) {
        object.resize();
        return;
    }
    // X grows by one wrench: every object re-reads its columns.
    object.setExternalWrenchIndex(mapping_->addExternalWrench(object.getName()));
    try {
        object.resize();
    } catch (...) {
        mapping_->removeExternalWrench(object.getExternalWrenchIndex());
        throw;
    }
    wrench_owners_.push_back(&object);
    layoutChanged();
}

void ObjectRegistry::detach(common::TaskBase& object)
{
    if (!object.ownsExternalWrench())
        return;
    const int index = object.getExternalWrenchIndex();
    mapping_->removeExternalWrench(index);
    wrench_owners_.erase(wrench_owners_.begin() + index);
    for (std::size_t i = index; i < wrench_owners_.size(); ++i)
        wrench_owners_[i]->setExternalWrenchIndex(static_cast<int>(i));
    layoutChanged();
}

void ObjectRegistry::layoutChanged()
{
    // The controller first (the dynamics learns its wrenches' owners), then
    // every object re-reads its columns.
    if (on_layout_changed)
        on_layout_changed();
    for (auto& task : tasks_)
        task->resize();
    for (auto& constraint : constraints_)
        constraint->resize();
}

void ObjectRegistry::addTask(std::shared_ptr<task::GenericTask> task, bool built_in)
{
    if (!task)
        throw Error("Controller '" + owner_ + "': addTask got a null task");
    if (findByName(tasks_, task->getName()) != tasks_.end())
        throw Error("Controller '" + owner_ + "': a task named '" + task->getName() + "' is already added");
    attach(*task);
    if (built_in)
        built_in_.push_back(task.get());
    tasks_.push_back(std::move(task));
}

void ObjectRegistry::addConstraint(std::shared_ptr<constraint::GenericConstraint> constraint, bool built_in)
{
    if (!constraint)
        throw Error("Controller '" + owner_ + "': addConstraint got a null constraint");
    if (findByName(constraints_, constraint->getName()) != constraints_.end())
        throw Error("Controller '" + owner_ + "': a constraint named '" + constraint->getName() +
                    "' is already added");
    attach(*constraint);
    if (built_in)
        built_in_.push_back(constraint.get());
    constraints_.push_back(std::move(constraint));
}

std::shared_ptr<task::GenericTask> ObjectRegistry::getTask(const std::string& name) const
{
    const auto it = findByName(tasks_, name);
    if (it == tasks_.end())
        throw Error("Controller '" + owner_ + "': no task named '" + name + "' (tasks: " + listNames(tasks_) + ")");
    return *it;
}

std::shared_ptr<constraint::GenericConstraint> ObjectRegistry::getConstraint(const std::string& name) const
{
    const auto it = findByName(constraints_, name);
    if (it == constraints_.end())
        throw Error("Controller '" + owner_ + "': no constraint named '" + name +
                    "' (constraints: " + listNames(constraints_) + ")");
    return *it;
}

void ObjectRegistry::removeTask(const std::string& name)
{
    if (isBuiltIn(*getTask(name)))
        throw Error("Controller '" + owner_ + "': the global regularisation cannot be removed; "
                    "set its weight with setGlobalRegularisationWeight");
    remove(tasks_, name);
}

void ObjectRegistry::removeConstraint(const std::string& name)
{
    if (isBuiltIn(*getConstraint(name)))
        throw Error("Controller '" + owner_ + "': '" + name + "' is part of every controller and cannot be removed");
    remove(constraints_, name);
}

template <class Objects>
void ObjectRegistry::remove(Objects& objects, const std::string& name)
{
    const auto it = findByName(objects, name);
    common::TaskBase* object = it->get();
    if (std::find(pending_removal_.begin(), pending_removal_.end(), object) != pending_removal_.end())
        return; // already on its way out
    if (object->isActive() && object->getRampDuration() > 0.0) {
        object->deactivate();
        pending_removal_.push_back(object);
        return;
    }
    const auto keep_alive = *it; // detach may still read it
    objects.erase(it);
    if (on_removed)
        on_removed(*object);
    detach(*keep_alive);
}

void ObjectRegistry::removeDeactivated()
{
    for (std::size_t i = 0; i < pending_removal_.size();) {
        common::TaskBase* object = pending_removal_[i];
        const auto state = object->getState();
        if (state == common::TaskState::Activating || state == common::TaskState::Activated) {
            pending_removal_.erase(pending_removal_.begin() + i); // activated again: it stays
            continue;
        }
        if (object->isActive()) { // still ramping down
            ++i;
            continue;
        }
        pending_removal_.erase(pending_removal_.begin() + i);
        const auto same = [&](const auto& o) { return o.get() == object; };
        if (std::find_if(tasks_.begin(), tasks_.end(), same) != tasks_.end())
            remove(tasks_, object->getName());
        else if (std::find_if(constraints_.begin(), constraints_.end(), same) != constraints_.end())
            remove(constraints_, object->getName());
    }
}

void ObjectRegistry::activateAll()
{
    for (auto& task : tasks_)
        task->activate();
    for (auto& constraint : constraints_)
        constraint->activate();
}

void ObjectRegistry::deactivateAll()
{
    // The built-in objects have no ramp: switching them off would leave the
    // ramping tasks without the equation of motion.
    for (auto& task : tasks_)
        if (!isBuiltIn(*task))
            task->deactivate();
    for (auto& constraint : constraints_)
        if (!isBuiltIn(*constraint))
            constraint->deactivate();
}

bool ObjectRegistry::allDeactivated() const
{
    const auto inactive = [&](const auto& o) { return !o->isActive() || isBuiltIn(*o); };
    return std::all_of(tasks_.begin(), tasks_.end(), inactive) &&
           std::all_of(constraints_.begin(), constraints_.end(), inactive);
}

} // namespace orca::optim
