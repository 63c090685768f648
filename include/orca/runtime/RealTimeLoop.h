#pragma once

#include <orca/runtime/RobotInterface.h>

#include <Eigen/Core>

#include <atomic>
#include <string>

namespace orca::runtime {

/// Median, 99th percentile and maximum of a timing, in microseconds.
struct TimingStatistics {
    double median = 0.0, p99 = 0.0, max = 0.0;
};

/// What a run of the loop measured.
struct LoopReport {
    int cycles = 0;
    int failed_cycles = 0;  ///< updates that returned false (the fallback commanded)
    int overruns = 0;       ///< cycles that ended after their deadline (the next period start)
    int missed_periods = 0; ///< periods skipped after overruns
    double period = 0.0;    ///< s
    TimingStatistics jitter;  ///< wake-up time after the period's start
    TimingStatistics compute; ///< Controller::update
    TimingStatistics cycle;   ///< read, update and write
    std::string scheduling;   ///< the scheduling policy obtained, or why not
    bool memory_locked = false;
};

/// A fixed-period control loop: at each period's start (an absolute
/// deadline on the monotonic clock, so that the period does not drift),
/// read the state, update the controller, write its command. It measures
/// each cycle's wake-up jitter, update time and whole cycle time into
/// buffers allocated before the loop, counts overruns (a cycle ending past
/// the next period's start: the next cycle starts at once, and periods
/// wholly missed are skipped and counted), and leaves a solve that would
/// overrun to the controller's fallback by giving the solver a time budget
/// (a fraction of the period) when it has none. Inside the loop nothing is
/// allocated or printed.
///
/// requestRealTime() asks, before run(), for the SCHED_FIFO policy and
/// locks the process's memory (mlockall); where the system refuses (no
/// CAP_SYS_NICE, a container), it says so in LoopReport::scheduling and the
/// loop runs under the default policy.
class RealTimeLoop {
public:
    /// The controller's robot model is the one `robot` writes the state into.
    /// orca::Error for a period <= 0.
    RealTimeLoop(optim::Controller& controller, robot::RobotModel& robot, RobotInterface& interface, double period);

    /// SCHED_FIFO at `priority` (1 to 99) and memory locked, where allowed.
    void requestRealTime(int priority = 80);
    /// The solver's time budget, as a fraction of the period, set at run()
    /// when the solver has none (0.5 by default); orca::Error outside (0, 1].
    void setSolveBudgetFraction(double fraction);

    /// Runs `cycles` cycles (or until stop()), blocking, and reports.
    /// orca::Error for cycles < 1.
    LoopReport run(int cycles);
    /// From another thread: the loop ends after its current cycle.
    void stop() { stop_ = true; }

private:
    optim::Controller& controller_;
    robot::RobotModel& robot_;
    RobotInterface& interface_;
    double period_;
    double budget_fraction_ = 0.5;
    std::string scheduling_ = "default (real time not requested)";
    bool memory_locked_ = false;
    std::atomic<bool> stop_{false};
};

} // namespace orca::runtime
