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
using Keys = std::vector<TypeDescription::Key>;

Keys contactFrameKeys()
{
    return {{"contact_frame", "left_sole_link", "required", "the frame at the contact (its z the normal)"}};
}

Keys existenceKeys()
{
    return {{"existence_damping", "10.0", "0",
             "kd (1/s) in a_contact = -kd v_contact: a contact that slipped comes to rest"}};
}

Keys frictionKeys(const std::string& cone_frame)
{
    return {
        {"friction_coeff", "0.7", "0.5", "Coulomb's mu"},
        {"margin", "0.05", "0", "subtracted from mu, a safety margin"},
        {"number_of_faces", "8", "4", "the faces of the pyramid that approximates the cone (>= 3)"},
        {"cone_orientation", "[1.0, 0.0, 0.0, 0.0]", "identity",
         "the cone's axes as a quaternion [qw, qx, qy, qz], relative to " + cone_frame},
        {"normal_force_limits", "[10.0, 1000.0]", "[0, none]", "[f_min, f_max] of the normal force, N"},
    };
}

Keys limitKeys(const std::string& unit, const std::string& fallback)
{
    return {{"min", "-1.0", fallback, "lower limit, one number for every joint or one per joint (" + unit + ")"},
            {"max", "1.0", fallback, "upper limit, one number for every joint or one per joint (" + unit + ")"}};
}

Keys viableLimitKeys(const std::string& unit)
{
    return joinKeys({limitKeys(unit, "the URDF's"),
                 {{"max_acceleration", "10.0", "10",
                   "the braking capacity (rad/s^2) the limit is kept viable with, one number or one per joint"}}});
}
} // namespace

std::vector<TypeDescription::Key> commonConstraintKeys()
{
    return {
        {"soft_weight", "1000.0", "0", "0: hard; > 0: soft, its violation weighed in the cost with this weight"},
        {"ramp_duration", "0.3", "0",
         "seconds over which it is brought in at activation and released at deactivation (0: at once)"},
    };
}

TypeDescription contactDescription()
{
    return {"A surface contact: the frame does not accelerate and its wrench stays in the friction cone, "
            "its centre of pressure in the rectangle.",
            joinKeys({contactFrameKeys(), existenceKeys(), frictionKeys("the contact frame"),
                  {{"contact_rectangle", "[-0.1, 0.1, -0.05, 0.05]", "unbounded",
                    "[x_min, x_max, y_min, y_max] of the centre of pressure in the contact frame, m"}}})};
}

TypeDescription pointContactDescription()
{
    return {"A point contact (a ball foot): the point does not accelerate and its force stays in the "
            "friction cone; no moment.",
            joinKeys({contactFrameKeys(), existenceKeys(), frictionKeys("the world (the ground's normal is its z)"),
                  {{"foot_radius", "0.02", "0",
                    "a ball foot of this radius about the frame: the contact is at its lowest point, m"}}})};
}

TypeDescription contactExistenceConditionConstraintDescription()
{
    return {"The contact frame does not accelerate (6 rows, world axes): a_contact = -kd v_contact.",
            joinKeys({contactFrameKeys(), existenceKeys()})};
}

TypeDescription linearizedCoulombConstraintDescription()
{
    return {"An external wrench's force in a linearised friction cone, its normal force within limits.",
            joinKeys({contactFrameKeys(), frictionKeys("the contact frame")})};
}

TypeDescription jointTorqueLimitConstraintDescription()
{
    return {"tau_min <= tau_j <= tau_max.", limitKeys("N.m or N", "the URDF's effort")};
}

TypeDescription jointAccelerationLimitConstraintDescription()
{
    return {"dnu_min <= dnu_j <= dnu_max.", limitKeys("rad/s^2 or m/s^2", "none")};
}

TypeDescription jointPositionLimitConstraintDescription()
{
    return {"The joint positions kept in their limits, bounding the acceleration so that braking at "
            "max_acceleration still stops within them (viability).",
            viableLimitKeys("rad or m")};
}

TypeDescription jointVelocityLimitConstraintDescription()
{
    return {"The joint velocities kept in their limits, through the acceleration over the next cycle.",
            viableLimitKeys("rad/s or m/s")};
}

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
