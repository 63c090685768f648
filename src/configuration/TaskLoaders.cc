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

namespace {
/// A description from its summary, its own keys and its PID's keys.
TypeDescription withPID(std::string summary, const std::vector<TypeDescription::Key>& keys,
                        const std::string& axes)
{
    return {std::move(summary), joinKeys({keys, pidControllerKeys("", axes)})};
}
} // namespace

std::vector<TypeDescription::Key> commonTaskKeys()
{
    return {
        {"weight", "10.0", "1", "the task's weight w in the cost w ||E x + f||^2_W (>= 0)"},
        {"priority_level", "1", "0",
         "its level for MultiLevelWeighted and Generalized, 0 the highest (a non-negative integer)"},
        {"norm_weights", "1.0", "ones", "the diagonal of W, one number for every row or one per row"},
        {"ramp_duration", "0.5", "0",
         "seconds over which the weight ramps up at activation and down at deactivation (0: at once)"},
    };
}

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

TypeDescription angularMomentumTaskDescription()
{
    return withPID("The centroidal angular momentum L (world axes, kg.m^2/s) brought to a reference: "
                   "dL_des = Kp (L_ref - L).",
                   {{"desired_momentum", "[0.0, 0.0, 0.0]", "[0, 0, 0]", "L_ref, kg.m^2/s"}}, "the three axes");
}

void loadAngularMomentumTask(task::AngularMomentumTask& task, const ConfigurationNode& node)
{
    loadPIDController(*task.pid(), node);
    if (node.has("desired_momentum")) {
        const Eigen::VectorXd L = node.getVector("desired_momentum", 3);
        node.guard("desired_momentum", [&] { task.setDesired(L, Eigen::Vector3d::Zero()); });
    }
}

TypeDescription cartesianTaskDescription()
{
    const std::vector<TypeDescription::Key> selection{
        {"selection", "[0, 0, 0, 1, 1, 1]", "[1, 1, 1, 1, 1, 1]",
         "the world-aligned axes [x y z rx ry rz] tracked (1) or left free (0)"}};
    return {"A frame's pose tracked by a Cartesian servo (SE3 error, per-axis PID, feed-forward): "
            "min ||J dnu + dJ nu - a_des||^2.",
            joinKeys({selection, cartesianAccelerationPIDKeys()})};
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

TypeDescription coMTaskDescription()
{
    return withPID("The centre of mass brought to a position by a PID: min ||J_com dnu + dJ_com nu - a_des||^2.",
                   {{"desired_position", "[0.0, 0.0, 0.88]", "the CoM at activation", "world frame, m"}},
                   "the three axes");
}

void loadCoMTask(task::CoMTask& task, const ConfigurationNode& node)
{
    loadPIDController(*task.pid(), node);
    if (node.has("desired_position"))
        task.setDesired(node.getVector("desired_position", 3), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

TypeDescription jointAccelerationTaskDescription()
{
    return withPID("A posture: the joints brought to positions by a PID on their accelerations.",
                   {{"desired_position", "[0.0, ...]", "the posture at activation",
                     "one position per degree of freedom (rad or m)"}},
                   "every joint");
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

TypeDescription jointTorqueTaskDescription()
{
    return {"Joint torques close to a desired value: min ||tau_j - tau_des||^2.",
            {{"desired_torque", "0.0", "zeros", "tau_des, one number for every joint or one per joint (N.m or N)"}}};
}

TypeDescription regularisationTaskDescription()
{
    return {"Keeps a control variable small: min ||x||^2 (the controller adds one on X with a tiny weight).",
            {{"control_variable", "JointTorque", "X",
              "the variable: X, GeneralisedAcceleration, FloatingBaseAcceleration, JointAcceleration, "
              "GeneralisedTorque, FloatingBaseWrench, JointTorque or ExternalWrenches"}}};
}

void loadJointTorqueTask(task::JointTorqueTask& task, const ConfigurationNode& node)
{
    if (node.has("desired_torque")) {
        const Eigen::VectorXd torque = node.getVector("desired_torque", task.robot().getNrOfDegreesOfFreedom(), true);
        node.guard("desired_torque", [&] { task.setDesired(torque); });
    }
}

TypeDescription wrenchTaskDescription()
{
    return withPID("A desired wrench at a frame (the environment on the robot, world axes, [force; torque]): "
                   "min ||w - w_cmd||^2, w_cmd = w_des + Kp e + Ki integral(e).",
                   {{"frame", "left_sole_link", "required", "the frame the wrench acts at"},
                    {"desired_wrench", "[0.0, 0.0, 300.0, 0.0, 0.0, 0.0]", "zeros", "w_des, N and N.m"}},
                   "the six axes");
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
