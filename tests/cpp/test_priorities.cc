// Strict priorities (ResolutionStrategy::MultiLevelWeighted): a cascade of
// QPs, each level optimal among the solutions that keep the levels above at
// their optimum. Checked against each level solved alone, against the
// closed form of a least-squares problem under an equality (the
// pseudo-inverse), and against the dynamics and the contacts on Talos.
#include "ConflictingPanda.h"
#include "BalanceChecks.h"
#include "TalosBalanceController.h"
#include "Backends.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <Eigen/QR>

#include <gtest/gtest.h>

#include <random>

using namespace orca;
using test::ConflictingPanda;
using test::residual;

namespace {

constexpr double kDt = 0.001;

class Priorities : public ::testing::TestWithParam<optim::QPSolverImplType> {};

INSTANTIATE_TEST_SUITE_P(Backends, Priorities,
                         test::everyBackend(),
                         [](const auto& info) { return std::string(optim::toString(info.param)); });

} // namespace

TEST_P(Priorities, TheFirstLevelIsSolvedAsIfAloneAndTheSecondIsOptimalUnderIt)
{
    for (const bool reduce : {true, false}) {
        ConflictingPanda both(optim::ResolutionStrategy::MultiLevelWeighted, GetParam());
        both.controller.setProblemReduction(reduce);
        ASSERT_TRUE(both.controller.update(0.0, kDt)) << optim::toString(both.controller.getReturnCode());
        EXPECT_EQ(both.controller.getNumberOfSolvedLevels(), 2);
        ConflictingPanda alone(optim::ResolutionStrategy::MultiLevelWeighted, GetParam(), true, false);
        ASSERT_TRUE(alone.controller.update(0.0, kDt));
        EXPECT_EQ(alone.controller.getNumberOfSolvedLevels(), 1);

        const Eigen::VectorXd x = both.controller.getSolution();
        const Eigen::VectorXd hand_residual = residual(*both.hand, x);
        const Eigen::VectorXd alone_residual = residual(*alone.hand, alone.controller.getSolution());
        EXPECT_LT(std::abs(hand_residual.norm() - alone_residual.norm()), 1e-6) << "reduce " << reduce;
        EXPECT_LT(hand_residual.norm(), 1e-5); // the hand can do what it is asked (but for the regularisation)

        // Level 1: min ||a - a_p||^2 subject to E_h a = -f_h (no limit active),
        // a = a_p + E_h^+ (-f_h - E_h a_p).
        const auto& norm = both.hand->getEuclidianNorm();
        const Eigen::MatrixXd E = norm.getNormWeights().cwiseSqrt().asDiagonal() * norm.E();
        const Eigen::VectorXd f = norm.getNormWeights().cwiseSqrt().asDiagonal() * norm.f();
        const Eigen::VectorXd a_p = -both.posture->getf();
        const Eigen::VectorXd expected = a_p + E.completeOrthogonalDecomposition().pseudoInverse() * (-f - E * a_p);
        const Eigen::VectorXd a = both.controller.getJointAccelerationCommand();
        EXPECT_LT((a - expected).norm(), 1e-6 * (1.0 + expected.norm())) << "reduce " << reduce;

        // One level, the two weighted together: the hand gives way.
        ConflictingPanda weighted(optim::ResolutionStrategy::OneLevelWeighted, GetParam());
        ASSERT_TRUE(weighted.controller.update(0.0, kDt));
        EXPECT_GT(residual(*weighted.hand, weighted.controller.getSolution()).norm(), 1e-3);
    }
}

