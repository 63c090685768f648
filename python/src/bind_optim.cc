// orca.optim: the layout of X, the QP, its solvers and the Controller.
#include "bindings.h"

namespace orca::python {

using namespace optim;
using namespace nb::literals;

namespace {

/// Lets Python's garbage collector see the tasks and constraints written in
/// Python that the controller owns. Without it, a cycle going through the
/// controller (a task keeping a reference to the controller, or a module's
/// globals holding the controller and the task's class) can never be
/// collected. Only references the controller owns exclusively are reported:
/// a shared pointer made by nanobind from a Python object owns one reference
/// to it (its py_deleter), and it is the controller's alone when use_count()
/// is 1; visiting anything else would let the collector free live objects.
int controllerTraverse(PyObject* self, visitproc visit, void* arg)
{
    Py_VISIT(Py_TYPE(self));
    if (!nb::inst_ready(self))
        return 0;
    const auto* controller = nb::inst_ptr<Controller>(self);
    const auto visitOwned = [&](const auto& objects) {
        for (const auto& object : objects) {
            if (object.use_count() != 1)
                continue;
            if (const auto* owner = std::get_deleter<nb::detail::py_deleter>(object))
                Py_VISIT(owner->o);
        }
        return 0;
    };
    if (int result = visitOwned(controller->getTasks()))
        return result;
    return visitOwned(controller->getConstraints());
}

PyType_Slot controller_slots[] = {{Py_tp_traverse, reinterpret_cast<void*>(controllerTraverse)}, {0, nullptr}};

} // namespace

void bindOptim(nb::module_& m)
{
    // __str__ gives the C++ toString() ("JointAcceleration"), so messages
    // built in Python read like the C++ ones; repr stays the Python enum's.
    nb::enum_<ControlVariable>(
        m, "ControlVariable",
        "The parts of X = [dnu_fb (6) ; dnu_j (ndof) ; tau_fb (6) ; tau_j (ndof) ; w_0 (6) ... w_n (6)] a task or "
        "a constraint can be written on. (`None` is a Python keyword: spell it ControlVariable['None'].)")
        .value("X", ControlVariable::X, "the whole vector")
        .value("GeneralisedAcceleration", ControlVariable::GeneralisedAcceleration, "[dnu_fb ; dnu_j]")
        .value("FloatingBaseAcceleration", ControlVariable::FloatingBaseAcceleration,
               "dnu_fb (size 0 on a fixed base)")
        .value("JointAcceleration", ControlVariable::JointAcceleration, "dnu_j")
        .value("GeneralisedTorque", ControlVariable::GeneralisedTorque, "[tau_fb ; tau_j]")
        .value("FloatingBaseWrench", ControlVariable::FloatingBaseWrench, "tau_fb (size 0 on a fixed base)")
        .value("JointTorque", ControlVariable::JointTorque, "tau_j")
        .value("ExternalWrench", ControlVariable::ExternalWrench, "one w_i, the one owned by the task or contact")
        .value("ExternalWrenches", ControlVariable::ExternalWrenches, "[w_0 ; ... ; w_n]")
        .value("Composite", ControlVariable::Composite, "several of the above, concatenated in a given order")
        .value("None", ControlVariable::None, "nothing (size 0)")
        .def("__str__", [](ControlVariable v) { return toString(v); });

    nb::enum_<QPSolverImplType>(m, "QPSolverImplType", "QP solver backends, all behind optim.QPSolver.")
        .value("proxqp", QPSolverImplType::proxqp)
        .value("eiquadprog", QPSolverImplType::eiquadprog)
        .value("qpOASES", QPSolverImplType::qpOASES)
        .value("daqp", QPSolverImplType::daqp)
        .def("__str__", [](QPSolverImplType v) { return toString(v); });

    nb::enum_<ResolutionStrategy>(
        m, "ResolutionStrategy",
        "How tasks are combined: OneLevelWeighted (one QP, weighted sum), MultiLevelWeighted (strict priority "
        "levels), Generalized (continuous pairwise priorities).")
        .value("OneLevelWeighted", ResolutionStrategy::OneLevelWeighted)
        .value("MultiLevelWeighted", ResolutionStrategy::MultiLevelWeighted)
        .value("Generalized", ResolutionStrategy::Generalized)
        .def("__str__", [](ResolutionStrategy v) { return toString(v); });

    nb::class_<FallbackPolicy>(m, "FallbackPolicy",
                               "After a failed cycle: the last valid command held for hold_cycles cycles, then "
                               "the safe command g(q) - joint_damping * dq.")
        .def(nb::init<>())
        .def(
            "__init__",
            [](FallbackPolicy* self, int hold_cycles, double joint_damping) {
                new (self) FallbackPolicy{hold_cycles, joint_damping};
            },
            "hold_cycles"_a, "joint_damping"_a = 0.0)
        .def_rw("hold_cycles", &FallbackPolicy::hold_cycles)
        .def_rw("joint_damping", &FallbackPolicy::joint_damping);

    nb::enum_<CommandSource>(m, "CommandSource", "Where the last torque command came from.")
        .value("NoCommand", CommandSource::NoCommand, "no command yet (zero torques)")
        .value("Solution", CommandSource::Solution)
        .value("HeldCommand", CommandSource::HeldCommand, "the last valid command, held after a failure")
        .value("SafeCommand", CommandSource::SafeCommand, "gravity compensation and damping")
        .def("__str__", [](CommandSource v) { return toString(v); });

    nb::enum_<CommandMode>(m, "CommandMode",
                           "What the drives get: Torque; JointImpedance (q_des, dq_des from the measured state, "
                           "tau_ff so that the drive applies the torque command there); JointPosition and "
                           "JointVelocity (integrated commands within the limits and the maximum step).")
        .value("Torque", CommandMode::Torque)
        .value("JointImpedance", CommandMode::JointImpedance)
        .value("JointPosition", CommandMode::JointPosition)
        .value("JointVelocity", CommandMode::JointVelocity)
        .def("__str__", [](CommandMode v) { return toString(v); });

    nb::enum_<ReturnCode>(m, "ReturnCode", "Outcome of one control cycle.")
        .value("Success", ReturnCode::Success)
        .value("NotSolvedYet", ReturnCode::NotSolvedYet, "update() has not run")
        .value("PrimalInfeasible", ReturnCode::PrimalInfeasible, "the constraints cannot all hold")
        .value("DualInfeasible", ReturnCode::DualInfeasible, "the cost is unbounded below")
        .value("MaxIterationsReached", ReturnCode::MaxIterationsReached,
               "the solver stopped at its iteration budget before converging")
        .value("TimeBudgetExceeded", ReturnCode::TimeBudgetExceeded,
               "the solve took longer than the solver's time budget")
        .value("InvalidInput", ReturnCode::InvalidInput, "the robot state held a NaN or an infinity")
        .value("NumericalFailure", ReturnCode::NumericalFailure,
               "the solver returned a non-finite or unusable result")
        .value("TaskFailure", ReturnCode::TaskFailure,
               "a task or constraint raised while updating (e.g. one written in Python); see getErrorMessage()")
        .def("__str__", [](ReturnCode v) { return toString(v); });

    m.def("toString", nb::overload_cast<ControlVariable>(&toString), "value"_a);
    m.def("toString", nb::overload_cast<QPSolverImplType>(&toString), "value"_a);
    m.def("toString", nb::overload_cast<ResolutionStrategy>(&toString), "value"_a);
    m.def("toString", nb::overload_cast<ReturnCode>(&toString), "value"_a);

    nb::class_<Segment>(m, "Segment", "A contiguous run of columns of X: [start, start + size).")
        .def(nb::init<>())
        .def(
            "__init__", [](Segment* s, int start, int size) { new (s) Segment{start, size}; }, "start"_a, "size"_a)
        .def_rw("start", &Segment::start)
        .def_rw("size", &Segment::size)
        .def("__eq__", [](const Segment& a, const Segment& b) { return a.start == b.start && a.size == b.size; })
        .def("__repr__", [](const Segment& s) {
            return "Segment(start=" + std::to_string(s.start) + ", size=" + std::to_string(s.size) + ")";
        });

    nb::class_<ControlVariableMapping>(
        m, "ControlVariableMapping",
        "Where each control variable sits in X = [dnu_fb (nfb) ; dnu_j (ndof) ; tau_fb (nfb) ; tau_j (ndof) ; "
        "w_0 (6) ... w_n (6)], nfb = 6 on a floating base and 0 on a fixed one.")
        .def(nb::init<>())
        .def(nb::init<int, bool>(), "ndof"_a, "floating_base"_a)
        .def("resize", &ControlVariableMapping::resize, "ndof"_a, "floating_base"_a)
        .def("addExternalWrench", &ControlVariableMapping::addExternalWrench, "frame"_a,
             "Adds a 6-D wrench at `frame` at the end of X and returns its index.")
        .def("removeExternalWrench", &ControlVariableMapping::removeExternalWrench, "index"_a)
        .def("getNumberOfExternalWrenches", &ControlVariableMapping::getNumberOfExternalWrenches)
        .def("getExternalWrenchFrames", &ControlVariableMapping::getExternalWrenchFrames)
        .def("getNrOfDegreesOfFreedom", &ControlVariableMapping::getNrOfDegreesOfFreedom)
        .def("isFloatingBase", &ControlVariableMapping::isFloatingBase)
        .def("getTotalSize", &ControlVariableMapping::getTotalSize, "Size of X.")
        .def("getSegment", &ControlVariableMapping::getSegment, "variable"_a, "wrench_index"_a = -1,
             "First column and size of `variable` in X (wrench_index picks the ExternalWrench).")
        .def("getIndex", &ControlVariableMapping::getIndex, "variable"_a, "wrench_index"_a = -1)
        .def("getSize", &ControlVariableMapping::getSize, "variable"_a, "wrench_index"_a = -1);

    nb::class_<Problem>(
        m, "Problem",
        "The QP of one level: min 1/2 x' H x + x' g s.t. lb <= x <= ub, lbA <= A x <= ubA, assembled from the "
        "active tasks and constraints (x = [X ; the slacks of the soft constraints]).")
        .def(nb::init<>())
        .def("build", &Problem::build, "size"_a, "tasks"_a, "constraints"_a,
             "Fills H, g, A and the bounds for a vector X of `size` entries from already updated tasks and "
             "constraints.")
        .def("getNumberOfVariables", &Problem::getNumberOfVariables)
        .def("getNumberOfConstraints", &Problem::getNumberOfConstraints)
        .def("getNumberOfSlackVariables", &Problem::getNumberOfSlackVariables,
             "The slack variables of the soft constraints, the last entries of x.")
        .def("getHessian", &Problem::getHessian)
        .def("getGradient", &Problem::getGradient)
        .def("getConstraintMatrix", &Problem::getConstraintMatrix)
        .def("getLowerBound", &Problem::getLowerBound)
        .def("getUpperBound", &Problem::getUpperBound)
        .def("getVariableLowerBound", &Problem::getVariableLowerBound)
        .def("getVariableUpperBound", &Problem::getVariableUpperBound)
        .def("evaluateCost", &Problem::evaluateCost, "x"_a, "1/2 x' H x + x' g.");

    nb::class_<QPSolver>(m, "QPSolver",
                         "A QP backend: solve(problem) warm-starts from the previous solution when the sizes "
                         "have not changed; it never raises.")
        .def_static("create", &QPSolver::create, "type"_a,
                    "A solver of the given backend (RuntimeError for one this build does not have).")
        .def("getImplType", &QPSolver::getImplType)
        .def("solve", &QPSolver::solve, "problem"_a)
        .def("getPrimalSolution", &QPSolver::getPrimalSolution, "The minimiser of the last successful solve.")
        .def("getIterations", &QPSolver::getIterations)
        .def("setTolerance", &QPSolver::setTolerance, "tolerance"_a,
             "Convergence tolerance (primal and dual residuals, absolute).")
        .def("getTolerance", &QPSolver::getTolerance)
        .def("setIterationBudget", &QPSolver::setIterationBudget, "iterations"_a,
             "The most iterations one solve may take (> 0).")
        .def("getIterationBudget", &QPSolver::getIterationBudget)
        .def("setTimeBudget", &QPSolver::setTimeBudget, "seconds"_a,
             "The longest one solve may take, in seconds; 0 for none.")
        .def("getTimeBudget", &QPSolver::getTimeBudget)
        .def("getSolveTime", &QPSolver::getSolveTime, "How long the last solve took, in seconds.");

    // The command and solution getters return copies: the controller
    // rewrites them on every update, so a view kept by the caller (e.g. a
    // list of torques logged each cycle) would silently always show the
    // latest values, and could be written into by mistake.
    nb::class_<Controller>(
        m, "Controller",
        "The whole-body controller. Each update(t, dt) reads the robot's state, updates every active task and "
        "constraint, solves the QP on X = [dnu_fb ; dnu_j ; tau_fb ; tau_j ; w_0 ... w_n] and extracts the joint "
        "torque command tau_j.\n"
        "The dynamics equation (constraint 'DynamicsEquation') and a global regularisation (task "
        "'GlobalRegularisation', weight 1e-8 on X) are always present. The controller holds the robot, tasks and "
        "constraints by shared pointer, so they stay alive while it uses them.",
        nb::type_slots(controller_slots))
        .def(nb::init<std::string, std::shared_ptr<robot::RobotModel>, ResolutionStrategy, QPSolverImplType>(),
             "name"_a, "robot"_a, "strategy"_a = ResolutionStrategy::OneLevelWeighted,
             "solver"_a = QPSolverImplType::eiquadprog,
             "The robot must already be loaded (RuntimeError otherwise).")
        .def("getName", &Controller::getName)
        .def("getRobotModel", &Controller::getRobotModel)
        .def("getControlVariableMapping", &Controller::getControlVariableMapping, nb::rv_policy::copy,
             "A copy of the layout of X (changing it must go through the controller).")
        // Lambdas: the template addTask<T>(name) makes &Controller::addTask
        // ambiguous, and it has no Python counterpart (build the object, pass it).
        .def(
            "addTask", [](Controller& c, std::shared_ptr<task::GenericTask> t) { c.addTask(std::move(t)); }, "task"_a,
             "Adds a task built by the caller; names are unique among tasks (RuntimeError otherwise).")
        .def(
            "addConstraint",
            [](Controller& c, std::shared_ptr<constraint::GenericConstraint> k) { c.addConstraint(std::move(k)); },
            "constraint"_a,
             "Adds a constraint built by the caller; names are unique among constraints (RuntimeError otherwise).")
        .def("getTask", &Controller::getTask, "name"_a)
        .def("getConstraint", &Controller::getConstraint, "name"_a)
        .def("removeTask", &Controller::removeTask, "name"_a)
        .def("removeConstraint", &Controller::removeConstraint, "name"_a)
        .def("getTasks", &Controller::getTasks, "Every task, GlobalRegularisation included, in insertion order.")
        .def("getConstraints", &Controller::getConstraints,
             "Every constraint, DynamicsEquation included, in insertion order.")
        .def("activateTasksAndConstraints", &Controller::activateTasksAndConstraints)
        .def("deactivateTasksAndConstraints", &Controller::deactivateTasksAndConstraints)
        .def("tasksAndConstraintsDeactivated", &Controller::tasksAndConstraintsDeactivated)
        .def("onUpdateBeginCallback", &Controller::onUpdateBeginCallback, "callback"_a,
             "callback(current_time, dt) at the start of update, before any task is computed.")
        .def("onUpdateEndCallback", &Controller::onUpdateEndCallback, "callback"_a,
             "callback(current_time, dt) after a successful solve.")
        .def("setGlobalRegularisationWeight", &Controller::setGlobalRegularisationWeight, "weight"_a)
        .def("update", &Controller::update, "current_time"_a, "dt"_a,
             "One control cycle at the robot's current state. Never raises: returns False on failure "
             "(getReturnCode() says why, getErrorMessage() what a failing task raised) and the command follows "
             "the fallback policy. The command is always finite, rate limited if a limit is set, and within "
             "the robot's torque limits.")
        .def("setFallbackPolicy", &Controller::setFallbackPolicy, "policy"_a)
        .def("getFallbackPolicy", &Controller::getFallbackPolicy, nb::rv_policy::copy)
        .def("setTorqueRateLimit", &Controller::setTorqueRateLimit, "max_rate"_a,
             "N.m/s per joint (inf for none on a joint), applied after the first command; an empty array for "
             "none.")
        .def("getTorqueRateLimit", &Controller::getTorqueRateLimit)
        .def("getCommandSource", &Controller::getCommandSource, "Where the current command came from.")
        .def("setCommandMode", &Controller::setCommandMode, "mode"_a,
             "What the drives get (CommandMode); a new mode starts from the measured state.")
        .def("getCommandMode", &Controller::getCommandMode)
        .def("setDriveGains", &Controller::setDriveGains, "stiffness"_a, "damping"_a,
             "The drives' kp and kd per joint (>= 0): JointImpedance's, and the simulated servos'.")
        .def("getDriveStiffness", &Controller::getDriveStiffness)
        .def("getDriveDamping", &Controller::getDriveDamping)
        .def("setMaximumCommandStep", &Controller::setMaximumCommandStep, "step"_a,
             "The most a position or velocity command moves per cycle (inf for none).")
        .def("getMaximumCommandStep", &Controller::getMaximumCommandStep)
        .def("getJointPositionCommand", &Controller::getJointPositionCommand, "q_des of the last update (a copy).")
        .def("getJointVelocityCommand", &Controller::getJointVelocityCommand, "dq_des of the last update (a copy).")
        .def(
            "getDriveTorque",
            [](const Controller& c, const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
                const auto n = c.getJointTorqueCommand().size();
                if (q.size() != n || dq.size() != n)
                    throw Error("Controller: getDriveTorque takes " + std::to_string(n) +
                                " joint positions and velocities, got " + std::to_string(q.size()) + " and " +
                                std::to_string(dq.size()));
                Eigen::VectorXd out(n);
                c.getDriveTorque(q, dq, out);
                return out;
            },
            "q"_a, "dq"_a,
            "The torque the drives apply at (q, dq) under the last commands, by mode (the torque, the impedance "
            "law, a position or velocity servo with the drive gains), within the torque limits.")
        .def("getJointFeedforwardTorque", &Controller::getJointFeedforwardTorque,
             "tau_ff of the last update (a copy): with the drive's kp, kd, the torque command at the measured state.")
        .def("getErrorMessage", &Controller::getErrorMessage,
             "What the task or constraint that failed the last update raised (empty otherwise).")
        .def("solutionFound", &Controller::solutionFound)
        .def("getReturnCode", &Controller::getReturnCode)
        .def("getSolution", &Controller::getSolution, "The full X of the last successful solve (a copy).")
        .def("getJointTorqueCommand", &Controller::getJointTorqueCommand,
             "The command to send (a copy): tau_j of this cycle's solution, minus gravity if "
             "removeGravityTorquesFromSolution(True), through the fallback, rate limit and torque limits.")
        .def("getJointAccelerationCommand", &Controller::getJointAccelerationCommand,
             "dnu_j of the last successful solve (a copy).")
        .def("removeGravityTorquesFromSolution", &Controller::removeGravityTorquesFromSolution, "remove"_a,
             "For drives that already compensate gravity.")
        .def("getProblem", &Controller::getProblem, nb::rv_policy::reference_internal,
             "The QP assembled by the last update (its matrices are returned as copies).")
        .def("getNumberOfSolvedLevels", &Controller::getNumberOfSolvedLevels,
             "The number of QPs the last update solved (one per priority level with MultiLevelWeighted).")
        .def("setTaskPriority", &Controller::setTaskPriority, "higher"_a, "lower"_a, "value"_a,
             "transition_duration"_a = 0.0,
             "Generalized: how strictly task `higher` is above task `lower`, in [0, 1] (1 strict, 0 weighted "
             "together), reached over transition_duration seconds of updates along (1 - cos)/2.")
        .def("getTaskPriority", &Controller::getTaskPriority, "higher"_a, "lower"_a,
             "Generalized: the current priority of `higher` over `lower` (by default from the priority levels).")
        .def("exchangeTaskPriorities", &Controller::exchangeTaskPriorities, "a"_a, "b"_a, "transition_duration"_a,
             "Generalized: swaps the priorities of a over b and of b over a, over the duration.")
        .def("priorityTransitionInProgress", &Controller::priorityTransitionInProgress)
        .def("getSolvedProblem", &Controller::getSolvedProblem, nb::rv_policy::reference_internal,
             "The QP the solver got at the last update (the last level's): the reduced one (see setProblemReduction) "
             "or the full one.")
        .def("setProblemReduction", &Controller::setProblemReduction, "reduce"_a)
        .def("getProblemReduction", &Controller::getProblemReduction)
        .def("getSolver", nb::overload_cast<>(&Controller::getSolver), nb::rv_policy::reference_internal);
}

} // namespace orca::python
