#include <orca/common/Error.h>
#include <orca/configuration/ConfigurationNode.h>
#include <orca/configuration/ControllerConfiguration.h>
#include <orca/configuration/Factory.h>
#include <orca/constraint/GenericConstraint.h>
#include <orca/controller/Controller.h>
#include <orca/robot/RobotModel.h>
#include <orca/task/GenericTask.h>

namespace orca::common {

namespace {
/// command_mode (torque, joint_impedance, joint_position, joint_velocity),
/// drive_stiffness and drive_damping (one number or one per joint), and
/// max_command_step.
void readCommandMode(const ConfigurationNode& node, optim::Controller& controller, int ndof)
{
    const int mode = node.getChoice("command_mode", {"torque", "joint_impedance", "joint_position", "joint_velocity"}, 0);
    if (mode >= 0) // (a problem is reported otherwise)
        controller.setCommandMode(static_cast<optim::CommandMode>(mode));
    if (node.has("drive_stiffness") || node.has("drive_damping")) {
        const Eigen::VectorXd stiffness = node.getVector("drive_stiffness", ndof, true, Eigen::VectorXd::Zero(ndof));
        const Eigen::VectorXd damping = node.getVector("drive_damping", ndof, true, Eigen::VectorXd::Zero(ndof));
        try {
            controller.setDriveGains(stiffness, damping);
        } catch (const Error& e) {
            node.reportError(node.has("drive_stiffness") ? "drive_stiffness" : "drive_damping", e.what());
        }
    }
    if (node.has("max_command_step")) {
        try {
            controller.setMaximumCommandStep(node.getVector("max_command_step", ndof, true));
        } catch (const Error& e) {
            node.reportError("max_command_step", e.what());
        }
    }
}


std::string joinNames(const std::vector<std::string>& names)
{
    std::string out;
    for (const auto& name : names)
        out += (out.empty() ? "" : ", ") + name;
    return out;
}

std::shared_ptr<robot::RobotModel> loadRobot(const ConfigurationNode& node, Eigen::VectorXd& home)
{
    auto robot = std::make_shared<robot::RobotModel>(node.getString("name", ""));
    const std::string url = node.getString("urdf_url");
    const int base = node.getChoice("base_type", {"fixed", "floating"}, 0);
    if (url.empty()) {
        node.skipUnknownKeyCheck();
        return nullptr;
    }
    try {
        robot->loadModelFromFile(url, base == 1 ? robot::BaseType::Floating : robot::BaseType::Fixed);
    } catch (const Error& e) {
        node.reportError("urdf_url", e.what());
        node.skipUnknownKeyCheck(); // the rest cannot be judged without the model
        return nullptr;
    }
    if (node.has("base_frame")) {
        const std::string frame = node.getString("base_frame", "");
        node.guard("base_frame", [&] { robot->setBaseFrame(frame); });
    }
    const Eigen::VectorXd gravity = node.getVector("gravity", 3, false, robot->getGravity());
    node.guard("gravity", [&] { robot->setGravity(gravity); });
    const int ndof = robot->getNrOfDegreesOfFreedom();
    home = node.getVector("home_posture", ndof, false, robot->getJointPos());
    if (home.size() == ndof && !robot->isFloatingBase())
        robot->setRobotState(home, Eigen::VectorXd::Zero(ndof));
    return robot;
}

/// Creates each task or constraint of a list, attaches it (so that sizes and
/// frames can be checked), then reads its keys.
template <class Object, class Create, class Add, class Load>
void loadObjects(const ConfigurationNode& controller_node, const char* key, const std::vector<std::string>& types,
                 Create create, Add add, Load load)
{
    for (const auto& node : controller_node.sequence(key)) {
        const std::string name = node.getString("name");
        const std::string type = node.getString("type");
        std::shared_ptr<Object> object = name.empty() || type.empty() ? nullptr : create(type, name, node);
        if (!object) {
            if (!type.empty() && !name.empty())
                node.reportError("type", "unknown type '" + type + "', expected one of: " + joinNames(types));
            node.skipUnknownKeyCheck();
            continue;
        }
        try {
            add(object);
        } catch (const Error& e) {
            node.reportError("name", e.what());
            node.skipUnknownKeyCheck();
            continue;
        }
        node.guard("", [&] { load(type, *object, node); });
    }
}

} // namespace

ControllerConfiguration ControllerConfiguration::fromNode(const ConfigurationNode& root)
{
    ControllerConfiguration config;
    config.robot = loadRobot(root.child("robot"), config.home_posture);
    const ConfigurationNode node = root.child("controller");
    const std::string name = node.getString("name", "controller");
    const int strategy = node.getChoice("resolution_strategy", {"OneLevelWeighted", "MultiLevelWeighted", "Generalized"}, 0);
    const int solver = node.getChoice("qp_solver", {"proxqp", "eiquadprog", "qpOASES", "daqp"}, 1);
    const bool remove_gravity = node.getBool("remove_gravity_torques", false);
    // Without a robot nothing below can be checked; its problem is already recorded.
    if (!config.robot) {
        node.skipUnknownKeyCheck();
        return config;
    }
    try {
        config.controller = std::make_shared<optim::Controller>(name, config.robot,
                                                                static_cast<optim::ResolutionStrategy>(strategy),
                                                                static_cast<optim::QPSolverImplType>(solver));
    } catch (const Error& e) {
        node.reportError("resolution_strategy", e.what());
        node.skipUnknownKeyCheck();
        return config;
    }
    config.controller->removeGravityTorquesFromSolution(remove_gravity);
    auto& qp = config.controller->getSolver();
    const int iteration_budget = node.getInt("qp_iteration_budget", qp.getIterationBudget());
    const double time_budget = node.getDouble("qp_time_budget", qp.getTimeBudget());
    try {
        qp.setIterationBudget(iteration_budget);
    } catch (const Error& e) {
        node.reportError("qp_iteration_budget", e.what());
    }
    try {
        qp.setTimeBudget(time_budget);
    } catch (const Error& e) {
        node.reportError("qp_time_budget", e.what());
    }
    if (node.has("fallback")) {
        const ConfigurationNode fallback = node.child("fallback");
        optim::FallbackPolicy policy = config.controller->getFallbackPolicy();
        policy.hold_cycles = fallback.getInt("hold_cycles", policy.hold_cycles);
        policy.joint_damping = fallback.getDouble("joint_damping", policy.joint_damping);
        try {
            config.controller->setFallbackPolicy(policy);
        } catch (const Error& e) {
            node.reportError("fallback", e.what());
        }
    }
    if (node.has("torque_rate_limit")) {
        const int n = config.robot->getNrOfDegreesOfFreedom();
        try {
            config.controller->setTorqueRateLimit(node.getVector("torque_rate_limit", n, true));
        } catch (const Error& e) {
            node.reportError("torque_rate_limit", e.what());
        }
    }
    readCommandMode(node, *config.controller, config.robot->getNrOfDegreesOfFreedom());
    const Factory& factory = Factory::instance();
    auto& controller = *config.controller;
    loadObjects<task::GenericTask>(
        node, "tasks", factory.getTaskTypes(),
        [&](const std::string& type, const std::string& task_name, const ConfigurationNode& n) {
            return factory.createTask(type, task_name, n);
        },
        [&](const std::shared_ptr<task::GenericTask>& task) { controller.addTask(task); },
        [&](const std::string& type, task::GenericTask& task, const ConfigurationNode& n) {
            factory.loadTask(type, task, n);
        });
    loadObjects<constraint::GenericConstraint>(
        node, "constraints", factory.getConstraintTypes(),
        [&](const std::string& type, const std::string& constraint_name, const ConfigurationNode& n) {
            return factory.createConstraint(type, constraint_name, n);
        },
        [&](const std::shared_ptr<constraint::GenericConstraint>& constraint) { controller.addConstraint(constraint); },
        [&](const std::string& type, constraint::GenericConstraint& constraint, const ConfigurationNode& n) {
            factory.loadConstraint(type, constraint, n);
        });
    // Generalized: pairwise priorities over those of the priority levels.
    for (const ConfigurationNode& pair : node.sequence("task_priorities")) {
        const std::string higher = pair.getString("higher");
        const std::string lower = pair.getString("lower");
        const double value = pair.getDouble("value");
        if (higher.empty() || lower.empty())
            continue; // already reported
        try {
            controller.setTaskPriority(higher, lower, value);
        } catch (const Error& e) {
            pair.reportError("value", e.what());
        }
    }
    return config;
}

namespace {
ControllerConfiguration load(ConfigurationDocument document)
{
    ControllerConfiguration config = ControllerConfiguration::fromNode(document.root());
    document.checkUnknownKeys();
    document.throwIfProblems();
    return config;
}
} // namespace

ControllerConfiguration ControllerConfiguration::fromFile(const std::string& path)
{
    return load(ConfigurationDocument::fromFile(path));
}

ControllerConfiguration ControllerConfiguration::fromString(const std::string& yaml)
{
    return load(ConfigurationDocument::fromString(yaml));
}

std::vector<std::string> ControllerConfiguration::check(const std::string& path)
{
    ConfigurationDocument document = ConfigurationDocument::fromFile(path);
    ControllerConfiguration::fromNode(document.root());
    document.checkUnknownKeys();
    return document.problems();
}

} // namespace orca::common
