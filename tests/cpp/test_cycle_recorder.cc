// The per-cycle log: every cycle in order with the values the controller
// returned, read back from the file; a full buffer drops and counts cycles
// rather than blocking the loop (the writer stalled on a pipe nobody reads).
#include "TalosBalanceController.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

using namespace orca;

namespace {

std::vector<std::string> split(const std::string& line)
{
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ','))
        fields.push_back(field);
    return fields;
}

std::filesystem::path temporaryPath(const std::string& name)
{
    return std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
}

/// Talos balancing, its state moving from cycle to cycle.
struct MovingTalos {
    std::shared_ptr<robot::RobotModel> robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    std::unique_ptr<optim::Controller> controller;
    Eigen::VectorXd q0;
    Eigen::Matrix4d base = Eigen::Matrix4d::Identity();

    MovingTalos()
    {
        base(2, 3) = 1.0;
        q0 = Eigen::VectorXd::Zero(robot->getNrOfDegreesOfFreedom());
        setState(0);
        controller = test::talosBalanceController(robot, optim::QPSolverImplType::eiquadprog);
        controller->activateTasksAndConstraints();
    }
    void setState(int k)
    {
        const int n = robot->getNrOfDegreesOfFreedom();
        const Eigen::VectorXd q = q0 + 0.03 * std::sin(0.01 * k) * Eigen::VectorXd::Ones(n);
        const Eigen::VectorXd qd = Eigen::VectorXd::Constant(n, 0.2 * std::cos(0.01 * k));
        robot->setRobotState(base, q, math::Vector6d::Zero(), qd, Eigen::Vector3d(0, 0, -9.81));
    }
};

} // namespace

TEST(CycleRecorder, TheFileHoldsEveryCycleInOrderWithTheControllersValues)
{
    MovingTalos talos;
    auto& controller = *talos.controller;
    const auto path = temporaryPath("orca_recorder.csv");
    runtime::CycleRecorder recorder(controller, path.string(), 64);
    const auto& columns = recorder.getColumns();
    const auto column = [&](const std::string& name) {
        const auto it = std::find(columns.begin(), columns.end(), name);
        EXPECT_NE(it, columns.end()) << name;
        return static_cast<int>(it - columns.begin());
    };
    const int n = talos.robot->getNrOfDegreesOfFreedom();
    ASSERT_EQ(static_cast<int>(columns.size()),
              8 + 2 * static_cast<int>(controller.getTasks().size()) + 6 * 2 + n);

    // What the controller returned, kept aside to compare with the file.
    std::vector<Eigen::VectorXd> torques;
    std::vector<double> com_residuals, com_weights, left_fz;
    const int cycles = 300;
    for (int k = 0; k < cycles; ++k) {
        talos.setState(k);
        ASSERT_TRUE(controller.update(k * 0.001, 0.001));
        recorder.record(k * 0.001);
        torques.push_back(controller.getJointTorqueCommand());
        const auto& com = *controller.getTask("com");
        com_residuals.push_back(std::sqrt(com.getEuclidianNorm().evaluate(
            controller.getSolution().segment(0, controller.getControlVariableMapping().getSize(
                                                   optim::ControlVariable::GeneralisedAcceleration)))));
        com_weights.push_back(com.getEffectiveWeight());
        left_fz.push_back(static_cast<const constraint::Contact&>(*controller.getConstraint("left_sole_link"))
                              .getWrench()[2]);
        // Let the writer catch up every 50 cycles, so that the buffer of 64
        // (wrapped round four times) never fills.
        while (k % 50 == 49 && recorder.getWrittenCycles() < recorder.getRecordedCycles())
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    recorder.close();
    EXPECT_EQ(recorder.getRecordedCycles(), static_cast<std::uint64_t>(cycles));
    EXPECT_EQ(recorder.getDroppedCycles(), 0u);
    EXPECT_EQ(recorder.getWrittenCycles(), static_cast<std::uint64_t>(cycles));

    std::ifstream file(path);
    std::string line;
    ASSERT_TRUE(std::getline(file, line));
    EXPECT_EQ(split(line), columns);
    const int tau0 = column("tau." + talos.robot->getJointNames()[0]);
    int k = 0;
    for (; std::getline(file, line); ++k) {
        const auto fields = split(line);
        ASSERT_EQ(fields.size(), columns.size()) << "line " << k;
        ASSERT_LT(k, cycles);
        EXPECT_EQ(std::stod(fields[column("time")]), k * 0.001);
        EXPECT_EQ(std::stod(fields[column("return_code")]), 0.0);
        for (int j = 0; j < n; ++j)
            ASSERT_EQ(std::stod(fields[tau0 + j]), torques[k][j]) << "cycle " << k << ", joint " << j;
        EXPECT_NEAR(std::stod(fields[column("task.com.residual")]), com_residuals[k], 1e-12 * (1 + com_residuals[k]));
        EXPECT_EQ(std::stod(fields[column("task.com.weight")]), com_weights[k]);
        EXPECT_EQ(std::stod(fields[column("wrench.left_sole_link.fz")]), left_fz[k]);
        EXPECT_GT(std::stod(fields[column("qp_variables")]), 0.0);
    }
    EXPECT_EQ(k, cycles);
    std::filesystem::remove(path);
}

TEST(CycleRecorder, AFullBufferDropsAndCountsCyclesWithoutBlocking)
{
    MovingTalos talos;
    auto& controller = *talos.controller;
    ASSERT_TRUE(controller.update(0.0, 0.001));
    // A pipe whose reader never reads: once its 64 kB are full, the writer
    // blocks in fwrite and the buffer of 16 cycles fills.
    const auto path = temporaryPath("orca_recorder_fifo");
    ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
    const int reader = ::open(path.c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(reader, 0);
    {
        runtime::CycleRecorder recorder(controller, path.string(), 16);
        const int cycles = 20000;
        const auto start = std::chrono::steady_clock::now();
        for (int k = 0; k < cycles; ++k)
            recorder.record(k * 0.001);
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        EXPECT_EQ(recorder.getRecordedCycles() + recorder.getDroppedCycles(), static_cast<std::uint64_t>(cycles));
        EXPECT_GT(recorder.getDroppedCycles(), 0u);
        // The writer wrote some and then stalled; recorded = written + what the buffer holds.
        EXPECT_LE(recorder.getRecordedCycles(), recorder.getWrittenCycles() + 16 + 1);
        // A record() that waited for the stalled writer would never return; these took microseconds each.
        EXPECT_LT(elapsed, 2.0);
        // Drain the pipe so that the writer can finish (close() writes what is buffered).
        std::thread drain([&] {
            char chunk[4096];
            for (;;) {
                const ssize_t got = ::read(reader, chunk, sizeof(chunk));
                if (got == 0)
                    break;
                if (got < 0)
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
        });
        recorder.close();
        EXPECT_EQ(recorder.getWrittenCycles(), recorder.getRecordedCycles());
        drain.join();
    }
    ::close(reader);
    std::filesystem::remove(path);
}

TEST(CycleRecorder, ABadPathOrCapacityIsAnError)
{
    MovingTalos talos;
    EXPECT_THROW(runtime::CycleRecorder(*talos.controller, "/nonexistent/dir/log.csv"), Error);
    EXPECT_THROW(runtime::CycleRecorder(*talos.controller, temporaryPath("orca_unused.csv").string(), 0), Error);
}
