// Controller time per cycle, from state in to torque out, on a Panda reaching
// through moving Cartesian targets while Pinocchio's forward dynamics
// integrates the torques at 1 kHz, and on Talos balancing on two contacts
// while its CoM sways (so the state is never frozen).
//
//   bench_controller [--cycles N] [--warmup N]
//                    [--scenario panda_reach|talos_balance|talos_balance_levels|talos_balance_generalized]
//                    [--backend proxqp|eiquadprog|qpOASES|tsid]
#include "HeapAllocationCounter.h"
#include "PandaReachScenario.h"
#include "TalosBalanceBench.h"
#ifdef ORCA_BENCH_TSID
#include "TsidScenarios.h"
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

using namespace orca;

namespace {

/// Times `cycles` control cycles after `warmup`: scenario.setReference(t)
/// (untimed), then state in, update and torque out (timed), then
/// scenario.advance(tau, dt) moves the state (untimed). Prints one table row.
struct Timing {
    double median, p99, max, allocations_per_cycle;
    int failures;
};

/// Runs `cycles` after `warmup`: before(t) untimed, cycle(t) timed (returns
/// success), after(dt) untimed.
template <class Before, class Cycle, class After>
Timing time(int cycles, int warmup, Before before, Cycle cycle, After after)
{
    const double dt = 0.001;
    std::vector<double> times;
    times.reserve(cycles);
    long allocations = 0;
    int failures = 0;
    for (int k = 0; k < warmup + cycles; ++k) {
        const double t = k * dt;
        before(t);
        const long allocations_before = test::heap_allocations.load();
        const auto begin = std::chrono::steady_clock::now();
        const bool ok = cycle(t);
        const auto end = std::chrono::steady_clock::now();
        if (k >= warmup) {
            times.push_back(std::chrono::duration<double, std::micro>(end - begin).count());
            allocations += test::heap_allocations.load() - allocations_before;
            failures += ok ? 0 : 1;
        }
        after(dt);
    }
    std::sort(times.begin(), times.end());
    const auto percentile = [&](double p) { return times[std::min<std::size_t>(times.size() - 1, p * times.size())]; };
    return {percentile(0.5), percentile(0.99), times.back(), double(allocations) / cycles, failures};
}

template <class Scenario>
Timing measure(const char* name, Scenario& scenario, optim::Controller& controller, int cycles, int warmup)
{
    const Timing timing = time(
        cycles, warmup, [&](double t) { scenario.setReference(t); },
        [&](double t) {
            scenario.setState(); // state in, update, torque out
            const bool ok = controller.update(t, 0.001);
            const Eigen::VectorXd& tau = controller.getJointTorqueCommand();
            scenario.setCommand(tau);
            return ok;
        },
        [&](double dt) { scenario.advance(dt); });
    const auto& problem = controller.getSolvedProblem();
    int equalities = 0, bounded_variables = 0;
    for (int i = 0; i < problem.getNumberOfConstraints(); ++i)
        equalities += problem.getLowerBound()[i] == problem.getUpperBound()[i] ? 1 : 0;
    for (int i = 0; i < problem.getNumberOfVariables(); ++i)
        bounded_variables += std::isfinite(problem.getVariableLowerBound()[i]) ||
                                     std::isfinite(problem.getVariableUpperBound()[i]) ? 1 : 0;
    std::printf("| %s | orca, %s | %d | %d | %d (+%d bounded variables) | %.1f | %.1f | %.1f | %.1f | %d |\n", name,
                optim::toString(controller.getSolver().getImplType()), problem.getNumberOfVariables(), equalities,
                problem.getNumberOfConstraints() - equalities, bounded_variables, timing.median, timing.p99,
                timing.max, timing.allocations_per_cycle, timing.failures);
    std::fflush(stdout);
    return timing;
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
    void setCommand(const Eigen::VectorXd& tau) { tau_ = &tau; }
    void advance(double dt) { scenario.simulate(*tau_, dt); }
    const Eigen::VectorXd* tau_ = nullptr;
};

struct TalosBalance {
    bench::TalosBalanceBench scenario;
    explicit TalosBalance(optim::QPSolverImplType solver,
                          optim::ResolutionStrategy strategy = optim::ResolutionStrategy::OneLevelWeighted)
        : scenario(ORCA_EXAMPLES_DIR "/talos_balance.yaml", solver, strategy)
    {
    }
    void setReference(double t) { scenario.setReference(t); }
    void setState() { scenario.setState(); }
    void setCommand(const Eigen::VectorXd&) {}
    void advance(double dt) { scenario.integrate(dt); }
};

#ifdef ORCA_BENCH_TSID
template <class Scenario>
Timing measureTsid(const char* name, Scenario& scenario, int cycles, int warmup)
{
    const Timing timing = time(
        cycles, warmup, [&](double t) { scenario.setReference(t); }, [&](double t) { return scenario.cycle(t); },
        [&](double dt) { scenario.advance(dt); });
    std::printf("| %s | TSID, eiquadprog-fast | %d | %d | %d | %.1f | %.1f | %.1f | %.1f | %d |\n", name,
                scenario.variables(), scenario.equalities(), scenario.inequalities(), timing.median, timing.p99,
                timing.max, timing.allocations_per_cycle, timing.failures);
    std::fflush(stdout);
    return timing;
}
#endif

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
    std::printf("| scenario | controller, backend | QP variables | equalities | inequalities | median [us] | p99 [us] | max [us] | allocations / cycle | failures |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    const auto solvers = {optim::QPSolverImplType::proxqp, optim::QPSolverImplType::eiquadprog,
                          optim::QPSolverImplType::qpOASES};
    std::vector<std::pair<std::string, double>> ratios, talos_medians, levels_ratios;
    const auto compare = [&](const char* name, const std::vector<std::pair<std::string, Timing>>& orca_rows,
                             const Timing* tsid) {
        if (tsid)
            for (const auto& [backend, timing] : orca_rows)
                ratios.emplace_back(std::string(name) + ", orca " + backend, timing.median / tsid->median);
    };
    {
        std::vector<std::pair<std::string, Timing>> rows;
        for (auto solver : solvers) {
            if (!wanted("panda_reach", solver))
                continue;
            PandaReach panda(solver);
            rows.emplace_back(optim::toString(solver), measure("panda_reach", panda, *panda.scenario.controller, cycles, warmup));
        }
#ifdef ORCA_BENCH_TSID
        if ((only_scenario.empty() || only_scenario == "panda_reach") && (only_backend.empty() || only_backend == "tsid")) {
            bench::TsidPandaReach tsid;
            const Timing timing = measureTsid("panda_reach", tsid, cycles, warmup);
            compare("panda_reach", rows, &timing);
        }
#endif
    }
    {
        std::vector<std::pair<std::string, Timing>> rows;
        Eigen::VectorXd home;
        for (auto solver : solvers) {
            if (!wanted("talos_balance", solver))
                continue;
            TalosBalance talos(solver);
            home = talos.scenario.home_posture;
            rows.emplace_back(optim::toString(solver), measure("talos_balance", talos, *talos.scenario.controller, cycles, warmup));
            talos_medians.emplace_back(optim::toString(solver), rows.back().second.median);
        }
#ifdef ORCA_BENCH_TSID
        if ((only_scenario.empty() || only_scenario == "talos_balance") && (only_backend.empty() || only_backend == "tsid")) {
            if (home.size() == 0)
                home = TalosBalance(optim::QPSolverImplType::eiquadprog).scenario.home_posture;
            bench::TsidTalosBalance tsid(home, bench::TalosBalanceBench::kBaseHeight);
            const Timing timing = measureTsid("talos_balance", tsid, cycles, warmup);
            compare("talos_balance", rows, &timing);
        }
#endif
    }
    // The same with three priority levels: MultiLevelWeighted (three QPs a
    // cycle) and Generalized (one QP, each task seen through its projector).
    for (const auto& [name, strategy] :
         {std::pair{"talos_balance_levels", optim::ResolutionStrategy::MultiLevelWeighted},
          std::pair{"talos_balance_generalized", optim::ResolutionStrategy::Generalized}}) {
        for (auto solver : solvers) {
            if (!wanted(name, solver))
                continue;
            TalosBalance talos(solver, strategy);
            const Timing timing = measure(name, talos, *talos.scenario.controller, cycles, warmup);
            // Over the single level of the same run (measured here if it was not).
            double single = 0.0;
            for (const auto& [what, median] : talos_medians)
                if (what == optim::toString(solver))
                    single = median;
            if (single == 0.0) {
                TalosBalance one(solver);
                single = measure("talos_balance", one, *one.scenario.controller, cycles, warmup).median;
                talos_medians.emplace_back(optim::toString(solver), single);
            }
            levels_ratios.emplace_back(std::string(optim::toString(strategy)) + ", " + optim::toString(solver),
                                       timing.median / single);
        }
    }
    if (!levels_ratios.empty()) {
        std::printf("\nmedian time, three priority levels over one level (talos_balance, same run):\n");
        for (const auto& [what, ratio] : levels_ratios)
            std::printf("  %s: %.2f\n", what.c_str(), ratio);
    }
    if (!ratios.empty()) {
        std::printf("\nmedian time, orca over TSID (same run):\n");
        for (const auto& [what, ratio] : ratios)
            std::printf("  %s: %.2f\n", what.c_str(), ratio);
    }
    return 0;
}