TEST_P(Priorities, ThreeLevelsOnTalosKeepTheDynamicsAndTheContacts)
{
    auto robot = test::movingTalos();
    auto controller = test::talosBalanceController(robot, GetParam(), true, optim::ResolutionStrategy::MultiLevelWeighted);
    controller->getTask("com")->setPriorityLevel(0);
    controller->getTask("torso")->setPriorityLevel(1);
    for (const std::string name : {"momentum", "posture", "wrenches"})
        controller->getTask(name)->setPriorityLevel(2);
    // The middle level's Hessian is the torso's three rows and the 1e-8
    // regularisation: ProxQP converges there, in more than its default budget.
    if (GetParam() == optim::QPSolverImplType::proxqp)
        controller->getSolver().setIterationBudget(100000);
    ASSERT_TRUE(controller->update(0.0, kDt))
        << optim::toString(controller->getReturnCode()) << " at level " << controller->getNumberOfSolvedLevels();
    EXPECT_EQ(controller->getNumberOfSolvedLevels(), 3);

    test::expectBalanceConsistent(*controller, *robot);
    const Eigen::VectorXd& x = controller->getSolution();

    // The CoM, alone at the first level, reaches what it reaches solved alone.
    auto alone = test::talosBalanceController(robot, GetParam(), true, optim::ResolutionStrategy::MultiLevelWeighted);
    for (const std::string name : {"torso", "momentum", "posture", "wrenches"})
        alone->removeTask(name);
    ASSERT_TRUE(alone->update(0.0, kDt));
    // The last QP solved, the third level's: the first level's variables
    // (alone's only QP, the same constraints) less those the levels above hold.
    const int first_level_variables = alone->getSolvedProblem().getNumberOfVariables();
    EXPECT_GT(controller->getSolvedProblem().getNumberOfVariables(), 0);
    EXPECT_LT(controller->getSolvedProblem().getNumberOfVariables(), first_level_variables);
    const auto& com = *controller->getTask("com");
    EXPECT_LT(std::abs(residual(com, x).norm() - residual(*alone->getTask("com"), alone->getSolution()).norm()), 1e-6);
}

// The levels below the first work on the first level's variables, the
// levels above held as equalities on them: the reduced variables y, or X
// itself without the reduction (its equalities then rows of every level).
// Two first levels, one cascade: the same X, cycle after cycle, with soft
// constraints (their slacks held) among the levels.
TEST_P(Priorities, TheReducedCascadeGivesTheFullCascadesSolution)
{
    auto robot = test::movingTalos();
    const int n = robot->getNrOfDegreesOfFreedom();
    std::mt19937 rng(7);
    const auto cascade = [&](bool reduce) {
        auto c = test::talosBalanceController(robot, GetParam(), reduce, optim::ResolutionStrategy::MultiLevelWeighted);
        c->getTask("torso")->setPriorityLevel(1);
        for (const std::string name : {"momentum", "posture", "wrenches"})
            c->getTask(name)->setPriorityLevel(2);
        c->getConstraint("torque_limits")->makeSoft(1e5);
        c->getConstraint("position_limits")->makeSoft(1e3);
        if (GetParam() == optim::QPSolverImplType::proxqp)
            c->getSolver().setIterationBudget(100000);
        return c;
    };
    auto full = cascade(false);
    auto reduced = cascade(true);
    Eigen::Matrix4d base = Eigen::Matrix4d::Identity();
    base(2, 3) = 1.0;
    int compared = 0;
    for (int cycle = 0; cycle < 10; ++cycle) {
        robot->setRobotState(base, test::randomVector(n, rng, 0.02), Eigen::VectorXd::Zero(6),
                             test::randomVector(n, rng, 0.1), Eigen::Vector3d(0, 0, -9.81));
        const bool full_ok = full->update(0.001 * cycle, kDt);
        ASSERT_TRUE(reduced->update(0.001 * cycle, kDt))
            << optim::toString(reduced->getReturnCode()) << " at level " << reduced->getNumberOfSolvedLevels()
            << " cycle " << cycle;
        EXPECT_EQ(reduced->getNumberOfSolvedLevels(), 3);
        // The full cascade, with its held rows as equality constraints, is
        // the harder problem for ProxQP: it may run out of iterations there.
        if (!full_ok && GetParam() == optim::QPSolverImplType::proxqp)
            continue;
        ASSERT_TRUE(full_ok) << optim::toString(full->getReturnCode()) << " cycle " << cycle;
        ++compared;
        const Eigen::VectorXd& x = full->getSolution();
        const Eigen::VectorXd& xr = reduced->getSolution();
        if (GetParam() == optim::QPSolverImplType::eiquadprog) {
            EXPECT_LT((xr - x).norm(), 1e-8 * (1.0 + x.norm())) << "cycle " << cycle;
            continue;
        }
        // The iterative backends stop at a tolerance: level by level, as
        // good a residual of each level's tasks.
        for (const std::string name : {"com", "torso"})
            EXPECT_NEAR(residual(*reduced->getTask(name), xr).norm(), residual(*full->getTask(name), x).norm(),
                        1e-5 * (1.0 + residual(*full->getTask(name), x).norm()))
                << name << " cycle " << cycle;
    }
    EXPECT_GE(compared, 8);
}
