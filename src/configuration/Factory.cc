#include <orca/configuration/ConfigurationNode.h>
#include <orca/configuration/Factory.h>
#include <orca/constraint/Contact.h>
#include <orca/constraint/JointAccelerationLimitConstraint.h>
#include <orca/constraint/JointPositionLimitConstraint.h>
#include <orca/constraint/JointTorqueLimitConstraint.h>
#include <orca/constraint/JointVelocityLimitConstraint.h>
#include <orca/task/AngularMomentumTask.h>
#include <orca/task/CartesianTask.h>
#include <orca/task/CoMTask.h>
#include <orca/task/JointAccelerationTask.h>
#include <orca/task/JointTorqueTask.h>
#include <orca/task/RegularisationTask.h>
#include <orca/task/WrenchTask.h>

#include <map>
#include <mutex>

namespace orca::common {

struct Factory::Registry {
    mutable std::mutex mutex;
    std::map<std::string, TaskCreator> tasks;
    std::map<std::string, ConstraintCreator> constraints;
};

namespace {

using optim::ControlVariable;

/// RegularisationTask is a template on its variable: `control_variable:` picks the instance.
std::shared_ptr<task::GenericTask> createRegularisationTask(const std::string& name, const ConfigurationNode& node)
{
    const std::vector<std::string> names{"X",
                                         "GeneralisedAcceleration",
                                         "FloatingBaseAcceleration",
                                         "JointAcceleration",
                                         "GeneralisedTorque",
                                         "FloatingBaseWrench",
                                         "JointTorque",
                                         "ExternalWrenches"};
    switch (node.getChoice("control_variable", names, 0)) {
    case 1: return std::make_shared<task::RegularisationTask<ControlVariable::GeneralisedAcceleration>>(name);
    case 2: return std::make_shared<task::RegularisationTask<ControlVariable::FloatingBaseAcceleration>>(name);
    case 3: return std::make_shared<task::RegularisationTask<ControlVariable::JointAcceleration>>(name);
    case 4: return std::make_shared<task::RegularisationTask<ControlVariable::GeneralisedTorque>>(name);
    case 5: return std::make_shared<task::RegularisationTask<ControlVariable::FloatingBaseWrench>>(name);
    case 6: return std::make_shared<task::RegularisationTask<ControlVariable::JointTorque>>(name);
    case 7: return std::make_shared<task::RegularisationTask<ControlVariable::ExternalWrenches>>(name);
    default: return std::make_shared<task::RegularisationTask<ControlVariable::X>>(name);
    }
}

/// Calls the creator registered for `type` (outside the lock: it may be a
/// user's, even a Python one), or returns nullptr for an unknown type.
template <class Map>
auto create(const Map& creators, std::mutex& mutex, const std::string& type, const std::string& name,
            const ConfigurationNode& node) -> decltype(creators.begin()->second(name, node))
{
    typename Map::mapped_type creator;
    {
        std::lock_guard<std::mutex> lock(mutex);
        const auto it = creators.find(type);
        if (it == creators.end())
            return nullptr;
        creator = it->second;
    }
    return creator(name, node);
}

template <class Map>
std::vector<std::string> keysOf(const Map& map, std::mutex& mutex)
{
    std::lock_guard<std::mutex> lock(mutex);
    std::vector<std::string> keys;
    for (const auto& entry : map)
        keys.push_back(entry.first);
    return keys;
}

} // namespace

Factory::Factory()
    : registry_(std::make_shared<Registry>())
{
    registerTask<task::AngularMomentumTask>("AngularMomentumTask");
    registerTask<task::CartesianTask>("CartesianTask");
    registerTask<task::CoMTask>("CoMTask");
    registerTask<task::JointAccelerationTask>("JointAccelerationTask");
    registerTask<task::JointTorqueTask>("JointTorqueTask");
    registerTask("RegularisationTask", createRegularisationTask);
    registerTask<task::WrenchTask>("WrenchTask");
    registerConstraint<constraint::JointTorqueLimitConstraint>("JointTorqueLimitConstraint");
    registerConstraint<constraint::Contact>("Contact");
    registerConstraint<constraint::JointAccelerationLimitConstraint>("JointAccelerationLimitConstraint");
    registerConstraint<constraint::JointPositionLimitConstraint>("JointPositionLimitConstraint");
    registerConstraint<constraint::JointVelocityLimitConstraint>("JointVelocityLimitConstraint");
    registerConstraint<constraint::ContactExistenceConditionConstraint>("ContactExistenceConditionConstraint");
    registerConstraint<constraint::LinearizedCoulombConstraint>("LinearizedCoulombConstraint");
}

Factory& Factory::instance()
{
    static Factory factory;
    return factory;
}

void Factory::registerTask(const std::string& type, TaskCreator creator)
{
    std::lock_guard<std::mutex> lock(registry_->mutex);
    registry_->tasks[type] = std::move(creator);
}

void Factory::registerConstraint(const std::string& type, ConstraintCreator creator)
{
    std::lock_guard<std::mutex> lock(registry_->mutex);
    registry_->constraints[type] = std::move(creator);
}

std::shared_ptr<task::GenericTask> Factory::createTask(const std::string& type, const std::string& name,
                                                       const ConfigurationNode& node) const
{
    return create(registry_->tasks, registry_->mutex, type, name, node);
}

std::shared_ptr<constraint::GenericConstraint> Factory::createConstraint(const std::string& type,
                                                                         const std::string& name,
                                                                         const ConfigurationNode& node) const
{
    return create(registry_->constraints, registry_->mutex, type, name, node);
}

std::vector<std::string> Factory::getTaskTypes() const { return keysOf(registry_->tasks, registry_->mutex); }
std::vector<std::string> Factory::getConstraintTypes() const
{
    return keysOf(registry_->constraints, registry_->mutex);
}

} // namespace orca::common
