#include <orca/common/Error.h>
#include <orca/configuration/ConfigurationNode.h>
#include <orca/constraint/Contact.h>
#include <orca/constraint/ContactExistenceConditionConstraint.h>
#include <orca/constraint/GenericConstraint.h>
#include <orca/constraint/JointBoundConstraint.h>
#include <orca/constraint/LinearizedCoulombConstraint.h>
#include <orca/constraint/PointContact.h>
#include <orca/constraint/ViableJointLimitConstraint.h>
#include <orca/robot/RobotModel.h>

#include "configuration/Loaders.h"

#include <Eigen/Geometry>

namespace orca::common {

namespace {
/// contact_frame, when given (required at activation, not here).
template <class FrameConstraint>
void loadContactFrame(FrameConstraint& constraint, const ConfigurationNode& node)
{
    const std::string frame = node.getString("contact_frame");
    if (!frame.empty())
        node.guard("contact_frame", [&] { constraint.setContactFrame(frame); });
}

/// min and max, one number for every joint or one per joint; a side not
/// given keeps its value.
template <class JointLimits>
void loadLimits(JointLimits& constraint, const ConfigurationNode& node)
{
    if (!node.has("min") && !node.has("max"))
        return;
    const int ndof = constraint.robot().getNrOfDegreesOfFreedom();
    const Eigen::VectorXd min = node.getVector("min", ndof, true, constraint.getMinLimit());
    const Eigen::VectorXd max = node.getVector("max", ndof, true, constraint.getMaxLimit());
    node.guard(node.has("min") ? "min" : "max", [&] { constraint.setLimits(min, max); });
}
} // namespace

void loadConstraintKeys(constraint::GenericConstraint& constraint, const ConfigurationNode& node)
{
    setIfPresent(node, "soft_weight", constraint.getSoftWeight(), [&](double weight) {
        weight == 0.0 ? constraint.makeHard() : constraint.makeSoft(weight);
    });
    setIfPresent(node, "ramp_duration", constraint.getRampDuration(), [&](double duration) {
        constraint.setRampDuration(duration);
    });
}

void loadContactExistenceConditionConstraint(constraint::ContactExistenceConditionConstraint& constraint,
                                             const ConfigurationNode& node)
{
    loadContactFrame(constraint, node);
    setIfPresent(node, "existence_damping", constraint.getExistenceDamping(), [&](double kd) {
        constraint.setExistenceDamping(kd);
    });
}

void loadLinearizedCoulombConstraint(constraint::LinearizedCoulombConstraint& constraint,
                                     const ConfigurationNode& node)
{
    loadContactFrame(constraint, node);
    setIfPresent(node, "friction_coeff", constraint.getFrictionCoeff(), [&](double mu) {
        constraint.setFrictionCoeff(mu);
    });
    setIfPresent(node, "margin", constraint.getMargin(), [&](double margin) { constraint.setMargin(margin); });
    setIfPresent(node, "number_of_faces", constraint.getNumberOfFaces(), [&](int faces) {
        constraint.setNumberOfFaces(faces);
    });
    if (node.has("cone_orientation")) {
        const Eigen::VectorXd q = node.getVector("cone_orientation", 4);
        node.guard("cone_orientation", [&] {
            if (!(q.norm() > 0.0))
                throw Error("the quaternion [w, x, y, z] must be non-zero");
            constraint.setConeOrientation(Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix());
        });
    }
    if (node.has("normal_force_limits")) {
        const Eigen::VectorXd f = node.getVector("normal_force_limits", 2);
        node.guard("normal_force_limits", [&] { constraint.setNormalForceLimits(f[0], f[1]); });
    }
}

void loadFrictionContact(constraint::FrictionContact& contact, const ConfigurationNode& node)
{
    // Each part reads the node as it would alone, the keys every constraint
    // has included; the contact frame is set on both.
    loadConstraintKeys(contact.existenceConstraint(), node);
    loadContactExistenceConditionConstraint(contact.existenceConstraint(), node);
    loadConstraintKeys(contact.frictionConstraint(), node);
    loadLinearizedCoulombConstraint(contact.frictionConstraint(), node);
    // The friction part's rows may have changed in number.
    if (node.has("number_of_faces") && contact.hasRobotModel())
        contact.resize();
}

void loadContact(constraint::Contact& contact, const ConfigurationNode& node)
{
    loadFrictionContact(contact, node);
    if (node.has("contact_rectangle")) {
        const Eigen::VectorXd r = node.getVector("contact_rectangle", 4);
        node.guard("contact_rectangle", [&] { contact.setContactRectangle(r[0], r[1], r[2], r[3]); });
    }
}

void loadPointContact(constraint::PointContact& contact, const ConfigurationNode& node)
{
    loadFrictionContact(contact, node);
    setIfPresent(node, "foot_radius", contact.getFootRadius(), [&](double radius) { contact.setFootRadius(radius); });
}

void loadJointBoundConstraint(constraint::JointBoundConstraint& constraint, const ConfigurationNode& node)
{
    loadLimits(constraint, node);
}

void loadViableJointLimitConstraint(constraint::ViableJointLimitConstraint& constraint,
                                    const ConfigurationNode& node)
{
    loadLimits(constraint, node);
    const int ndof = constraint.robot().getNrOfDegreesOfFreedom();
    if (node.has("max_acceleration")) {
        const Eigen::VectorXd a = node.getVector("max_acceleration", ndof, true, constraint.getMaximumAcceleration());
        node.guard("max_acceleration", [&] { constraint.setMaximumAcceleration(a); });
    }
}

} // namespace orca::common
