// orca.runtime: the real-time loop, the robot interface, the simulated robot and the cycle recorder.
#include "bindings.h"

namespace orca::python {

using namespace runtime;
using namespace nb::literals;

namespace {
/// A robot written in Python. The loop runs without the GIL, so each call
/// takes it: for tests and slow loops, not for a 1 kHz one.
struct PyRobotInterface : RobotInterface {
    NB_TRAMPOLINE(RobotInterface, 2);
    bool readState(robot::RobotModel& robot) override
    {
        nb::gil_scoped_acquire gil;
        return nb::cast<bool>(python("readState")(nb::cast(&robot, nb::rv_policy::reference)));
    }
    void writeCommand(const optim::Controller& controller) override
    {
        nb::gil_scoped_acquire gil;
        python("writeCommand")(nb::cast(&controller, nb::rv_policy::reference));
    }

private:
    /// The Python override of a pure virtual method (NB_OVERRIDE_PURE's
    /// lookup; its arguments are passed here as references, not copies: a
    /// RobotModel or a Controller cannot be copied).
    nb::object python(const char* name)
    {
        nb::detail::ticket ticket(nb_trampoline, name, nb::detail::str_hash(name), true);
        return nb_trampoline.base().attr(ticket.key);
    }
};
} // namespace

void bindRuntime(nb::module_& m)
{
    nb::class_<RobotInterface, PyRobotInterface>(
        m, "RobotInterface",
        "A robot as the loop sees it: readState(robot) sets the measured state (False: none could be read), "
        "writeCommand(controller) sends the command in the controller's CommandMode.")
        .def(nb::init<>())
        .def("readState", &RobotInterface::readState, "robot"_a)
        .def("writeCommand", &RobotInterface::writeCommand, "controller"_a);

    nb::class_<SimulatedRobot, RobotInterface>(
        m, "SimulatedRobot",
        "A fixed-base robot whose forward dynamics integrate each command over the period (semi-implicit Euler, "
        "`substeps` steps), through the drive of the controller's CommandMode, clamped to the torque limits.")
        .def(nb::init<const std::string&, const Eigen::VectorXd&, double, int>(), "urdf_url"_a, "joint_pos"_a,
             "period"_a, "substeps"_a = 1)
        .def("jointPositions", &SimulatedRobot::jointPositions)
        .def("jointVelocities", &SimulatedRobot::jointVelocities);

    nb::class_<TimingStatistics>(m, "TimingStatistics", "Median, 99th percentile and maximum, in microseconds.")
        .def_ro("median", &TimingStatistics::median)
        .def_ro("p99", &TimingStatistics::p99)
        .def_ro("max", &TimingStatistics::max);

    nb::class_<LoopReport>(m, "LoopReport", "What a run of the real-time loop measured.")
        .def_ro("cycles", &LoopReport::cycles)
        .def_ro("failed_cycles", &LoopReport::failed_cycles)
        .def_ro("overruns", &LoopReport::overruns)
        .def_ro("missed_periods", &LoopReport::missed_periods)
        .def_ro("period", &LoopReport::period)
        .def_ro("jitter", &LoopReport::jitter)
        .def_ro("compute", &LoopReport::compute)
        .def_ro("cycle", &LoopReport::cycle)
        .def_ro("scheduling", &LoopReport::scheduling)
        .def_ro("memory_locked", &LoopReport::memory_locked);

    nb::class_<RealTimeLoop>(
        m, "RealTimeLoop",
        "A fixed-period loop (absolute deadlines on the monotonic clock): read the state, update the controller, "
        "write the command; jitter, update and cycle times measured, overruns counted. Keeps the controller, "
        "the robot model and the interface alive while it lives.")
        .def(nb::init<optim::Controller&, robot::RobotModel&, RobotInterface&, double>(), "controller"_a, "robot"_a,
             "interface"_a, "period"_a, nb::keep_alive<1, 2>(), nb::keep_alive<1, 3>(), nb::keep_alive<1, 4>())
        .def("requestRealTime", &RealTimeLoop::requestRealTime, "priority"_a = 80,
             "SCHED_FIFO at `priority` and memory locked, where the system allows (the report says what was "
             "obtained).")
        .def("setSolveBudgetFraction", &RealTimeLoop::setSolveBudgetFraction, "fraction"_a,
             "The solver's time budget as a fraction of the period, set at run() when it has none (0.5).")
        .def("run", &RealTimeLoop::run, "cycles"_a, nb::call_guard<nb::gil_scoped_release>(),
             "Runs `cycles` cycles (blocking; the GIL is released) and returns a LoopReport.")
        .def("stop", &RealTimeLoop::stop);

    nb::class_<CycleRecorder>(
        m, "CycleRecorder",
        "A per-cycle log of a controller in a CSV file (time, return code, the QP's size, iterations and solve "
        "time, each task's weight and residual, each wrench, the torque command; getColumns() names them). "
        "record(t) after each update copies the cycle into a buffer and returns at once; a writer thread writes "
        "the lines; a full buffer drops cycles and counts them. Keeps the controller alive while it lives.")
        .def(nb::init<const optim::Controller&, const std::string&, int>(), "controller"_a, "path"_a,
             "capacity"_a = 4096, nb::keep_alive<1, 2>())
        .def("record", &CycleRecorder::record, "time"_a, "The cycle the controller just computed, at time (s).")
        .def("close", &CycleRecorder::close, nb::call_guard<nb::gil_scoped_release>(),
             "Writes what is buffered and closes the file.")
        .def("getColumns", &CycleRecorder::getColumns)
        .def("getRecordedCycles", &CycleRecorder::getRecordedCycles)
        .def("getDroppedCycles", &CycleRecorder::getDroppedCycles, "Cycles dropped because the buffer was full.")
        .def("getWrittenCycles", &CycleRecorder::getWrittenCycles)
        .def("__enter__", [](CycleRecorder& recorder) -> CycleRecorder& { return recorder; },
             nb::rv_policy::reference)
        .def("__exit__", [](CycleRecorder& recorder, nb::args) { recorder.close(); });
}

} // namespace orca::python
