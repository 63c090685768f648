// Controller time per cycle, from state in to torque out, on a Panda reaching
// through moving Cartesian targets while Pinocchio's forward dynamics
// integrates the torques at 1 kHz, and on Talos balancing on two contacts
// while its CoM sways (so the state is never frozen).
//
//   bench_controller [--cycles N] [--warmup N] [--scenario panda_reach|talos_balance]
//                    [--backend proxqp|eiquadprog|qpOASES]
#include "HeapAllocationCounter.h"
#include "PandaReachScenario.h"
#include "TalosBalanceBench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace orca;

namespace {

/// Times `cycles` control cycles after `warmup`: scenario.setReference(t)
/// (untimed), then state in, update and torque out (timed), then
/// scenario.advance(tau, dt) moves the state (untimed). Prints one table row.
template <class Scenario>
void measure(const char* name, Scenario& scenario, optim::Controller& controller, int cycles, int warmup)
{
    const double dt = 0.001;
    std::vector<double> times;
    times.reserve(cycles);
    long allocations = 0;
    int failures = 0;
    for (int k = 0; k < warmup + cycles; ++k) {
        const double t = k * dt;
        scenario.setReference(t);
        const long allocations_before = test::heap_allocations.load();
        const auto begin = std::chrono::steady_clock::now();
        scenario.setState();
        failures += controller.update(t, dt) ? 0 : 1;
        const Eigen::VectorXd& tau = controller.getJointTorqueCommand();
        const auto end = std::chrono::steady_clock::now();
        if (k >= warmup) {
            times.push_back(std::chrono::duration<double, std::micro>(end - begin).count());
            allocations += test::heap_allocations.load() - allocations_before;
        }
        scenario.advance(tau, dt);
    }
    std::sort(times.begin(), times.end());
    const auto percentile = [&](double p) { return times[std::min<std::size_t>(times.size() - 1, p * times.size())]; };
    const auto& problem = controller.getSolvedProblem();
    int equalities = 0, bounded_variables = 0;
    for (int i = 0; i < problem.getNumberOfConstraints(); ++i)
        equalities += problem.getLowerBound()[i] == problem.getUpperBound()[i] ? 1 : 0;
    for (int i = 0; i < problem.getNumberOfVariables(); ++i)
        bounded_variables += std::isfinite(problem.getVariableLowerBound()[i]) ||
                                     std::isfinite(problem.getVariableUpperBound()[i]) ? 1 : 0;
    std::printf("| %s | %s | %d | %d | %d (+%d bounded variables) | %.1f | %.1f | %.1f | %.1f | %d |\n", name,
                optim::toString(controller.getSolver().getImplType()), problem.getNumberOfVariables(), equalities,
                problem.getNumberOfConstraints() - equalities, bounded_variables, percentile(0.5), percentile(0.99),
                times.back(), double(allocations) / cycles, failures);
    std::fflush(stdout);
}

/// The Panda follows a target moving on a 10 cm circle while Pinocchio's
/// forward dynamics integrates the torques.
struct PandaReach {
    examples::PandaReachScenario scenario;
    explicit PandaReach(optim::QPSolverImplType solver) : scenario(solver) {}
    void setReference(double t)
    {
        Eigen::Matrix4d target = scenario.start_pose;
        target.topRightCorner<3, 1>() += 0.1 * Eigen::Vector3d(std::cos(t) - 1.0, std::sin(t), 0.0);
        scenario.servo->setDesiredPose(target);
    }
    void setState() { scenario.robot->setRobotState(scenario.q, scenario.v); }
    void advance(const Eigen::VectorXd& tau, double dt) { scenario.simulate(tau, dt); }
};

struct TalosBalance {
    bench::TalosBalanceBench scenario;
    explicit TalosBalance(optim::QPSolverImplType solver) : scenario(ORCA_EXAMPLES_DIR "/talos_balance.yaml", solver) {}
    void setReference(double t) { scenario.setReference(t); }
    void setState() { scenario.setState(); }
    void advance(const Eigen::VectorXd&, double dt) { scenario.integrate(dt); }
};

} // namespace

int main(int argc, char** argv)
{
    int cycles = 5000, warmup = 500;
    std::string only_scenario, only_backend;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string arg = argv[i];
        if (arg == "--cycles")
            cycles = std::atoi(argv[i + 1]);
        else if (arg == "--warmup")
            warmup = std::atoi(argv[i + 1]);
        else if (arg == "--scenario")
            only_scenario = argv[i + 1];
        else if (arg == "--backend")
            only_backend = argv[i + 1];
    }
    const auto wanted = [&](const char* scenario, optim::QPSolverImplType solver) {
        return (only_scenario.empty() || only_scenario == scenario) &&
               (only_backend.empty() || only_backend == optim::toString(solver));
    };
    std::printf("| scenario | backend | QP variables | equalities | inequalities | median [us] | p99 [us] | max [us] | allocations / cycle | failures |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    const auto solvers = {optim::QPSolverImplType::proxqp, optim::QPSolverImplType::eiquadprog,
                          optim::QPSolverImplType::qpOASES};
    for (auto solver : solvers) {
        if (!wanted("panda_reach", solver))
            continue;
        PandaReach panda(solver);
        measure("panda_reach", panda, *panda.scenario.controller, cycles, warmup);
    }
    for (auto solver : solvers) {
        if (!wanted("talos_balance", solver))
            continue;
        TalosBalance talos(solver);
        measure("talos_balance", talos, *talos.scenario.controller, cycles, warmup);
    }
    return 0;
}
