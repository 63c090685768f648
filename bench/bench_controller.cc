// Controller time per cycle, from state in to torque out, on a Panda reaching
// through moving Cartesian targets while Pinocchio's forward dynamics
// integrates the torques at 1 kHz, and on Talos balancing on two contacts
// while its CoM sways (so the state is never frozen). The controllers of a
// scenario (the backends, TSID) are timed in turns of 500 cycles, so that
// their medians and ratios come from the same minutes of a noisy machine.
//
//   bench_controller [--cycles N] [--warmup N]
//                    [--scenario panda_reach|panda_reach_mimic|talos_balance|talos_balance_levels|
//                                talos_balance_generalized|talos_balance_recorded|panda_obstacle|talos_walk]
//                    [--backend proxqp|eiquadprog|qpOASES|daqp|tsid]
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
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

using namespace orca;

namespace {

struct Timing {
    double median, p99, max, allocations_per_cycle;
    int failures;
};

/// One controller of a scenario under test: before(t) untimed, cycle(t)
/// timed (state in, update, torque out; returns success), after(dt)
/// untimed, the cycles numbered on from one call of run to the next.
struct Contestant {
    std::function<void(double)> before;
    std::function<bool(double)> cycle;
    std::function<void(double)> after;
    int cycles_run = 0;
    std::vector<double> times;
    long allocations = 0;
    int failures = 0;

    /// `count` more cycles, timed (and their allocations counted) if `timed`.
    void run(int count, bool timed)
    {
        const double dt = 0.001;
        for (int k = 0; k < count; ++k, ++cycles_run) {
            const double t = cycles_run * dt;
            before(t);
            const long allocations_before = test::heap_allocations.load();
            const auto begin = std::chrono::steady_clock::now();
            const bool ok = cycle(t);
            const auto end = std::chrono::steady_clock::now();
            if (timed) {
                times.push_back(std::chrono::duration<double, std::micro>(end - begin).count());
                allocations += test::heap_allocations.load() - allocations_before;
                failures += ok ? 0 : 1;
            }
            after(dt);
        }
    }

