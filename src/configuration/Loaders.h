#pragma once
// The readers of the library's own types' keys, registered with the Factory.
// Each reads the keys of its class only: those every task or constraint has
// are read by loadTaskKeys / loadConstraintKeys, before it. Problems are
// recorded in the node's document (see ConfigurationNode).
#include <orca/configuration/ConfigurationNode.h>
#include <orca/configuration/TypeDescription.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace orca::task {
class GenericTask;
class AngularMomentumTask;
class CartesianTask;
class CoMTask;
class JointAccelerationTask;
class JointTorqueTask;
class WrenchTask;
} // namespace orca::task
namespace orca::constraint {
class GenericConstraint;
class Contact;
class FrictionContact;
class PointContact;
class ContactExistenceConditionConstraint;
class JointBoundConstraint;
class LinearizedCoulombConstraint;
class ObstacleAvoidanceConstraint;
class SelfCollisionConstraint;
class ViableJointLimitConstraint;
} // namespace orca::constraint

namespace orca::common {

/// If the node has `key`: the number there (`current`, and a problem
/// recorded, when it is not one) given to `set`, whose orca::Error is
/// recorded as a problem at the key.
template <class Set>
void setIfPresent(const ConfigurationNode& node, const std::string& key, double current, Set set)
{
    if (!node.has(key))
        return;
    const double value = node.getDouble(key, current);
    node.guard(key, [&] { set(value); });
}
template <class Set>
void setIfPresent(const ConfigurationNode& node, const std::string& key, int current, Set set)
{
    if (!node.has(key))
        return;
    const int value = node.getInt(key, current);
    node.guard(key, [&] { set(value); });
}

class CartesianAccelerationPID;
class PIDController;

/// The keys of several parts of a description, in order.
inline std::vector<TypeDescription::Key> joinKeys(std::initializer_list<std::vector<TypeDescription::Key>> parts)
{
    std::vector<TypeDescription::Key> keys;
    for (const auto& part : parts)
        keys.insert(keys.end(), part.begin(), part.end());
    return keys;
}

// Servos (ServoLoaders.cc).

/// The keys loadPIDController reads, each under `prefix` ("" or "servo."),
/// for a servo of `axes` ("the three axes", "each joint").
std::vector<TypeDescription::Key> pidControllerKeys(const std::string& prefix, const std::string& axes);
/// The keys loadCartesianAccelerationPID reads, under "servo.".
std::vector<TypeDescription::Key> cartesianAccelerationPIDKeys();

/// kp, kd, ki, windup_limit: a number for every axis or one per axis.
void loadPIDController(PIDController& pid, const ConfigurationNode& node);
/// control_frame (required), base_frame, the PID gains and desired_pose
/// {position, orientation [qw, qx, qy, qz]}.
void loadCartesianAccelerationPID(CartesianAccelerationPID& servo, const ConfigurationNode& node);

// Tasks (TaskLoaders.cc), each type's description beside its loader.

std::vector<TypeDescription::Key> commonTaskKeys();
TypeDescription angularMomentumTaskDescription();
TypeDescription cartesianTaskDescription();
TypeDescription coMTaskDescription();
TypeDescription jointAccelerationTaskDescription();
TypeDescription jointTorqueTaskDescription();
TypeDescription regularisationTaskDescription();
TypeDescription wrenchTaskDescription();

/// ramp_duration, weight, priority_level, norm_weights.
void loadTaskKeys(task::GenericTask& task, const ConfigurationNode& node);
/// The PID gains and desired_momentum.
void loadAngularMomentumTask(task::AngularMomentumTask& task, const ConfigurationNode& node);
/// selection, and `servo:` (see loadCartesianAccelerationPID).
void loadCartesianTask(task::CartesianTask& task, const ConfigurationNode& node);
/// The PID gains and desired_position.
void loadCoMTask(task::CoMTask& task, const ConfigurationNode& node);
/// The PID gains and desired_position (one entry per degree of freedom).
void loadJointAccelerationTask(task::JointAccelerationTask& task, const ConfigurationNode& node);
/// desired_torque.
void loadJointTorqueTask(task::JointTorqueTask& task, const ConfigurationNode& node);
/// The PID gains, frame (required) and desired_wrench.
void loadWrenchTask(task::WrenchTask& task, const ConfigurationNode& node);

// Constraints (ConstraintLoaders.cc), each type's description beside its loader.

std::vector<TypeDescription::Key> commonConstraintKeys();
TypeDescription contactDescription();
TypeDescription pointContactDescription();
TypeDescription contactExistenceConditionConstraintDescription();
TypeDescription linearizedCoulombConstraintDescription();
TypeDescription jointTorqueLimitConstraintDescription();
TypeDescription jointAccelerationLimitConstraintDescription();
TypeDescription jointPositionLimitConstraintDescription();
TypeDescription jointVelocityLimitConstraintDescription();

/// soft_weight (> 0: soft with that weight, 0: hard), ramp_duration.
void loadConstraintKeys(constraint::GenericConstraint& constraint, const ConfigurationNode& node);
/// contact_frame (required), existence_damping.
void loadContactExistenceConditionConstraint(constraint::ContactExistenceConditionConstraint& constraint,
                                             const ConfigurationNode& node);
/// contact_frame (required), friction_coeff, margin, number_of_faces,
/// cone_orientation [qw, qx, qy, qz], normal_force_limits [f_min, f_max].
void loadLinearizedCoulombConstraint(constraint::LinearizedCoulombConstraint& constraint,
                                     const ConfigurationNode& node);
/// The keys of both parts of a contact (a PointContact's), read into each as
/// they are alone.
void loadFrictionContact(constraint::FrictionContact& contact, const ConfigurationNode& node);
/// Those, and contact_rectangle [x_min, x_max, y_min, y_max].
void loadContact(constraint::Contact& contact, const ConfigurationNode& node);
/// Those of both parts, and foot_radius.
void loadPointContact(constraint::PointContact& contact, const ConfigurationNode& node);
/// min, max: a number for every joint or one per joint.
void loadJointBoundConstraint(constraint::JointBoundConstraint& constraint, const ConfigurationNode& node);
/// min, max and max_acceleration: a number for every joint or one per joint.
void loadViableJointLimitConstraint(constraint::ViableJointLimitConstraint& constraint,
                                    const ConfigurationNode& node);

// The collision constraints (CollisionLoaders.cc).

TypeDescription selfCollisionConstraintDescription();
TypeDescription obstacleAvoidanceConstraintDescription();
/// minimum_distance, influence_distance, damping, max_rows; srdf and
/// removed_pairs [{link1, link2}].
void loadSelfCollisionConstraint(constraint::SelfCollisionConstraint& constraint, const ConfigurationNode& node);
/// The same distances; links, obstacles [{name, shape, size, mesh, pose}].
void loadObstacleAvoidanceConstraint(constraint::ObstacleAvoidanceConstraint& constraint,
                                     const ConfigurationNode& node);

} // namespace orca::common
