// orca.common: the lifecycle tasks and constraints share, and the PID servos.
#include "bindings.h"

namespace orca::python {

using common::CartesianAccelerationPID;
using common::PIDController;
using common::TaskBase;
using common::TaskState;
using namespace nb::literals;

void bindCommon(nb::module_& m)
{
    nb::enum_<TaskState>(m, "TaskState",
                         "Lifecycle of a task or a constraint: Init until first activated, Activating / "
                         "Deactivating while the weight ramps.")
        .value("Init", TaskState::Init)
        .value("Activating", TaskState::Activating)
        .value("Activated", TaskState::Activated)
        .value("Deactivating", TaskState::Deactivating)
        .value("Deactivated", TaskState::Deactivated)
        .value("Error", TaskState::Error)
        .def("__str__", [](TaskState s) { return common::toString(s); });
    m.def("toString", &common::toString, "state"_a);

    // Scalar overloads first: nanobind tries overloads in order, and a
    // Python number must not be taken for a vector.
    nb::class_<PIDController>(
        m, "PIDController",
        "u = Kp e + Ki integral(e dt) + Kd e_dot, per axis, with the integral clamped to +-windup_limit; the "
        "caller gives e_dot. A scalar gain applies to every axis.")
        .def(nb::init<int>(), "dimension"_a = 0)
        .def("resize", &PIDController::resize, "dimension"_a)
        .def("size", &PIDController::size)
        .def("setProportionalGain", nb::overload_cast<double>(&PIDController::setProportionalGain), "kp"_a)
        .def("setProportionalGain", nb::overload_cast<const Eigen::VectorXd&>(&PIDController::setProportionalGain),
             "kp"_a)
        .def("setDerivativeGain", nb::overload_cast<double>(&PIDController::setDerivativeGain), "kd"_a)
        .def("setDerivativeGain", nb::overload_cast<const Eigen::VectorXd&>(&PIDController::setDerivativeGain),
             "kd"_a)
        .def("setIntegralGain", nb::overload_cast<double>(&PIDController::setIntegralGain), "ki"_a)
        .def("setIntegralGain", nb::overload_cast<const Eigen::VectorXd&>(&PIDController::setIntegralGain), "ki"_a)
        .def("setWindupLimit", nb::overload_cast<double>(&PIDController::setWindupLimit), "limit"_a)
        .def("setWindupLimit", nb::overload_cast<const Eigen::VectorXd&>(&PIDController::setWindupLimit),
             "limit"_a)
        .def("getProportionalGain", &PIDController::getProportionalGain)
        .def("getDerivativeGain", &PIDController::getDerivativeGain)
        .def("getIntegralGain", &PIDController::getIntegralGain)
        .def("getWindupLimit", &PIDController::getWindupLimit)
        .def("computeCommand", &PIDController::computeCommand, "error"_a, "error_derivative"_a, "dt"_a,
             "One step; returns the command (a copy).")
        .def("getCommand", &PIDController::getCommand)
        .def("reset", &PIDController::reset);

    nb::class_<CartesianAccelerationPID>(
        m, "CartesianAccelerationPID",
        "Desired acceleration of a control frame from a pose reference: a_des = a_ff + Kp e + Kd (v_des - v) + "
        "Ki integral(e), e = [p_des - p ; log3(R_des R')], 6-D [linear; angular] at the frame origin in world "
        "axes. The reference is given in the base frame (world when none is set).")
        .def(nb::init<std::string>(), "name"_a)
        .def("getName", &CartesianAccelerationPID::getName)
        .def("setRobotModel", &CartesianAccelerationPID::setRobotModel, "robot"_a,
             "Given by the CartesianTask it serves when the task is added to a controller.")
        .def("setControlFrame", &CartesianAccelerationPID::setControlFrame, "frame"_a)
        .def("getControlFrame", &CartesianAccelerationPID::getControlFrame)
        .def("setBaseFrame", &CartesianAccelerationPID::setBaseFrame, "frame"_a,
             "Frame the reference is expressed in; empty means the world.")
        .def("getBaseFrame", &CartesianAccelerationPID::getBaseFrame)
        .def("pid", &CartesianAccelerationPID::pid, "The 6-D PID (shared: setting its gains changes this servo).")
        .def("setDesired", &CartesianAccelerationPID::setDesired, "pose"_a, "velocity"_a, "acceleration"_a,
             "Pose as base_H_desired (4x4), twist and acceleration [linear; angular].")
        .def("setDesiredPose", &CartesianAccelerationPID::setDesiredPose, "pose"_a)
        .def("setDesiredToCurrentPose", &CartesianAccelerationPID::setDesiredToCurrentPose,
             "Sets the reference to the control frame's current pose, at rest.")
        .def("resolveFrames", &CartesianAccelerationPID::resolveFrames,
             "Checks the frames against the robot (RuntimeError for an unknown one).")
        .def("getControlFrameIndex", &CartesianAccelerationPID::getControlFrameIndex)
        .def("computeCommand", &CartesianAccelerationPID::computeCommand, "dt"_a,
             "One cycle at the robot's current state; returns a_des (a copy).")
        .def("getCommand", &CartesianAccelerationPID::getCommand)
        .def("getPoseError", &CartesianAccelerationPID::getPoseError)
        .def("getDesiredPoseInWorld", &CartesianAccelerationPID::getDesiredPoseInWorld);

    // Abstract: only its subclasses (orca.task.GenericTask,
    // orca.constraint.GenericConstraint) are constructed.
    nb::class_<TaskBase>(
        m, "TaskBase",
        "What tasks and constraints share: a name, the robot and the layout of X they are written on, the "
        "control variable (the columns of X they touch) and the lifecycle (activate / deactivate ramp the "
        "weight over setRampDuration seconds).")
        .def("getName", &TaskBase::getName)
        .def("getControlVariable", &TaskBase::getControlVariable)
        .def("setRobotModel", &TaskBase::setRobotModel, "robot"_a, "Given by the controller when added to it.")
        .def("setControlVariableMapping", &TaskBase::setControlVariableMapping, "mapping"_a,
             "Given by the controller when added to it.")
        .def("hasRobotModel", &TaskBase::hasRobotModel)
        .def("getRobotModel", &TaskBase::getRobotModel, "The robot, or None before it is added to a controller.")
        .def(
            "robot",
            [](const TaskBase& t) {
                t.robot(); // raises the C++ error naming the object when there is none
                return t.getRobotModel();
            },
            "The robot (RuntimeError before the object is added to a controller).")
        .def("mapping", &TaskBase::mapping, nb::rv_policy::copy,
             "A copy of the layout of X (RuntimeError before the object is added to a controller).")
        .def("getSegments", &TaskBase::getSegments, "Columns of X occupied by the control variable.")
        .def("getVariableSize", &TaskBase::getVariableSize, "Total number of columns of the control variable.")
        .def("setCompositeVariables", &TaskBase::setCompositeVariables, "parts"_a,
             "For ControlVariable.Composite: the parts, in the column order of E / C.")
        .def("setExternalWrenchIndex", &TaskBase::setExternalWrenchIndex, "index"_a)
        .def("getExternalWrenchIndex", &TaskBase::getExternalWrenchIndex)
        .def("activate", &TaskBase::activate, "Starts the activation ramp; False when already active.")
        .def("deactivate", &TaskBase::deactivate, "Starts the deactivation ramp; False when not active.")
        .def("getState", &TaskBase::getState)
        .def("isActive", &TaskBase::isActive, "True while ramping or activated.")
        .def("setRampDuration", &TaskBase::setRampDuration, "seconds"_a)
        .def("getRampDuration", &TaskBase::getRampDuration)
        .def("getRampFactor", &TaskBase::getRampFactor, "0 when inactive, 1 when activated, in between while ramping.")
        .def("onActivationCallback", &TaskBase::onActivationCallback, "callback"_a,
             "Called by activate() when it is accepted.")
        .def("onActivatedCallback", &TaskBase::onActivatedCallback, "callback"_a,
             "Called when the activation ramp reaches 1.")
        .def("onDeactivationCallback", &TaskBase::onDeactivationCallback, "callback"_a,
             "Called by deactivate() when it is accepted.")
        .def("onDeactivatedCallback", &TaskBase::onDeactivatedCallback, "callback"_a,
             "Called when the deactivation ramp reaches 0.")
        .def("onComputeBeginCallback", &TaskBase::onComputeBeginCallback, "callback"_a,
             "callback(current_time, dt) before each cycle's computation.")
        .def("onComputeEndCallback", &TaskBase::onComputeEndCallback, "callback"_a,
             "callback(current_time, dt) after each cycle's computation.")
        .def("update", &TaskBase::update, "current_time"_a, "dt"_a,
             "One cycle: advances the ramp by dt and recomputes the function at the robot's current state.")
        .def("resize", &TaskBase::resize, "Re-reads sizes from the robot and the layout (calls onResize).");
}

} // namespace orca::python
