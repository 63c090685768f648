#pragma once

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
/// `type:`. The library's own types are registered from the start; a user's
/// class joins with one line, e.g.
///   common::Factory::instance().registerTask<MyTask>("MyTask");
/// and is then configured by its own configure(node), like the built-in ones.
class Factory {
public:
    /// A creator gets the object's name and its configuration node (most
    /// ignore the node; a template such as RegularisationTask reads its
    /// variable there).
    using TaskCreator = std::function<std::shared_ptr<task::GenericTask>(const std::string&, const ConfigurationNode&)>;
    using ConstraintCreator =
        std::function<std::shared_ptr<constraint::GenericConstraint>(const std::string&, const ConfigurationNode&)>;

    static Factory& instance();

    void registerTask(const std::string& type, TaskCreator creator);
    void registerConstraint(const std::string& type, ConstraintCreator creator);
    template <class Task>
    void registerTask(const std::string& type)
    {
        registerTask(type, [](const std::string& name, const ConfigurationNode&) { return std::make_shared<Task>(name); });
    }
    template <class Constraint>
    void registerConstraint(const std::string& type)
    {
        registerConstraint(type, [](const std::string& name, const ConfigurationNode&) {
            return std::make_shared<Constraint>(name);
        });
    }

    /// nullptr for an unknown type.
    std::shared_ptr<task::GenericTask> createTask(const std::string& type, const std::string& name,
                                                  const ConfigurationNode& node) const;
    std::shared_ptr<constraint::GenericConstraint> createConstraint(const std::string& type, const std::string& name,
                                                                    const ConfigurationNode& node) const;
    std::vector<std::string> getTaskTypes() const;
    std::vector<std::string> getConstraintTypes() const;

private:
    Factory();
    struct Registry;
    std::shared_ptr<Registry> registry_;
};

} // namespace orca::common