    Timing timing()
    {
        std::sort(times.begin(), times.end());
        const auto percentile = [&](double p) {
            return times[std::min<std::size_t>(times.size() - 1, p * times.size())];
        };
        return {percentile(0.5), percentile(0.99), times.back(), double(allocations) / times.size(), failures};
    }
};

/// The contestants of one scenario, timed in turns of kTurn cycles each
/// after their warm-up: this machine's speed drifts over minutes, and taking
/// turns makes every contestant's median (and their ratios) come from the
/// same stretch of time. A turn starts with kRewarm cycles untimed, in which
/// the contestant takes back the caches the others used (in a control loop
/// the controller has them to itself).
std::vector<Timing> timeInTurns(std::vector<Contestant>& contestants, int cycles, int warmup)
{
    constexpr int kTurn = 500, kRewarm = 5;
    for (auto& contestant : contestants) {
        contestant.times.reserve(cycles);
        contestant.run(warmup, false);
    }
    for (int done = 0; done < cycles; done += kTurn)
        for (auto& contestant : contestants) {
            contestant.run(kRewarm, false);
            contestant.run(std::min(kTurn, cycles - done), true);
        }
    std::vector<Timing> timings;
    for (auto& contestant : contestants)
        timings.push_back(contestant.timing());
    return timings;
}

template <class Scenario>
Contestant orcaContestant(Scenario& scenario, optim::Controller& controller)
{
    return {[&scenario](double t) { scenario.setReference(t); },
            [&scenario, &controller](double t) {
                scenario.setState(); // state in, update, torque out
                const bool ok = controller.update(t, 0.001);
                const Eigen::VectorXd& tau = controller.getJointTorqueCommand();
                scenario.setCommand(tau);
                return ok;
            },
            [&scenario](double dt) { scenario.advance(dt); }};
}

void printOrcaRow(const char* name, const optim::Controller& controller, const Timing& timing)
{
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
}

/// The Panda follows a target moving on a 10 cm circle while Pinocchio's
/// forward dynamics integrates the torques.
struct PandaReach {
    examples::PandaReachScenario scenario;
    PandaReach(optim::QPSolverImplType solver, const std::string& urdf) : scenario(solver, urdf) {}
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

/// The Panda's hand driven back and forth between its start and a point
/// behind a wall (examples/panda_obstacle.yaml's box), with the obstacle
/// avoidance constraint (and the self-collision one) or without.
struct PandaObstacle {
    examples::PandaReachScenario scenario;
    Eigen::Vector3d behind{0.68, 0.0, 0.30};
    PandaObstacle(optim::QPSolverImplType solver, bool obstacle, bool self)
        : scenario(solver, examples::PandaReachScenario::kUrdf)
    {
        if (obstacle) {
            auto avoid = scenario.controller->addConstraint<constraint::ObstacleAvoidanceConstraint>("box_avoidance");
            constraint::Obstacle box;
            box.name = "box";
            box.shape = constraint::Obstacle::Shape::Box;
            box.size = Eigen::Vector3d(0.1, 0.5, 0.45);
            box.pose.topRightCorner<3, 1>() = Eigen::Vector3d(0.55, 0.0, 0.225);
            avoid->addObstacle(box);
            avoid->setMinimumDistance(0.02);
            avoid->setInfluenceDistance(0.1);
            avoid->activate();
        }
        if (self) {
            auto self_collision = scenario.controller->addConstraint<constraint::SelfCollisionConstraint>("self");
            self_collision->setSrdf("package://example-robot-data/robots/panda_description/srdf/panda.srdf");
            self_collision->activate();
        }
    }
    void setReference(double t)
    {
        Eigen::Matrix4d target = scenario.start_pose;
        const double s = 0.5 * (1.0 - std::cos(1.5 * t)); // 0 -> 1 -> 0 in 4.2 s
        target.topRightCorner<3, 1>() += s * (behind - scenario.start_pose.topRightCorner<3, 1>());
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

/// Talos walking: examples/talos_walk.yaml's controller and walk (10 steps
/// of 0.15 m), the state following the controller's own accelerations; the
/// walking controller's update is part of the timed cycle.
struct TalosWalk {
    bench::TalosBalanceBench scenario;
    std::unique_ptr<locomotion::WalkingController> walker;
    explicit TalosWalk(optim::QPSolverImplType solver) : scenario(ORCA_EXAMPLES_DIR "/talos_walk.yaml", solver)
    {
        auto& controller = *scenario.controller;
        const auto task = [&](const char* name) {
            return std::dynamic_pointer_cast<task::CartesianTask>(controller.getTask(name));
        };
        const auto contact = [&](const char* name) {
            return std::dynamic_pointer_cast<constraint::Contact>(controller.getConstraint(name));
        };
        for (const char* foot : {"left_sole", "right_sole"})
            controller.getTask(foot)->deactivate(); // the walk's, while a foot swings
        walker = std::make_unique<locomotion::WalkingController>(locomotion::WalkingController::Parts{
            std::dynamic_pointer_cast<task::CoMTask>(controller.getTask("com")), task("left_sole"), task("right_sole"),
            contact("left_foot"), contact("right_foot"), task("torso")});
        const Eigen::Matrix4d left = scenario.robot->getTransform("left_sole_link");
        const Eigen::Matrix4d right = scenario.robot->getTransform("right_sole_link");
        const double width = (left.topRightCorner<3, 1>() - right.topRightCorner<3, 1>()).norm();
        walker->walk(locomotion::FootstepPlan::walk(left, right, 10, 0.15, width, 0.0), locomotion::WalkTiming{},
                     0.05, 0.0);
    }
};

/// The controller orca is compared with on a scenario (TSID): its
/// contestant, and how it prints its row once timed.
struct Rival {
    std::shared_ptr<void> scenario; ///< kept alive for the contestant
    Contestant contestant;
    std::function<void(const char*, const Timing&)> print;
};

#ifdef ORCA_BENCH_TSID
template <class Scenario>
std::unique_ptr<Rival> tsidRival(std::shared_ptr<Scenario> scenario)
{
    Scenario& s = *scenario;
    Contestant contestant{[&s](double t) { s.setReference(t); }, [&s](double t) { return s.cycle(t); },
                          [&s](double dt) { s.advance(dt); }};
    const auto print = [&s](const char* name, const Timing& timing) {
        std::printf("| %s | TSID, eiquadprog-fast | %d | %d | %d | %.1f | %.1f | %.1f | %.1f | %d |\n", name,
                    s.variables(), s.equalities(), s.inequalities(), timing.median, timing.p99, timing.max,
                    timing.allocations_per_cycle, timing.failures);
        std::fflush(stdout);
    };
    return std::make_unique<Rival>(Rival{std::move(scenario), std::move(contestant), print});
}
#endif

/// Times orca's `scenarios` (one per backend) and the rival, if any, in
/// turns, prints their rows, and appends orca's median over the rival's.
template <class Scenario>
void timeScenario(const char* name, const std::vector<std::unique_ptr<Scenario>>& scenarios, Rival* rival,
                  int cycles, int warmup, std::vector<std::pair<std::string, double>>& ratios)
{
    std::vector<Contestant> contestants;
    for (const auto& scenario : scenarios)
        contestants.push_back(orcaContestant(*scenario, *scenario->scenario.controller));
    if (rival)
        contestants.push_back(rival->contestant);
    const auto timings = timeInTurns(contestants, cycles, warmup);
    for (std::size_t i = 0; i < scenarios.size(); ++i)
        printOrcaRow(name, *scenarios[i]->scenario.controller, timings[i]);
    if (!rival)
        return;
    rival->print(name, timings.back());
    for (std::size_t i = 0; i < scenarios.size(); ++i)
        ratios.emplace_back(std::string(name) + ", orca " +
                                optim::toString(scenarios[i]->scenario.controller->getSolver().getImplType()),
                            timings[i].median / timings.back().median);
}

/// The Panda as TSID reads it (its URDF parser ignores <mimic>): a copy of
/// the description without the tag, whose second finger is a joint of its own.
std::string pandaWithIndependentFingers()
{
    std::ifstream in(robot::resolvePackageUri(examples::PandaReachScenario::kUrdf));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto mimic = text.find("<mimic");
    text.erase(mimic, text.find("/>", mimic) + 2 - mimic);
    const auto path = std::filesystem::temp_directory_path() / "orca_bench_panda_independent_fingers.urdf";
    std::ofstream(path) << text;
    return path.string();
}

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
                          optim::QPSolverImplType::qpOASES, optim::QPSolverImplType::daqp};
    std::vector<std::pair<std::string, double>> ratios, levels_ratios;
    // Every scenario's contestants are timed in turns (timeInTurns): the
    // backends, TSID beside them, and for the priority levels the single
    // level of the same backend, so that each ratio is of one stretch of time.
    const auto wantedTsid = [&](const char* scenario) {
        return (only_scenario.empty() || only_scenario == scenario) && (only_backend.empty() || only_backend == "tsid");
    };
    // TSID and orca on the same 9-dof Panda; then orca on the Panda as
    // described, the fingers coupled (8 dofs, the coupling folded into the
    // passes' results), in turns with the 9-dof one.
    const std::string independent_fingers = pandaWithIndependentFingers();
    {
        std::vector<std::unique_ptr<PandaReach>> pandas;
        for (auto solver : solvers)
            if (wanted("panda_reach", solver))
                pandas.push_back(std::make_unique<PandaReach>(solver, independent_fingers));
        std::unique_ptr<Rival> tsid;
#ifdef ORCA_BENCH_TSID
        if (wantedTsid("panda_reach"))
            tsid = tsidRival(std::make_shared<bench::TsidPandaReach>(independent_fingers));
#endif
        timeScenario("panda_reach", pandas, tsid.get(), cycles, warmup, ratios);
    }
    std::vector<std::pair<std::string, double>> mimic_ratios;
    for (auto solver : solvers) {
        if (!wanted("panda_reach_mimic", solver))
            continue;
        PandaReach coupled(solver, examples::PandaReachScenario::kUrdf), independent(solver, independent_fingers);
        std::vector<Contestant> contestants{orcaContestant(coupled, *coupled.scenario.controller),
                                            orcaContestant(independent, *independent.scenario.controller)};
        const auto timings = timeInTurns(contestants, cycles, warmup);
        printOrcaRow("panda_reach_mimic", *coupled.scenario.controller, timings[0]);
        mimic_ratios.emplace_back(optim::toString(solver), timings[0].median / timings[1].median);
    }
    {
        std::vector<std::unique_ptr<TalosBalance>> taloses;
        for (auto solver : solvers)
            if (wanted("talos_balance", solver))
                taloses.push_back(std::make_unique<TalosBalance>(solver));
        std::unique_ptr<Rival> tsid;
#ifdef ORCA_BENCH_TSID
        if (wantedTsid("talos_balance")) {
            const Eigen::VectorXd home = taloses.empty()
                                             ? TalosBalance(optim::QPSolverImplType::eiquadprog).scenario.home_posture
                                             : taloses.front()->scenario.home_posture;
            tsid = tsidRival(std::make_shared<bench::TsidTalosBalance>(home, bench::TalosBalanceBench::kBaseHeight));
        }
#endif
        timeScenario("talos_balance", taloses, tsid.get(), cycles, warmup, ratios);
    }
    // The same with three priority levels: MultiLevelWeighted (three QPs a
    // cycle) and Generalized (one QP, each task seen through its projector),
    // each in turns with the single level on the same backend.
    for (const auto& [name, strategy] :
         {std::pair{"talos_balance_levels", optim::ResolutionStrategy::MultiLevelWeighted},
          std::pair{"talos_balance_generalized", optim::ResolutionStrategy::Generalized}}) {
        for (auto solver : solvers) {
            if (!wanted(name, solver))
                continue;
            TalosBalance levels(solver, strategy), single(solver);
            std::vector<Contestant> contestants{orcaContestant(levels, *levels.scenario.controller),
                                                orcaContestant(single, *single.scenario.controller)};
            const auto timings = timeInTurns(contestants, cycles, warmup);
            printOrcaRow(name, *levels.scenario.controller, timings[0]);
            levels_ratios.emplace_back(std::string(optim::toString(strategy)) + ", " + optim::toString(solver),
                                       timings[0].median / timings[1].median);
        }
    }
    // The per-cycle log: the cycle followed by CycleRecorder::record (its
    // writer thread running beside the loop), in turns with the cycle alone.
    std::vector<std::pair<Timing, Timing>> recorder_costs;
    if (wanted("talos_balance_recorded", optim::QPSolverImplType::eiquadprog)) {
        TalosBalance recorded(optim::QPSolverImplType::eiquadprog), plain(optim::QPSolverImplType::eiquadprog);
        const auto path = std::filesystem::temp_directory_path() / "orca_bench_cycle_log.csv";
        {
            runtime::CycleRecorder recorder(*recorded.scenario.controller, path.string());
            Contestant with_log = orcaContestant(recorded, *recorded.scenario.controller);
            with_log.cycle = [cycle = with_log.cycle, &recorder](double t) {
                const bool ok = cycle(t);
                recorder.record(t);
                return ok;
            };
            std::vector<Contestant> contestants{with_log, orcaContestant(plain, *plain.scenario.controller)};
            const auto timings = timeInTurns(contestants, cycles, warmup);
            printOrcaRow("talos_balance_recorded", *recorded.scenario.controller, timings[0]);
            recorder_costs.emplace_back(timings[0], timings[1]);
            recorder.close();
            std::printf("\n(the log: %llu cycles written, %llu dropped)\n",
                        static_cast<unsigned long long>(recorder.getWrittenCycles()),
                        static_cast<unsigned long long>(recorder.getDroppedCycles()));
        }
        std::filesystem::remove(path);
    }
    // The collision constraints: the same motion without them, with the
    // obstacle's, with both (the Panda's 44 self pairs), in turns.
    std::vector<std::pair<std::string, Timing>> collision_costs;
    if (wanted("panda_obstacle", optim::QPSolverImplType::eiquadprog)) {
        PandaObstacle plain(optim::QPSolverImplType::eiquadprog, false, false),
            obstacle(optim::QPSolverImplType::eiquadprog, true, false),
            both(optim::QPSolverImplType::eiquadprog, true, true);
        std::vector<Contestant> contestants{orcaContestant(plain, *plain.scenario.controller),
                                            orcaContestant(obstacle, *obstacle.scenario.controller),
                                            orcaContestant(both, *both.scenario.controller)};
        const auto timings = timeInTurns(contestants, cycles, warmup);
        printOrcaRow("panda_obstacle (none)", *plain.scenario.controller, timings[0]);
        printOrcaRow("panda_obstacle (obstacle)", *obstacle.scenario.controller, timings[1]);
        printOrcaRow("panda_obstacle (obstacle, self)", *both.scenario.controller, timings[2]);
        collision_costs = {{"without", timings[0]}, {"obstacle avoidance", timings[1]},
                           {"obstacle avoidance and self-collision", timings[2]}};
    }
    // Walking, in turns with the standing balance of the same controller.
    std::vector<std::pair<Timing, Timing>> walking_costs;
    if (wanted("talos_walk", optim::QPSolverImplType::eiquadprog)) {
        TalosWalk walking(optim::QPSolverImplType::eiquadprog);
        TalosBalance standing(optim::QPSolverImplType::eiquadprog);
        Contestant walk{[](double) {},
                        [&walking](double t) {
                            walking.scenario.setState(); // state in, the walk's references, update, torque out
                            walking.walker->update(t);
                            const bool ok = walking.scenario.controller->update(t, 0.001);
                            (void)walking.scenario.controller->getJointTorqueCommand();
                            return ok;
                        },
                        [&walking](double dt) { walking.scenario.integrate(dt); }};
        std::vector<Contestant> contestants{walk, orcaContestant(standing, *standing.scenario.controller)};
        const auto timings = timeInTurns(contestants, cycles, warmup);
        printOrcaRow("talos_walk", *walking.scenario.controller, timings[0]);
        walking_costs.emplace_back(timings[0], timings[1]);
    }
    for (const auto& [walking, standing] : walking_costs)
        std::printf("\nwalking against standing (talos_walk against talos_balance, eiquadprog, timed in turns): "
                    "median %.1f against %.1f us, p99 %.1f against %.1f us\n",
                    walking.median, standing.median, walking.p99, standing.p99);
    if (!collision_costs.empty()) {
        std::printf("\nthe collision constraints' cost per cycle (panda_obstacle, eiquadprog, timed in turns):\n");
        for (const auto& [what, timing] : collision_costs)
            std::printf("  %s: median %.1f us, p99 %.1f us\n", what.c_str(), timing.median, timing.p99);
    }
    for (const auto& [with_log, without] : recorder_costs)
        std::printf("\nthe recorder's cost per cycle (talos_balance, eiquadprog, timed in turns): median %.1f -> "
                    "%.1f us (+%.1f), p99 %.1f -> %.1f us\n",
                    without.median, with_log.median, with_log.median - without.median, without.p99, with_log.p99);
    if (!mimic_ratios.empty()) {
        std::printf("\nmedian time, the Panda's fingers coupled (8 dofs) over independent (9 dofs), timed in "
                    "turns:\n");
        for (const auto& [what, ratio] : mimic_ratios)
            std::printf("  %s: %.2f\n", what.c_str(), ratio);
    }
    if (!levels_ratios.empty()) {
        std::printf("\nmedian time, three priority levels over one level (talos_balance, timed in turns):\n");
        for (const auto& [what, ratio] : levels_ratios)
            std::printf("  %s: %.2f\n", what.c_str(), ratio);
    }
    if (!ratios.empty()) {
        std::printf("\nmedian time, orca over TSID (timed in turns):\n");
        for (const auto& [what, ratio] : ratios)
            std::printf("  %s: %.2f\n", what.c_str(), ratio);
    }
    return 0;
}
