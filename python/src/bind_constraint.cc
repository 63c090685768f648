// orca.constraint: GenericConstraint (subclassable from Python) and the concrete constraints.
#include "bindings.h"

#include <nanobind/stl/pair.h>

namespace orca::python {

using constraint::DynamicsEquationConstraint;
using constraint::GenericConstraint;
using constraint::JointAccelerationLimitConstraint;
using constraint::JointBoundConstraint;
using constraint::JointTorqueLimitConstraint;
using optim::ControlVariable;
using namespace nb::literals;

namespace {

/// Forwards the hooks to a Python subclass, checking the sizes it left
/// behind: Problem::build embeds C and the bounds without checking.
class PyGenericConstraint : public GenericConstraint {
public:
    NB_TRAMPOLINE(GenericConstraint);

    void onResize() override
    {
        callOnResize();
        checkSizes("onResize");
    }
    void onActivation() override { NB_OVERRIDE(onActivation); }
    void onUpdateConstraintFunction(double current_time, double dt) override
    {
        callOnUpdateConstraintFunction(current_time, dt);
        checkSizes("onUpdateConstraintFunction");
    }
    bool isBound() const override { NB_OVERRIDE(isBound); }

private:
    void callOnResize() { NB_OVERRIDE_PURE_NAME("onResize", onResize); }
    void callOnUpdateConstraintFunction(double current_time, double dt)
    {
        NB_OVERRIDE_PURE_NAME("onUpdateConstraintFunction", onUpdateConstraintFunction, current_time, dt);
    }

