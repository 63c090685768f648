#include <orca/configuration/ConfigurationNode.h>
#include <orca/configuration/Factory.h>
#include <orca/constraint/Contact.h>
#include <orca/constraint/PointContact.h>
#include <orca/constraint/JointAccelerationLimitConstraint.h>
#include <orca/constraint/JointPositionLimitConstraint.h>
#include <orca/constraint/JointTorqueLimitConstraint.h>
#include <orca/constraint/JointVelocityLimitConstraint.h>
#include <orca/constraint/ObstacleAvoidanceConstraint.h>
#include <orca/constraint/SelfCollisionConstraint.h>
#include <orca/task/AngularMomentumTask.h>
#include <orca/task/CartesianTask.h>
#include <orca/task/CoMTask.h>
#include <orca/task/JointAccelerationTask.h>
#include <orca/task/JointTorqueTask.h>
#include <orca/task/RegularisationTask.h>
#include <orca/task/WrenchTask.h>

#include "configuration/Loaders.h"

#include <map>
#include <mutex>

namespace orca::common {

struct Factory::Registry {
    template <class Creator, class Loader>
    struct Type {
        Creator create;
        Loader load;
        TypeDescription description;
    };
    mutable std::mutex mutex;
    std::map<std::string, Type<TaskCreator, TaskLoader>> tasks;
    std::map<std::string, Type<ConstraintCreator, ConstraintLoader>> constraints;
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

/// The entry registered for `type` (a copy, so that its creator and loader
/// run outside the lock: they may be a user's, even Python ones), or nullptr
/// for an unknown type.
template <class Map>
std::unique_ptr<typename Map::mapped_type> lookUp(const Map& types, std::mutex& mutex, const std::string& type)
{
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = types.find(type);
    if (it == types.end())
        return nullptr;
    return std::make_unique<typename Map::mapped_type>(it->second);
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
    registerTask<task::AngularMomentumTask>("AngularMomentumTask", loadAngularMomentumTask,
                                            angularMomentumTaskDescription());
    registerTask<task::CartesianTask>("CartesianTask", loadCartesianTask, cartesianTaskDescription());
    registerTask<task::CoMTask>("CoMTask", loadCoMTask, coMTaskDescription());
    registerTask<task::JointAccelerationTask>("JointAccelerationTask", loadJointAccelerationTask,
                                              jointAccelerationTaskDescription());
    registerTask<task::JointTorqueTask>("JointTorqueTask", loadJointTorqueTask, jointTorqueTaskDescription());
    registerTask("RegularisationTask", createRegularisationTask, {}, regularisationTaskDescription());
    registerTask<task::WrenchTask>("WrenchTask", loadWrenchTask, wrenchTaskDescription());
    registerConstraint<constraint::JointTorqueLimitConstraint>("JointTorqueLimitConstraint", loadJointBoundConstraint,
                                                               jointTorqueLimitConstraintDescription());
    registerConstraint<constraint::Contact>("Contact", loadContact, contactDescription());
    registerConstraint<constraint::PointContact>("PointContact", loadPointContact, pointContactDescription());
    registerConstraint<constraint::JointAccelerationLimitConstraint>("JointAccelerationLimitConstraint",
                                                                     loadJointBoundConstraint,
                                                                     jointAccelerationLimitConstraintDescription());
    registerConstraint<constraint::JointPositionLimitConstraint>("JointPositionLimitConstraint",
                                                                 loadViableJointLimitConstraint,
                                                                 jointPositionLimitConstraintDescription());
    registerConstraint<constraint::JointVelocityLimitConstraint>("JointVelocityLimitConstraint",
                                                                 loadViableJointLimitConstraint,
                                                                 jointVelocityLimitConstraintDescription());
    registerConstraint<constraint::ContactExistenceConditionConstraint>(
        "ContactExistenceConditionConstraint", loadContactExistenceConditionConstraint,
        contactExistenceConditionConstraintDescription());
    registerConstraint<constraint::LinearizedCoulombConstraint>("LinearizedCoulombConstraint",
                                                                loadLinearizedCoulombConstraint,
                                                                linearizedCoulombConstraintDescription());
    registerConstraint<constraint::SelfCollisionConstraint>("SelfCollisionConstraint", loadSelfCollisionConstraint,
                                                            selfCollisionConstraintDescription());
    registerConstraint<constraint::ObstacleAvoidanceConstraint>("ObstacleAvoidanceConstraint",
                                                                loadObstacleAvoidanceConstraint,
                                                                obstacleAvoidanceConstraintDescription());
}

Factory& Factory::instance()
{
    static Factory factory;
    return factory;
}

void Factory::registerTask(const std::string& type, TaskCreator creator, TaskLoader load,
                           TypeDescription description)
{
    std::lock_guard<std::mutex> lock(registry_->mutex);
    registry_->tasks[type] = {std::move(creator), std::move(load), std::move(description)};
}

void Factory::registerConstraint(const std::string& type, ConstraintCreator creator, ConstraintLoader load,
                                 TypeDescription description)
{
    std::lock_guard<std::mutex> lock(registry_->mutex);
    registry_->constraints[type] = {std::move(creator), std::move(load), std::move(description)};
}

std::shared_ptr<task::GenericTask> Factory::createTask(const std::string& type, const std::string& name,
                                                       const ConfigurationNode& node) const
{
    const auto entry = lookUp(registry_->tasks, registry_->mutex, type);
    return entry ? entry->create(name, node) : nullptr;
}

std::shared_ptr<constraint::GenericConstraint> Factory::createConstraint(const std::string& type,
                                                                         const std::string& name,
                                                                         const ConfigurationNode& node) const
{
    const auto entry = lookUp(registry_->constraints, registry_->mutex, type);
    return entry ? entry->create(name, node) : nullptr;
}

void Factory::loadTask(const std::string& type, task::GenericTask& task, const ConfigurationNode& node) const
{
    loadTaskKeys(task, node);
    const auto entry = lookUp(registry_->tasks, registry_->mutex, type);
    if (entry && entry->load)
        entry->load(task, node);
}

void Factory::loadConstraint(const std::string& type, constraint::GenericConstraint& constraint,
                             const ConfigurationNode& node) const
{
    loadConstraintKeys(constraint, node);
    const auto entry = lookUp(registry_->constraints, registry_->mutex, type);
    if (entry && entry->load)
        entry->load(constraint, node);
}

std::vector<std::string> Factory::getTaskTypes() const { return keysOf(registry_->tasks, registry_->mutex); }
std::vector<std::string> Factory::getConstraintTypes() const
{
    return keysOf(registry_->constraints, registry_->mutex);
}

TypeDescription Factory::getTaskDescription(const std::string& type) const
{
    const auto entry = lookUp(registry_->tasks, registry_->mutex, type);
    return entry ? entry->description : TypeDescription{};
}

TypeDescription Factory::getConstraintDescription(const std::string& type) const
{
    const auto entry = lookUp(registry_->constraints, registry_->mutex, type);
    return entry ? entry->description : TypeDescription{};
}

std::vector<TypeDescription::Key> Factory::getCommonTaskKeys() { return commonTaskKeys(); }
std::vector<TypeDescription::Key> Factory::getCommonConstraintKeys() { return commonConstraintKeys(); }

} // namespace orca::common
