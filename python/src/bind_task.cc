// orca.task: GenericTask (subclassable from Python) and the concrete tasks.
#include "bindings.h"

namespace orca::python {

using optim::ControlVariable;
using task::CartesianTask;
using task::GenericTask;
using task::JointAccelerationTask;
using task::RegularisationTask;
using namespace nb::literals;

namespace {

/// Forwards the hooks to a Python subclass. Python code can size E to
/// anything, and Problem::build embeds E without checking (the C++ tasks are
/// trusted), so the sizes are checked here after each Python hook: a wrong
/// size raises instead of writing out of bounds.
class PyGenericTask : public GenericTask {
public:
    NB_TRAMPOLINE(GenericTask);

    void onResize() override
    {
        callOnResize();
        checkSizes("onResize");
    }
    void onActivation() override { NB_OVERRIDE(onActivation); }
    void onUpdateAffineFunction(double current_time, double dt) override
    {
        callOnUpdateAffineFunction(current_time, dt);
        checkSizes("onUpdateAffineFunction");
    }

private:
    void callOnResize() { NB_OVERRIDE_PURE_NAME("onResize", onResize); }
    void callOnUpdateAffineFunction(double current_time, double dt)
    {
        NB_OVERRIDE_PURE_NAME("onUpdateAffineFunction", onUpdateAffineFunction, current_time, dt);
    }

