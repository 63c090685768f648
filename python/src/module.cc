// The extension orca._orca: one submodule per C++ namespace, re-exported by
// the orca Python package (orca.math, orca.robot, ...).
#include "bindings.h"

#include <string>

namespace nb = nanobind;

NB_MODULE(_orca, m)
{
    m.doc() = "ORCA whole-body controller (C++ core)";
    m.attr("__version__") = "0.1.0";
    // orca::Error is a std::runtime_error: nanobind raises it as RuntimeError
    // with its message, which names the object, the key and what was expected.

    auto math = m.def_submodule("math", "Affine functions of the optimisation vector and SE(3) error helpers");
    auto robot = m.def_submodule("robot", "Robot models: URDF loading, state, kinematics and dynamics");
    auto optim = m.def_submodule(
        "optim", "The optimisation vector's layout, the QP, its solvers and the whole-body Controller");
    auto common = m.def_submodule("common", "Lifecycle shared by tasks and constraints, PID servo controllers");
    auto task = m.def_submodule("task", "Tasks: weighted euclidean distances w * ||E x + f||^2 on the QP variables");
    auto constraint = m.def_submodule("constraint", "Constraints: lb <= C x <= ub on the QP variables");
    auto trajectory = m.def_submodule("trajectory", "Reference generators (min-jerk)");
    auto locomotion =
        m.def_submodule("locomotion", "Walking: footstep plans, the walk's schedule, the CoM pattern, swing trajectories");
    auto runtime = m.def_submodule("runtime", "The real-time loop, the robot interface and a simulated robot");

    // The classes report the public module they are used from
    // (orca.task.CartesianTask, not orca._orca.task.CartesianTask), in
    // signatures, help() and pickling, which finds them there too since
    // python/orca/<module>.py re-exports them.
    for (auto* sub : {&math, &robot, &optim, &common, &task, &constraint, &trajectory, &locomotion, &runtime}) {
        const std::string name = nb::cast<std::string>(sub->attr("__name__"));
        sub->attr("__name__") = "orca." + name.substr(name.rfind('.') + 1);
    }

    // Order matters: TaskBase (common) before the tasks and constraints
    // deriving from it, the optim enums before the defaults that use them.
    orca::python::bindMath(math);
    orca::python::bindRobot(robot);
    orca::python::bindOptim(optim);
    orca::python::bindCommon(common);
    orca::python::bindTask(task);
    orca::python::bindConstraint(constraint);
    // The registry's creators return tasks and constraints: bound after them.
    orca::python::bindConfiguration(common);
    orca::python::bindTrajectory(trajectory);
    orca::python::bindLocomotion(locomotion);
    orca::python::bindRuntime(runtime);
}
