#include <orca/configuration/ConfigurationNode.h>
#include <orca/robot/RobotModel.h>
#include <orca/servo/CartesianAccelerationPID.h>
#include <orca/task/AngularMomentumTask.h>
#include <orca/task/CartesianTask.h>
#include <orca/task/CoMTask.h>
#include <orca/task/GenericTask.h>
#include <orca/task/JointAccelerationTask.h>
#include <orca/task/JointTorqueTask.h>
#include <orca/task/WrenchTask.h>

#include "configuration/Loaders.h"

#include <memory>

namespace orca::common {

void loadTaskKeys(task::GenericTask& task, const ConfigurationNode& node)
{
    setIfPresent(node, "ramp_duration", task.getRampDuration(), [&](double duration) {
        task.setRampDuration(duration);
    });
    setIfPresent(node, "weight", task.getWeight(), [&](double weight) { task.setWeight(weight); });
    setIfPresent(node, "priority_level", task.getPriorityLevel(), [&](int level) { task.setPriorityLevel(level); });
    if (node.has("norm_weights")) {
        const auto& norm = task.getEuclidianNorm();
        const Eigen::VectorXd weights = node.getVector("norm_weights", norm.rows(), true, norm.getNormWeights());
        node.guard("norm_weights", [&] { task.setNormWeights(weights); });
    }
}

void loadAngularMomentumTask(task::AngularMomentumTask& task, const ConfigurationNode& node)
{
    loadPIDController(*task.pid(), node);
    if (node.has("desired_momentum")) {
        const Eigen::VectorXd L = node.getVector("desired_momentum", 3);
        node.guard("desired_momentum", [&] { task.setDesired(L, Eigen::Vector3d::Zero()); });
    }
}

void loadCartesianTask(task::CartesianTask& task, const ConfigurationNode& node)
{
    if (node.has("selection")) {
        const Eigen::VectorXd selection = node.getVector("selection", 6);
        node.guard("selection", [&] { task.setSelection(selection); });
    }
    // Setting the servo gives it the task's robot, so that its loader checks
    // the frames and reports them with their YAML path.
    auto servo = task.servoController();
    if (!servo)
        servo = std::make_shared<CartesianAccelerationPID>(task.getName() + "_servo");
    task.setServoController(servo);
    loadCartesianAccelerationPID(*servo, node.child("servo"));
}

void loadCoMTask(task::CoMTask& task, const ConfigurationNode& node)
{
    loadPIDController(*task.pid(), node);
    if (node.has("desired_position"))
        task.setDesired(node.getVector("desired_position", 3), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

void loadJointAccelerationTask(task::JointAccelerationTask& task, const ConfigurationNode& node)
{
    loadPIDController(*task.pid(), node);
    if (node.has("desired_position")) {
        const int ndof = task.robot().getNrOfDegreesOfFreedom();
        const Eigen::VectorXd q = node.getVector("desired_position", ndof);
        if (q.size() == ndof)
            task.setDesired(q, Eigen::VectorXd::Zero(ndof), Eigen::VectorXd::Zero(ndof));
    }
}

void loadJointTorqueTask(task::JointTorqueTask& task, const ConfigurationNode& node)
{
    if (node.has("desired_torque")) {
        const Eigen::VectorXd torque = node.getVector("desired_torque", task.robot().getNrOfDegreesOfFreedom(), true);
        node.guard("desired_torque", [&] { task.setDesired(torque); });
    }
}

void loadWrenchTask(task::WrenchTask& task, const ConfigurationNode& node)
{
    loadPIDController(*task.pid(), node);
    const std::string frame = node.getString("frame");
    if (!frame.empty())
        node.guard("frame", [&] { task.setFrame(frame); });
    if (node.has("desired_wrench")) {
        const Eigen::VectorXd w = node.getVector("desired_wrench", 6);
        node.guard("desired_wrench", [&] { task.setDesired(w); });
    }
}

} // namespace orca::common
