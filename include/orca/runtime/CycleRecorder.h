#pragma once

#include <Eigen/Core>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace orca::optim {
class Controller;
}
namespace orca::common {
class TaskBase;
}
namespace orca::task {
class GenericTask;
}

namespace orca::runtime {

/// A per-cycle log of a controller, written to a CSV file: one header line
/// naming the columns, then one line per recorded cycle, each number with 17
/// significant digits (it reads back to the same double).
///
///   time, return_code, command_source, levels, qp_variables, qp_constraints,
///   qp_iterations, qp_solve_time,
///   task.<name>.weight, task.<name>.residual   (each task, in the controller's order)
///   wrench.<name>.fx ... .tz                   (each contact or wrench task)
///   tau.<joint>                                (the torque command)
///
/// A task's weight is its effective weight (its ramp included) and its
/// residual ||E x + f||_W at the solution; a wrench is the solution's, [f; tau]
/// in world axes at its frame (N, N.m). The QP columns are those of the
/// first level's problem and solver (`levels` tells how many were solved).
///
/// Why CSV: pandas (read_csv), PlotJuggler, spreadsheets and every language
/// read it with no library, a line is complete or absent so a log cut short
/// by a crash still reads, and a log from a robot's own program is easy to
/// write in the same columns. The columns are fixed when the recorder is
/// made: the controller's tasks and wrench owners then.
///
/// record() copies the cycle into a ring buffer allocated at construction
/// and returns: it allocates nothing, takes no lock and makes no system
/// call. A writer thread formats and writes the lines. When the buffer is
/// full (the disk slower than the loop) the cycle is dropped and counted,
/// never waited for.
class CycleRecorder {
public:
    /// Opens `path` (orca::Error if it cannot be written) and starts the
    /// writer; `capacity` cycles fit in the buffer (orca::Error if < 1).
    CycleRecorder(const optim::Controller& controller, const std::string& path, int capacity = 4096);
    ~CycleRecorder();
    CycleRecorder(const CycleRecorder&) = delete;
    CycleRecorder& operator=(const CycleRecorder&) = delete;

    /// The cycle the controller just computed, at `time` (s). From the
    /// control loop, after Controller::update; one thread only.
    void record(double time);
    /// Writes what is buffered, closes the file and stops the writer
    /// (the destructor does it too). record() after close() drops.
    void close();

    const std::vector<std::string>& getColumns() const { return columns_; }
    /// Cycles given to record(): recorded, or dropped because the buffer was full.
    std::uint64_t getRecordedCycles() const { return recorded_.load(); }
    std::uint64_t getDroppedCycles() const { return dropped_.load(); }
    /// Cycles written to the file so far.
    std::uint64_t getWrittenCycles() const { return written_.load(); }

private:
    /// ||E x + f||_W of a task at the solution (NaN if its rows do not fit X).
    double residual(const task::GenericTask& task);
    /// The writer thread: formats and writes the buffered cycles until close().
    void write();

    const optim::Controller& controller_;
    std::vector<std::shared_ptr<const task::GenericTask>> tasks_;
    std::vector<std::shared_ptr<const common::TaskBase>> wrench_owners_;
    std::vector<std::string> columns_;
    int capacity_;
    int width_ = 0;
    Eigen::MatrixXd buffer_;  ///< one column per slot (a cycle's numbers, contiguous)
    Eigen::VectorXd variable_; ///< a task's variable, gathered from its segments
    Eigen::VectorXd rows_;     ///< a task's E x + f
    std::vector<char> line_;  ///< the writer's line being formatted
    std::vector<char> stdio_buffer_;
    std::FILE* file_ = nullptr;
    std::atomic<std::uint64_t> head_{0}, tail_{0}; ///< slots written by record(), by the writer
    std::atomic<std::uint64_t> recorded_{0}, dropped_{0}, written_{0};
    std::atomic<bool> closing_{false};
    std::thread writer_;
};

} // namespace orca::runtime
