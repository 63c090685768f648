#pragma once

#include <orca/constraint/GenericConstraint.h>
#include <orca/formulation/ControlVariableMapping.h>
#include <orca/task/GenericTask.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace orca::robot {
class RobotModel;
}

namespace orca::optim {

/// A controller's tasks and constraints by name: each is given the robot and
/// the layout of X when it joins, an object owning a wrench (a contact) adds
/// it to X, and an active object being removed leaves at the end of its ramp.
/// The built-in objects (the dynamics, tau_fb = 0, the regularisation) can
/// be neither removed nor deactivated through it.
class ObjectRegistry {
public:
    ObjectRegistry(std::string owner, std::shared_ptr<robot::RobotModel> robot,
                   std::shared_ptr<ControlVariableMapping> mapping);

    /// X gained or lost a wrench (called before the objects re-read their columns).
    std::function<void()> on_layout_changed;
    /// An object left the registry.
    std::function<void(const common::TaskBase&)> on_removed;

    /// Names are unique among tasks and among constraints (orca::Error otherwise).
    void addTask(std::shared_ptr<task::GenericTask> task, bool built_in = false);
    void addConstraint(std::shared_ptr<constraint::GenericConstraint> constraint, bool built_in = false);
    std::shared_ptr<task::GenericTask> getTask(const std::string& name) const;
    std::shared_ptr<constraint::GenericConstraint> getConstraint(const std::string& name) const;
    void removeTask(const std::string& name);
    void removeConstraint(const std::string& name);
    /// Removes the objects whose removal waited for their ramp to end.
    void removeDeactivated();

    const std::vector<std::shared_ptr<task::GenericTask>>& tasks() const { return tasks_; }
    const std::vector<std::shared_ptr<constraint::GenericConstraint>>& constraints() const { return constraints_; }
    /// The objects owning the wrenches of X, in their order there.
    const std::vector<common::TaskBase*>& wrenchOwners() const { return wrench_owners_; }
    bool isBuiltIn(const common::TaskBase& object) const;

    void activateAll();
    /// Every object but the built-in ones (with their ramps).
    void deactivateAll();
    bool allDeactivated() const;

private:
    void attach(common::TaskBase& object);
    void detach(common::TaskBase& object);
    /// X gained or lost a wrench: every object re-reads its columns (allocates).
    void layoutChanged();
    template <class Objects>
    void remove(Objects& objects, const std::string& name);

    std::string owner_;
    std::shared_ptr<robot::RobotModel> robot_;
    std::shared_ptr<ControlVariableMapping> mapping_;
    std::vector<std::shared_ptr<task::GenericTask>> tasks_;
    std::vector<std::shared_ptr<constraint::GenericConstraint>> constraints_;
    std::vector<const common::TaskBase*> built_in_;
    std::vector<common::TaskBase*> wrench_owners_;
    std::vector<common::TaskBase*> pending_removal_;
};

} // namespace orca::optim