    void checkSizes(const char* hook) const
    {
        const auto& norm = getEuclidianNorm();
        if (norm.cols() != getVariableSize())
            throw Error("task '" + getName() + "': after " + hook + ", E is " + shapeString(norm.rows(), norm.cols()) +
                        ", expected " + std::to_string(getVariableSize()) + " columns (the size of " +
                        optim::toString(getControlVariable()) +
                        "); size it in onResize with self.euclidianNorm().resize(rows, self.getVariableSize())");
    }
};

/// Exposes the protected accessors and hooks so they can be bound; the
/// member pointers still have GenericTask / TaskBase as their class.
struct GenericTaskPublicist : GenericTask {
    using GenericTask::euclidianNorm;
    using GenericTask::onActivation;
    using GenericTask::onResize;
    using GenericTask::onUpdateAffineFunction;
};

/// The variables RegularisationTask is instantiated for (see RegularisationTask.h).
#define ORCA_REGULARISED_VARIABLES(F)                                                                                  \
    F(X)                                                                                                               \
    F(GeneralisedAcceleration)                                                                                         \
    F(FloatingBaseAcceleration)                                                                                        \
    F(JointAcceleration)                                                                                               \
    F(GeneralisedTorque)                                                                                               \
    F(FloatingBaseWrench)                                                                                              \
    F(JointTorque)                                                                                                     \
    F(ExternalWrench)                                                                                                  \
    F(ExternalWrenches)

std::shared_ptr<GenericTask> makeRegularisationTask(const std::string& name, ControlVariable variable)
{
    switch (variable) {
#define ORCA_MAKE_REGULARISATION(V)                                                                                    \
    case ControlVariable::V: return std::make_shared<RegularisationTask<ControlVariable::V>>(name);
        ORCA_REGULARISED_VARIABLES(ORCA_MAKE_REGULARISATION)
#undef ORCA_MAKE_REGULARISATION
    default: break;
    }
    std::string supported;
#define ORCA_LIST_REGULARISATION(V) supported += std::string(supported.empty() ? "" : ", ") + #V;
    ORCA_REGULARISED_VARIABLES(ORCA_LIST_REGULARISATION)
#undef ORCA_LIST_REGULARISATION
    throw Error("RegularisationTask '" + name + "': no regularisation on " + optim::toString(variable) +
                "; expected one of " + supported);
}

} // namespace

void bindTask(nb::module_& m)
{
    nb::class_<GenericTask, common::TaskBase, PyGenericTask>(
        m, "GenericTask",
        "A task is the weighted distance w * ||E x + f||^2_W on its control variable x; it adds H += w E' W E, "
        "g += w E' W f to the QP (embedded in X's columns), w being the weight times the lifecycle ramp.\n\n"
        "To write a task in Python, subclass it, call super().__init__(name, variable), size E and f in "
        "onResize(self) with self.euclidianNorm().resize(rows, self.getVariableSize()) and fill them in "
        "onUpdateAffineFunction(self, current_time, dt), e.g. self.euclidianNorm().E()[:] = ... (or setE / "
        "setf). onActivation(self) is optional. A Python task is slower than a C++ one: the controller calls "
        "into Python every cycle. The controller keeps the Python object alive while it holds the task.")
        .def(nb::init<std::string, ControlVariable>(), "name"_a, "variable"_a)
        .def("setWeight", &GenericTask::setWeight, "weight"_a, "Non-negative weight w (1 by default).")
        .def("getWeight", &GenericTask::getWeight)
        .def("getEffectiveWeight", &GenericTask::getEffectiveWeight, "w times the ramp factor.")
        .def("setNormWeights", &GenericTask::setNormWeights, "weights"_a, "Per-row weights W of the norm.")
        .def("setPriorityLevel", &GenericTask::setPriorityLevel, "level"_a,
             "0 is the highest priority (used by MultiLevelWeighted).")
        .def("getPriorityLevel", &GenericTask::getPriorityLevel)
        .def("getE", &GenericTask::getE, "E of the last update (a copy).")
        .def("getf", &GenericTask::getf, "f of the last update (a copy).")
        .def("getEuclidianNorm", &GenericTask::getEuclidianNorm, nb::rv_policy::copy,
             "A copy of the task's norm function; to write E and f use euclidianNorm().")
        .def("euclidianNorm", &GenericTaskPublicist::euclidianNorm, nb::rv_policy::reference_internal,
             "The task's own WeightedEuclidianNormFunction, to size (in onResize) and fill (in "
             "onUpdateAffineFunction) from a Python subclass; its E() and f() are writable views.")
        .def("onResize", &GenericTaskPublicist::onResize,
             "Hook, called when the layout of X changes: size E and f. Override it in a Python subclass.")
        .def("onActivation", &GenericTaskPublicist::onActivation,
             "Hook, called on activate(): resolve frames, read the starting state. Optional.")
        .def("onUpdateAffineFunction", &GenericTaskPublicist::onUpdateAffineFunction, "current_time"_a, "dt"_a,
             "Hook, called each cycle: fill E and f at the robot's current state. Override it in a Python "
             "subclass.");

    nb::class_<CartesianTask, GenericTask>(
        m, "CartesianTask",
        "Tracks a desired acceleration of a frame given by its servo: min ||J dnu + dJ nu - a_des||^2, i.e. "
        "E = J, f = dJ nu - a_des, on the generalised acceleration (a_des from a CartesianAccelerationPID).")
        .def(nb::init<std::string>(), "name"_a)
        .def("setServoController", &CartesianTask::setServoController, "servo"_a,
             "The orca.common.CartesianAccelerationPID giving a_des (shared: changing it changes the task).")
        .def("servoController", &CartesianTask::servoController)
        .def("setSelection", &CartesianTask::setSelection, "selection"_a,
             "One entry per axis [x y z rx ry rz]: 1 keeps it, 0 leaves it free (E and f keep the selected rows).")
        .def("getSelection", &CartesianTask::getSelection);

    nb::class_<JointAccelerationTask, GenericTask>(
        m, "JointAccelerationTask",
        "Posture: min ||dnu_j - a_des||^2, a_des = qdd_des + Kp (q_des - q) + Kd (qd_des - qd), i.e. E = I, "
        "f = -a_des on the joint acceleration. Until setDesired, the posture at activation is held.")
        .def(nb::init<std::string>(), "name"_a)
        .def("pid", &JointAccelerationTask::pid, "The joint-space PID (shared: setting its gains changes the task).")
        .def("setDesired", &JointAccelerationTask::setDesired, "joint_pos"_a, "joint_vel"_a, "joint_acc"_a,
             "q_des, qd_des, qdd_des: one entry per degree of freedom (RuntimeError otherwise).")
        .def("getDesiredAcceleration", &JointAccelerationTask::getDesiredAcceleration,
             "a_des of the last update (a copy).");

    nb::class_<task::CoMTask, GenericTask>(
        m, "CoMTask",
        "Centre of mass: min ||Jcom dnu + dJcom nu - a_des||^2, a_des = a_ff + Kp (c_des - c) + Kd (v_des - v) "
        "(world axes). Until setDesired, the CoM at activation is held.")
        .def(nb::init<std::string>(), "name"_a)
        .def("pid", &task::CoMTask::pid, "The 3-D PID (shared: setting its gains changes the task).")
        .def("setDesired", &task::CoMTask::setDesired, "position"_a, "velocity"_a, "acceleration"_a)
        .def("getDesiredPosition", &task::CoMTask::getDesiredPosition)
        .def("getDesiredAcceleration", &task::CoMTask::getDesiredAcceleration, "a_des of the last update.")
        .def("getPositionError", &task::CoMTask::getPositionError, "c_des - c at the last update.");

    nb::class_<task::WrenchTask, GenericTask>(
        m, "WrenchTask",
        "A desired wrench at a frame: owns a wrench w of X (world axes, frame origin, exerted by the environment "
        "on the robot) and asks min ||w - w_cmd||^2, w_cmd = w_des + Kp e + Ki integral(e), e = w_des - "
        "w_measured.")
        .def(nb::init<std::string>(), "name"_a)
        .def("setFrame", &task::WrenchTask::setFrame, "frame"_a)
        .def("getFrame", &task::WrenchTask::getFrame)
        .def("pid", &task::WrenchTask::pid, "The 6-D PID on the wrench error (shared).")
        .def("setDesired", &task::WrenchTask::setDesired, "wrench"_a)
        .def("getDesired", &task::WrenchTask::getDesired)
        .def("setCurrentWrench", &task::WrenchTask::setCurrentWrench, "wrench"_a,
             "The measured wrench (same convention); a non-finite one is ignored.")
        .def("getCommand", &task::WrenchTask::getCommand, "w_cmd of the last update.")
        .def("getWrench", &task::WrenchTask::getWrench, "The wrench of the last solution.");

    nb::class_<task::AngularMomentumTask, GenericTask>(
        m, "AngularMomentumTask",
        "Centroidal angular momentum: min ||Ag_L dnu + dAg_L nu - L_dot_des||^2, L_dot_des = L_dot_ref + "
        "Kp (L_ref - L); the reference is 0 by default (damps the whole-body rotation).")
        .def(nb::init<std::string>(), "name"_a)
        .def("pid", &task::AngularMomentumTask::pid, "The 3-D PID on the momentum error (shared).")
        .def("setDesired", &task::AngularMomentumTask::setDesired, "momentum"_a, "momentum_rate"_a)
        .def("getDesiredRate", &task::AngularMomentumTask::getDesiredRate, "L_dot_des of the last update.");

    nb::class_<task::JointTorqueTask, GenericTask>(
        m, "JointTorqueTask", "min ||tau_j - tau_des||^2 (E = I, f = -tau_des on the joint torques).")
        .def(nb::init<std::string>(), "name"_a)
        .def("setDesired", &task::JointTorqueTask::setDesired, "torque"_a, "One entry per degree of freedom.")
        .def("getDesired", &task::JointTorqueTask::getDesired);

    // RegularisationTask<V> is a template: each instantiation is a hidden
    // class (so getTasks() returns objects of their real type), built through
    // the function RegularisationTask(name, variable).
#define ORCA_BIND_REGULARISATION(V)                                                                                    \
    nb::class_<RegularisationTask<ControlVariable::V>, GenericTask>(                                                  \
        m, "_RegularisationTask_" #V, "min ||x||^2 on ControlVariable." #V " (E = I, f = 0).")                        \
        .def(nb::init<std::string>(), "name"_a);
    ORCA_REGULARISED_VARIABLES(ORCA_BIND_REGULARISATION)
#undef ORCA_BIND_REGULARISATION

    m.def("RegularisationTask", &makeRegularisationTask, "name"_a, "variable"_a = ControlVariable::X,
          "Keeps a control variable small: min ||x||^2, E = I, f = 0 (C++ RegularisationTask<variable>). Add "
          "one, e.g. on JointTorque, to shape the solution; the controller already has one on X with weight "
          "1e-8.");
}

} // namespace orca::python