    void checkSizes(const char* hook) const
    {
        const auto& c = getConstraintFunction();
        const int n = getVariableSize();
        if (c.cols() != n)
            throw Error("constraint '" + getName() + "': after " + hook + ", C is " + shapeString(c.rows(), c.cols()) +
                        ", expected " + std::to_string(n) + " columns (the size of " +
                        optim::toString(getControlVariable()) +
                        "); size it in onResize with self.constraintFunction().resize(rows, self.getVariableSize())");
        // A bound is read as one (lower, upper) pair per column.
        if (isBound() && c.rows() != n)
            throw Error("constraint '" + getName() + "': isBound() is True but C is " +
                        shapeString(c.rows(), c.cols()) + ", expected " + shapeString(n, n) + " (the identity)");
    }
};

struct GenericConstraintPublicist : GenericConstraint {
    using GenericConstraint::constraintFunction;
    using GenericConstraint::onActivation;
    using GenericConstraint::onResize;
    using GenericConstraint::onUpdateConstraintFunction;
};

void bindCollisionConstraints(nb::module_& m)
{
    using constraint::CollisionAvoidanceConstraint;
    using constraint::Obstacle;
    using constraint::ObstacleAvoidanceConstraint;
    using constraint::SelfCollisionConstraint;
    using Pair = CollisionAvoidanceConstraint::BoundedPair;
    nb::class_<Pair>(m, "BoundedPair",
                     "A pair bounded at the last update: its shapes' indices, distance (m, negative when they "
                     "overlap), closest points and normal (world), rate d_dot (m/s) and bias of d_ddot.")
        .def_ro("first", &Pair::first)
        .def_ro("second", &Pair::second)
        .def_ro("distance", &Pair::distance)
        .def_ro("first_point", &Pair::first_point)
        .def_ro("second_point", &Pair::second_point)
        .def_ro("normal", &Pair::normal)
        .def_ro("rate", &Pair::rate)
        .def_ro("bias_acceleration", &Pair::bias_acceleration);

    nb::class_<CollisionAvoidanceConstraint, GenericConstraint>(
        m, "CollisionAvoidanceConstraint",
        "Distances between pairs of convex shapes kept above a minimum d_s by a velocity damper, "
        "d_dot >= -xi (d - d_s) / (d_i - d_s) below the influence distance d_i, held on the velocity at the end "
        "of the period (rows on the generalised acceleration, a fixed budget of them).")
        .def("setMinimumDistance", &CollisionAvoidanceConstraint::setMinimumDistance, "distance"_a)
        .def("getMinimumDistance", &CollisionAvoidanceConstraint::getMinimumDistance)
        .def("setInfluenceDistance", &CollisionAvoidanceConstraint::setInfluenceDistance, "distance"_a)
        .def("getInfluenceDistance", &CollisionAvoidanceConstraint::getInfluenceDistance)
        .def("setDamping", &CollisionAvoidanceConstraint::setDamping, "damping"_a)
        .def("getDamping", &CollisionAvoidanceConstraint::getDamping)
        .def("setExactAcceleration", &CollisionAvoidanceConstraint::setExactAcceleration, "exact"_a,
             "d_ddot's bias exact (two more distance queries per bounded pair) or to first order (default).")
        .def("isExactAcceleration", &CollisionAvoidanceConstraint::isExactAcceleration)
        .def("setMaximumRows", &CollisionAvoidanceConstraint::setMaximumRows, "rows"_a)
        .def("getMaximumRows", &CollisionAvoidanceConstraint::getMaximumRows)
        .def("getBoundedPairs", &CollisionAvoidanceConstraint::getBoundedPairs, nb::rv_policy::copy,
             "The pairs bounded at the last update, closest first.")
        .def("getSmallestDistance", &CollisionAvoidanceConstraint::getSmallestDistance,
             "The smallest distance queried at the last update (inf when no pair came near).")
        .def("getNumberOfPairs", &CollisionAvoidanceConstraint::getNumberOfPairs)
        .def("getNumberOfShapes", &CollisionAvoidanceConstraint::getNumberOfShapes)
        .def("getShapeName", &CollisionAvoidanceConstraint::getShapeName, "shape"_a)
        .def("getShapeFrame", &CollisionAvoidanceConstraint::getShapeFrame, "shape"_a,
             "The robot frame a shape is fixed to ('' for a world obstacle).")
        .def("getPairNames", &CollisionAvoidanceConstraint::getPairNames);

    nb::class_<SelfCollisionConstraint, CollisionAvoidanceConstraint>(
        m, "SelfCollisionConstraint",
        "The robot's links kept apart: every pair of its collision geometries on links neither adjacent nor "
        "disabled by an SRDF or removePair.")
        .def(nb::init<std::string>(), "name"_a)
        .def("setSrdf", &SelfCollisionConstraint::setSrdf, "srdf"_a)
        .def("getSrdf", &SelfCollisionConstraint::getSrdf)
        .def("removePair", &SelfCollisionConstraint::removePair, "link_a"_a, "link_b"_a)
        .def("getRemovedPairs", &SelfCollisionConstraint::getRemovedPairs)
        .def("setLinks", &SelfCollisionConstraint::setLinks, "links"_a,
             "Only the pairs with one of these links (names or wildcard patterns) are checked.")
        .def("getLinks", &SelfCollisionConstraint::getLinks)
        .def("getLinkPairs", &SelfCollisionConstraint::getLinkPairs,
             "The links of the pairs checked, one entry per pair.");

    nb::enum_<Obstacle::Shape>(m, "ObstacleShape")
        .value("Sphere", Obstacle::Shape::Sphere)
        .value("Box", Obstacle::Shape::Box)
        .value("Capsule", Obstacle::Shape::Capsule)
        .value("Cylinder", Obstacle::Shape::Cylinder)
        .value("Mesh", Obstacle::Shape::Mesh);
    nb::class_<Obstacle>(m, "Obstacle",
                         "A shape in the world: name, shape, size (sphere [r], box [x, y, z] sides, capsule and "
                         "cylinder [r, length] along z, mesh [sx, sy, sz] scale), mesh (a mesh's file), pose "
                         "(world_H_obstacle, 4x4) and velocity ([linear; angular] of its origin).")
        .def(nb::init<>())
        .def_rw("name", &Obstacle::name)
        .def_rw("shape", &Obstacle::shape)
        .def_rw("size", &Obstacle::size)
        .def_rw("mesh", &Obstacle::mesh)
        .def_rw("pose", &Obstacle::pose)
        .def_rw("velocity", &Obstacle::velocity);
    m.def("obstacleShapeFromString", &constraint::obstacleShapeFromString, "shape"_a);

    nb::class_<ObstacleAvoidanceConstraint, CollisionAvoidanceConstraint>(
        m, "ObstacleAvoidanceConstraint",
        "Chosen links (every link with a collision geometry by default) kept away from obstacles, whose poses "
        "may change every cycle.")
        .def(nb::init<std::string>(), "name"_a)
        .def("setLinks", &ObstacleAvoidanceConstraint::setLinks, "links"_a)
        .def("getLinks", &ObstacleAvoidanceConstraint::getLinks)
        .def("addObstacle", &ObstacleAvoidanceConstraint::addObstacle, "obstacle"_a)
        .def("getObstacles", &ObstacleAvoidanceConstraint::getObstacles, nb::rv_policy::copy)
        .def("setObstaclePose", &ObstacleAvoidanceConstraint::setObstaclePose, "name"_a, "pose"_a,
             "velocity"_a = math::Vector6d::Zero(),
             "Moves an obstacle; False (nothing changed) for an unknown name, a pose that is not a rigid "
             "transform or a velocity that is not finite.");
}

} // namespace

void bindConstraint(nb::module_& m)
{
    nb::class_<GenericConstraint, common::TaskBase, PyGenericConstraint>(
        m, "GenericConstraint",
        "A constraint is the double-bounded linear function lb <= C x <= ub on its control variable x (an "
        "equality where lb == ub); one whose C is the identity (isBound()) goes to the QP's variable bounds.\n\n"
        "To write a constraint in Python, subclass it, call super().__init__(name, variable), size C and the "
        "bounds in onResize(self) with self.constraintFunction().resize(rows, self.getVariableSize()) and fill "
        "them in onUpdateConstraintFunction(self, current_time, dt), e.g. self.constraintFunction().C()[:] = "
        "... (or setC / setBounds). A Python constraint is slower than a C++ one: the controller calls into "
        "Python every cycle. The controller keeps the Python object alive while it holds the constraint.")
        .def(nb::init<std::string, ControlVariable>(), "name"_a, "variable"_a)
        .def("getConstraintMatrix", &GenericConstraint::getConstraintMatrix, "C (a copy).")
        .def("getLowerBound", &GenericConstraint::getLowerBound, "lb (a copy).")
        .def("getUpperBound", &GenericConstraint::getUpperBound, "ub (a copy).")
        .def("getConstraintFunction", &GenericConstraint::getConstraintFunction, nb::rv_policy::copy,
             "A copy of the constraint's function; to write C and the bounds use constraintFunction().")
        .def("isBound", &GenericConstraint::isBound,
             "True when C is the identity on the control variable (a Python subclass may override it).")
        .def("makeSoft", &GenericConstraint::makeSoft, "weight"_a,
             "Lets the constraint be violated at the price 1/2 weight * violation^2 (weight finite, > 0): a "
             "slack variable per inequality row, the equality rows in the cost. RuntimeError for a bad weight "
             "or the equation of motion.")
        .def("makeHard", &GenericConstraint::makeHard, "The constraint must hold again.")
        .def("isSoft", &GenericConstraint::isSoft)
        .def("getSoftWeight", &GenericConstraint::getSoftWeight, "0 for a hard constraint.")
        .def("getViolation", &GenericConstraint::getViolation,
             "For a soft constraint, after a solve: how far C x lies outside [lb, ub], row by row (C x - ub "
             "above, C x - lb below, 0 inside); empty before.")
        .def("constraintFunction", &GenericConstraintPublicist::constraintFunction, nb::rv_policy::reference_internal,
             "The constraint's own ConstraintFunction, to size (in onResize) and fill (in "
             "onUpdateConstraintFunction) from a Python subclass; its C(), lowerBound() and upperBound() are "
             "writable views.")
        .def("onResize", &GenericConstraintPublicist::onResize,
             "Hook, called when the layout of X changes: size C and the bounds. Override it in a Python subclass.")
        .def("onActivation", &GenericConstraintPublicist::onActivation, "Hook, called on activate(). Optional.")
        .def("onUpdateConstraintFunction", &GenericConstraintPublicist::onUpdateConstraintFunction,
             "current_time"_a, "dt"_a,
             "Hook, called each cycle: fill C and the bounds at the robot's current state. Override it in a "
             "Python subclass.");

    nb::class_<JointBoundConstraint, GenericConstraint>(
        m, "JointBoundConstraint",
        "A constant box min <= x <= max on a per-joint control variable (one entry per degree of freedom); "
        "until setLimits the limits are the robot's defaults.")
        .def("setLimits", &JointBoundConstraint::setLimits, "min"_a, "max"_a,
             "One entry per degree of freedom, min <= max (RuntimeError otherwise).")
        .def("getMinLimit", &JointBoundConstraint::getMinLimit)
        .def("getMaxLimit", &JointBoundConstraint::getMaxLimit);

    nb::class_<JointTorqueLimitConstraint, JointBoundConstraint>(
        m, "JointTorqueLimitConstraint",
        "-tau_max <= tau_j <= tau_max (N.m or N), tau_max from the URDF's effort limits unless setLimits is "
        "called.")
        .def(nb::init<std::string>(), "name"_a);

    nb::class_<JointAccelerationLimitConstraint, JointBoundConstraint>(
        m, "JointAccelerationLimitConstraint",
        "min <= dnu_j <= max (rad/s^2 or m/s^2); infinite until setLimits is called (URDF has no acceleration "
        "limits).")
        .def(nb::init<std::string>(), "name"_a);

    using constraint::ViableJointLimitConstraint;
    nb::class_<ViableJointLimitConstraint, GenericConstraint>(
        m, "ViableJointLimitConstraint",
        "A joint position or velocity limit as bounds on this cycle's joint accelerations, within the "
        "acceleration capacity (setMaximumAcceleration, 10 by default).")
        .def("setLimits", &ViableJointLimitConstraint::setLimits, "min"_a, "max"_a)
        .def("getMinLimit", &ViableJointLimitConstraint::getMinLimit)
        .def("getMaxLimit", &ViableJointLimitConstraint::getMaxLimit)
        .def("setMaximumAcceleration",
             nb::overload_cast<const Eigen::VectorXd&>(&ViableJointLimitConstraint::setMaximumAcceleration),
             "acceleration"_a)
        .def("setMaximumAcceleration", nb::overload_cast<double>(&ViableJointLimitConstraint::setMaximumAcceleration),
             "acceleration"_a)
        .def("getMaximumAcceleration", &ViableJointLimitConstraint::getMaximumAcceleration);

    nb::class_<constraint::JointPositionLimitConstraint, ViableJointLimitConstraint>(
        m, "JointPositionLimitConstraint",
        "q_min <= q <= q_max (URDF by default) as viable acceleration bounds: the joint can always brake at its "
        "capacity A to a stop inside its limits (discrete-time viability, Del Prete 2018).")
        .def(nb::init<std::string>(), "name"_a);

    nb::class_<constraint::JointVelocityLimitConstraint, ViableJointLimitConstraint>(
        m, "JointVelocityLimitConstraint",
        "-v_max <= qdot + dt ddq <= v_max (URDF by default) as acceleration bounds, within the capacity A.")
        .def(nb::init<std::string>(), "name"_a);

    nb::class_<constraint::ContactExistenceConditionConstraint, GenericConstraint>(
        m, "ContactExistenceConditionConstraint",
        "A frame in contact does not accelerate: J dnu + dJ nu = -Kd J nu (6 rows on the generalised "
        "acceleration).")
        .def(nb::init<std::string>(), "name"_a)
        .def("setContactFrame", &constraint::ContactExistenceConditionConstraint::setContactFrame, "frame"_a)
        .def("getContactFrame", &constraint::ContactExistenceConditionConstraint::getContactFrame)
        .def("setExistenceDamping", &constraint::ContactExistenceConditionConstraint::setExistenceDamping, "kd"_a);

    nb::class_<constraint::LinearizedCoulombConstraint, GenericConstraint>(
        m, "LinearizedCoulombConstraint",
        "A friction pyramid of n faces inscribed in the cone of coefficient mu - margin, and f_min <= f_n <= "
        "f_max, on an external wrench of X (setExternalWrenchIndex).")
        .def(nb::init<std::string>(), "name"_a)
        .def("setContactFrame", &constraint::LinearizedCoulombConstraint::setContactFrame, "frame"_a)
        .def("setFrictionCoeff", &constraint::LinearizedCoulombConstraint::setFrictionCoeff, "mu"_a)
        .def("setNumberOfFaces", &constraint::LinearizedCoulombConstraint::setNumberOfFaces, "faces"_a)
        .def("setMargin", &constraint::LinearizedCoulombConstraint::setMargin, "margin"_a)
        .def("setConeOrientation", &constraint::LinearizedCoulombConstraint::setConeOrientation, "rotation"_a)
        .def("setNormalForceLimits", &constraint::LinearizedCoulombConstraint::setNormalForceLimits, "f_min"_a,
             "f_max"_a);

    using constraint::FrictionContact;
    nb::class_<FrictionContact, GenericConstraint>(
        m, "FrictionContact",
        "What every contact is made of: one external wrench w = [f; tau] (world axes, at the contact point) in X, the "
        "frame (or its origin) not accelerating (J dnu + dJ nu = -Kd J nu), a linearised friction pyramid and "
        "normal force bounds, ramped on activation and deactivation.")
        .def("setContactFrame", &FrictionContact::setContactFrame, "frame"_a)
        .def("getContactFrame", &FrictionContact::getContactFrame)
        .def("setFrictionCoeff", &FrictionContact::setFrictionCoeff, "mu"_a)
        .def("setNumberOfFaces", &FrictionContact::setNumberOfFaces, "faces"_a)
        .def("setMargin", &FrictionContact::setMargin, "margin"_a)
        .def("setConeOrientation", &FrictionContact::setConeOrientation, "rotation"_a)
        .def("setNormalForceLimits", &FrictionContact::setNormalForceLimits, "f_min"_a, "f_max"_a)
        .def("setExistenceDamping", &FrictionContact::setExistenceDamping, "kd"_a)
        .def("getWrench", &FrictionContact::getWrench, "The wrench of the last solution (a copy).")
        .def("getContactPosition", &FrictionContact::getContactPosition,
             "The contact point in the world (the frame's origin for a Contact).");

    nb::class_<constraint::Contact, FrictionContact>(
        m, "Contact",
        "A surface contact at a frame (a sole): the frame does not accelerate, the force stays in the friction "
        "pyramid and the centre of pressure in the sole rectangle.")
        .def(nb::init<std::string>(), "name"_a)
        .def("setContactRectangle", &constraint::Contact::setContactRectangle, "x_min"_a, "x_max"_a, "y_min"_a,
             "y_max"_a)
        .def("getContactRectangle", &constraint::Contact::getContactRectangle,
             "[x_min, x_max, y_min, y_max] in the contact frame (infinite sides: no rectangle set).");

    nb::class_<constraint::PointContact, FrictionContact>(
        m, "PointContact",
        "A point contact at a frame (a ball foot): a force and no torque, the point not accelerating (its "
        "orientation free), the force in the friction pyramid.")
        .def(nb::init<std::string>(), "name"_a)
        .def("getForce", &constraint::PointContact::getForce, "The force of the last solution (world axes).")
        .def("setFootRadius", &constraint::PointContact::setFootRadius, "radius"_a,
             "The foot is a ball of this radius about the frame's origin: the contact is at its lowest point "
             "along the cone's normal, where the force acts, and the ball rolls without slipping.")
        .def("getFootRadius", &constraint::PointContact::getFootRadius);

    bindCollisionConstraints(m);

    nb::class_<constraint::FloatingBaseNotActuatedConstraint, GenericConstraint>(
        m, "FloatingBaseNotActuatedConstraint",
        "tau_fb = 0: the floating base has no actuator (6 equality rows on a floating base, none on a fixed one); "
        "every controller holds one.")
        .def(nb::init<std::string>(), "name"_a = "FloatingBaseNotActuated");

    nb::class_<DynamicsEquationConstraint, GenericConstraint>(
        m, "DynamicsEquationConstraint",
        "The equation of motion as an equality on X: [-M  S_tau  J_0' ... J_n'] X = C + G, i.e. M dnu + C + G = "
        "S_tau tau + sum_i J_i' w_i. Also usable alone: loadRobotModel(urdf), setGravity(g), update().")
        .def(nb::init<std::string>(), "name"_a = "DynamicsEquation")
        .def("loadRobotModel", &DynamicsEquationConstraint::loadRobotModel, "urdf_url"_a,
             "base"_a = robot::BaseType::Fixed,
             "Standalone use: loads its own robot (and a layout of X without wrenches).")
        .def("setGravity", &DynamicsEquationConstraint::setGravity, "gravity"_a)
        .def("update", &DynamicsEquationConstraint::update, "current_time"_a = 0.0, "dt"_a = 0.0,
             "Recomputes the equation at the robot's current state.");
}

} // namespace orca::python
