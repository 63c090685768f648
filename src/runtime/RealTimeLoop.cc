#include <orca/runtime/RealTimeLoop.h>

#include <orca/common/Error.h>
#include <orca/controller/Controller.h>
#include <orca/optim/QPSolver.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <vector>

#include <sched.h>
#include <sys/mman.h>

namespace orca::runtime {

namespace {
constexpr long kNanoseconds = 1000000000L;

timespec add(timespec t, long nanoseconds)
{
    t.tv_nsec += nanoseconds;
    while (t.tv_nsec >= kNanoseconds) {
        t.tv_nsec -= kNanoseconds;
        ++t.tv_sec;
    }
    return t;
}

/// b - a, in microseconds.
double microseconds(const timespec& a, const timespec& b)
{
    return 1e6 * static_cast<double>(b.tv_sec - a.tv_sec) + 1e-3 * static_cast<double>(b.tv_nsec - a.tv_nsec);
}

bool before(const timespec& a, const timespec& b)
{
    return a.tv_sec < b.tv_sec || (a.tv_sec == b.tv_sec && a.tv_nsec < b.tv_nsec);
}

/// After the loop (it sorts): median, 99th percentile and maximum.
TimingStatistics statistics(std::vector<double>& values, int count)
{
    TimingStatistics s;
    if (count <= 0)
        return s;
    auto end = values.begin() + count;
    std::sort(values.begin(), end);
    s.median = values[count / 2];
    s.p99 = values[std::min(count - 1, static_cast<int>(0.99 * count))];
    s.max = values[count - 1];
    return s;
}
} // namespace

RealTimeLoop::RealTimeLoop(optim::Controller& controller, robot::RobotModel& robot, RobotInterface& interface,
                           double period)
    : controller_(controller)
    , robot_(robot)
    , interface_(interface)
    , period_(period)
{
    if (!(period > 0.0))
        throw Error("RealTimeLoop: expected a period > 0 s, got " + std::to_string(period));
}

void RealTimeLoop::requestRealTime(int priority)
{
    if (priority < 1 || priority > 99)
        throw Error("RealTimeLoop: expected a SCHED_FIFO priority from 1 to 99, got " + std::to_string(priority));
    sched_param parameters{};
    parameters.sched_priority = priority;
    if (sched_setscheduler(0, SCHED_FIFO, &parameters) == 0)
        scheduling_ = "SCHED_FIFO, priority " + std::to_string(priority);
    else
        scheduling_ = std::string("default (SCHED_FIFO refused: ") + std::strerror(errno) + ")";
    memory_locked_ = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
}

void RealTimeLoop::setSolveBudgetFraction(double fraction)
{
    if (!(fraction > 0.0 && fraction <= 1.0))
        throw Error("RealTimeLoop: expected a solve budget fraction in (0, 1], got " + std::to_string(fraction));
    budget_fraction_ = fraction;
}

LoopReport RealTimeLoop::run(int cycles)
{
    if (cycles < 1)
        throw Error("RealTimeLoop: expected at least one cycle, got " + std::to_string(cycles));
    if (controller_.getSolver().getTimeBudget() == 0.0)
        controller_.getSolver().setTimeBudget(budget_fraction_ * period_);
    std::vector<double> jitter(cycles), compute(cycles), cycle(cycles);
    LoopReport report;
    report.period = period_;
    report.scheduling = scheduling_;
    report.memory_locked = memory_locked_;
    stop_ = false;

    const long period_ns = static_cast<long>(period_ * 1e9);
    timespec deadline;
    clock_gettime(CLOCK_MONOTONIC, &deadline);
    deadline = add(deadline, period_ns);
    int k = 0;
    for (; k < cycles && !stop_; ++k) {
        clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr);
        timespec woke, read_done, updated, done;
        clock_gettime(CLOCK_MONOTONIC, &woke);
        const bool read = interface_.readState(robot_);
        clock_gettime(CLOCK_MONOTONIC, &read_done);
        // Without a state there is nothing to update: the last command goes out again.
        const bool solved = read && controller_.update(k * period_, period_);
        clock_gettime(CLOCK_MONOTONIC, &updated);
        interface_.writeCommand(controller_);
        clock_gettime(CLOCK_MONOTONIC, &done);
        jitter[k] = std::max(0.0, microseconds(deadline, woke));
        compute[k] = microseconds(read_done, updated);
        cycle[k] = microseconds(woke, done);
        report.failed_cycles += solved ? 0 : 1;
        deadline = add(deadline, period_ns);
        if (before(deadline, done)) {
            ++report.overruns;
            // Start the next cycle at once; skip the periods wholly missed.
            while (before(add(deadline, period_ns), done)) {
                deadline = add(deadline, period_ns);
                ++report.missed_periods;
            }
        }
    }
    report.cycles = k;
    report.jitter = statistics(jitter, k);
    report.compute = statistics(compute, k);
    report.cycle = statistics(cycle, k);
    return report;
}

} // namespace orca::runtime
