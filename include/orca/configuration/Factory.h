#pragma once

#include <orca/common/Error.h>
#include <orca/configuration/TypeDescription.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace orca::task {
class GenericTask;
}
namespace orca::constraint {
class GenericConstraint;
}

namespace orca::common {

class ConfigurationNode;

/// The registry of task and constraint types a configuration can name in
/// `type:`, each with the loader that reads its own keys. The library's own
/// types are registered from the start; a user's class joins with one line:
///
///   common::Factory::instance().registerTask<MyTask>(
///       "MyTask", [](MyTask& task, const common::ConfigurationNode& node) {
///           task.setStiffness(node.getDouble("stiffness"));
///       });
///
/// The keys every object has are read for every type, before its loader:
/// ramp_duration, weight, priority_level and norm_weights for a task,
/// soft_weight and ramp_duration for a constraint. The object is then
/// already attached to its controller, so a loader can check sizes and frames.
/// A type's description (its keys, their meaning and default) is what the
/// YAML reference prints for it.
class Factory {
public:
    /// A creator gets the object's name and its configuration node (most
    /// ignore the node; a template such as RegularisationTask reads its
    /// variable there).
    using TaskCreator = std::function<std::shared_ptr<task::GenericTask>(const std::string&, const ConfigurationNode&)>;
    using ConstraintCreator =
        std::function<std::shared_ptr<constraint::GenericConstraint>(const std::string&, const ConfigurationNode&)>;
    /// A loader reads the type's own keys into an object its creator made
    /// (empty: the type has no keys of its own). Problems go to the node's
    /// document; an orca::Error it throws is recorded at the node.
    using TaskLoader = std::function<void(task::GenericTask&, const ConfigurationNode&)>;
    using ConstraintLoader = std::function<void(constraint::GenericConstraint&, const ConfigurationNode&)>;

    static Factory& instance();

    void registerTask(const std::string& type, TaskCreator creator, TaskLoader load = {},
                      TypeDescription description = {});
    void registerConstraint(const std::string& type, ConstraintCreator creator, ConstraintLoader load = {},
                            TypeDescription description = {});
    /// Registers a type built from its name alone.
    template <class Task>
    void registerTask(const std::string& type, std::function<void(Task&, const ConfigurationNode&)> load = {},
                      TypeDescription description = {})
    {
        registerTask(
            type, [](const std::string& name, const ConfigurationNode&) { return std::make_shared<Task>(name); },
            downcast<task::GenericTask, Task>(std::move(load)), std::move(description));
    }
    template <class Constraint>
    void registerConstraint(const std::string& type,
                            std::function<void(Constraint&, const ConfigurationNode&)> load = {},
                            TypeDescription description = {})
    {
        registerConstraint(
            type, [](const std::string& name, const ConfigurationNode&) { return std::make_shared<Constraint>(name); },
            downcast<constraint::GenericConstraint, Constraint>(std::move(load)), std::move(description));
    }

    /// nullptr for an unknown type.
    std::shared_ptr<task::GenericTask> createTask(const std::string& type, const std::string& name,
                                                  const ConfigurationNode& node) const;
    std::shared_ptr<constraint::GenericConstraint> createConstraint(const std::string& type, const std::string& name,
                                                                    const ConfigurationNode& node) const;
    /// Reads the keys every task has, then those of the loader registered
    /// for `type` (nothing more for an unknown type).
    void loadTask(const std::string& type, task::GenericTask& task, const ConfigurationNode& node) const;
    /// Reads the keys every constraint has, then those of the type's loader.
    void loadConstraint(const std::string& type, constraint::GenericConstraint& constraint,
                        const ConfigurationNode& node) const;
    std::vector<std::string> getTaskTypes() const;
    std::vector<std::string> getConstraintTypes() const;
    /// The description registered with a type (empty for an unknown type).
    TypeDescription getTaskDescription(const std::string& type) const;
    TypeDescription getConstraintDescription(const std::string& type) const;
    /// The keys every task has, read before its type's keys.
    static std::vector<TypeDescription::Key> getCommonTaskKeys();
    /// The keys every constraint has, read before its type's keys.
    static std::vector<TypeDescription::Key> getCommonConstraintKeys();

private:
    Factory();

    /// A loader of Derived as a loader of Base. The creator registered with
    /// it makes a Derived; loadTask() may be given any object, hence the check.
    template <class Base, class Derived>
    static std::function<void(Base&, const ConfigurationNode&)>
    downcast(std::function<void(Derived&, const ConfigurationNode&)> load)
    {
        if (!load)
            return {};
        return [load = std::move(load)](Base& object, const ConfigurationNode& node) {
            auto* derived = dynamic_cast<Derived*>(&object);
            if (!derived)
                throw Error("'" + object.getName() + "' is not of the class its type's loader reads");
            load(*derived, node);
        };
    }

    struct Registry;
    std::shared_ptr<Registry> registry_;
};

} // namespace orca::common
