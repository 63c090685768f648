// Controller time per cycle, from state in to torque out, on a Panda reaching
// through moving Cartesian targets while Pinocchio's forward dynamics
// integrates the torques at 1 kHz (so the state is never frozen).
//
//   bench_controller [--cycles N] [--warmup N]
#include "HeapAllocationCounter.h"
#include "PandaReachScenario.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace orca;

namespace {

void benchPandaReach(optim::QPSolverImplType solver, int cycles, int warmup)
{
    const double dt = 0.001;
    examples::PandaReachScenario scenario(solver);
    auto& controller = *scenario.controller;

    std::vector<double> times;
    times.reserve(cycles);
    long allocations = 0;
    int failures = 0;
    for (int k = 0; k < warmup + cycles; ++k) {
        const double t = k * dt;
        // A target moving on a circle, so the task keeps working.
        Eigen::Matrix4d target = scenario.start_pose;
        target.topRightCorner<3, 1>() += 0.1 * Eigen::Vector3d(std::cos(t) - 1.0, std::sin(t), 0.0);
        scenario.servo->setDesiredPose(target);

        const long allocations_before = test::heap_allocations.load();
        const auto begin = std::chrono::steady_clock::now();
        scenario.robot->setRobotState(scenario.q, scenario.v);
        failures += controller.update(t, dt) ? 0 : 1;
        const Eigen::VectorXd& tau = controller.getJointTorqueCommand();
        const auto end = std::chrono::steady_clock::now();
        if (k >= warmup) {
            times.push_back(std::chrono::duration<double, std::micro>(end - begin).count());
            allocations += test::heap_allocations.load() - allocations_before;
        }
        scenario.simulate(tau, dt);
    }
    std::sort(times.begin(), times.end());
    const auto percentile = [&](double p) { return times[std::min<std::size_t>(times.size() - 1, p * times.size())]; };
    const auto& problem = controller.getProblem();
    int equalities = 0, bounded_variables = 0;
    for (int i = 0; i < problem.getNumberOfConstraints(); ++i)
        equalities += problem.getLowerBound()[i] == problem.getUpperBound()[i] ? 1 : 0;
    for (int i = 0; i < problem.getNumberOfVariables(); ++i)
        bounded_variables += std::isfinite(problem.getVariableLowerBound()[i]) ||
                                     std::isfinite(problem.getVariableUpperBound()[i]) ? 1 : 0;
    std::printf("| panda_reach | %s | %d | %d | %d (+%d bounded variables) | %.1f | %.1f | %.1f | %.1f | %d |\n",
                optim::toString(controller.getSolver().getImplType()), problem.getNumberOfVariables(), equalities,
                problem.getNumberOfConstraints() - equalities, bounded_variables, percentile(0.5), percentile(0.99),
                times.back(), double(allocations) / cycles, failures);
}

} // namespace

int main(int argc, char** argv)
{
    int cycles = 5000, warmup = 500;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string arg = argv[i];
        if (arg == "--cycles")
            cycles = std::atoi(argv[i + 1]);
        else if (arg == "--warmup")
            warmup = std::atoi(argv[i + 1]);
    }
    std::printf("| scenario | backend | QP variables | equalities | inequalities | median [us] | p99 [us] | max [us] | allocations / cycle | failures |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (auto solver : {optim::QPSolverImplType::proxqp, optim::QPSolverImplType::eiquadprog, optim::QPSolverImplType::qpOASES})
        benchPandaReach(solver, cycles, warmup);
    return 0;
}
