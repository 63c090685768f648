// Every solve is bounded by an iteration budget and, if set, a time budget:
// running out is reported, the command stays what it was, and no backend
// runs on (ProxQP took tens of seconds on some infeasible problems before).
#include "TalosBalanceController.h"
#include "Backends.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>

using namespace orca;

namespace {

class SolverBudgets : public ::testing::TestWithParam<optim::QPSolverImplType> {};

INSTANTIATE_TEST_SUITE_P(Backends, SolverBudgets,
                         test::everyBackend(),
                         [](const auto& info) { return std::string(optim::toString(info.param)); });

/// Talos standing upright on both feet, or upside down (its weight would have
/// to pull on the soles: infeasible with a minimum normal force).
void setStanding(robot::RobotModel& robot, bool upside_down)
{
    const int n = robot.getNrOfDegreesOfFreedom();
    Eigen::Matrix4d base = Eigen::Matrix4d::Identity();
    base(2, 3) = 1.0;
    if (upside_down)
        base.topLeftCorner<3, 3>() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    robot.setRobotState(base, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(n),
                        Eigen::Vector3d(0, 0, -9.81));
}

double secondsOf(optim::Controller& controller, double time)
{
    const auto start = std::chrono::steady_clock::now();
    controller.update(time, 0.001);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

TEST_P(SolverBudgets, AnInfeasibleProblemEndsWithinTheTimeBudget)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    setStanding(*robot, false);
    auto controller = test::talosBalanceController(robot, GetParam());
    ASSERT_TRUE(controller->update(0.0, 0.001)) << optim::toString(controller->getReturnCode());
    const Eigen::VectorXd last_good = controller->getJointTorqueCommand();

    controller->getSolver().setTimeBudget(0.002);
    setStanding(*robot, true);
    const double seconds = secondsOf(*controller, 0.001);
    const auto code = controller->getReturnCode();
    EXPECT_TRUE(code == optim::ReturnCode::PrimalInfeasible || code == optim::ReturnCode::TimeBudgetExceeded ||
                code == optim::ReturnCode::MaxIterationsReached)
        << optim::toString(code);
    // The budget, one round of ProxQP's iterations and the rest of the cycle,
    // about 10 ms here (a loaded machine may double it); without the time
    // budget ProxQP spends 0.2 s on this problem, all of its 1000 iterations.
    EXPECT_LT(seconds, 0.05) << optim::toString(code);
    EXPECT_LE(controller->getSolver().getSolveTime(), seconds);
    EXPECT_EQ(controller->getJointTorqueCommand(), last_good);
}

TEST_P(SolverBudgets, TooFewIterationsAreReportedAndEnoughSolve)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    setStanding(*robot, false);
    auto controller = test::talosBalanceController(robot, GetParam());
    controller->getSolver().setIterationBudget(1);
    EXPECT_FALSE(controller->update(0.0, 0.001));
    EXPECT_EQ(controller->getReturnCode(), optim::ReturnCode::MaxIterationsReached);
    EXPECT_TRUE(controller->getJointTorqueCommand().allFinite());
    controller->getSolver().setIterationBudget(1000);
    EXPECT_TRUE(controller->update(0.001, 0.001)) << optim::toString(controller->getReturnCode());
}

TEST_P(SolverBudgets, ALateSolutionIsRefusedAndTheCommandKept)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    setStanding(*robot, false);
    auto controller = test::talosBalanceController(robot, GetParam());
    ASSERT_TRUE(controller->update(0.0, 0.001)) << optim::toString(controller->getReturnCode());
    const Eigen::VectorXd last_good = controller->getJointTorqueCommand();
    controller->getSolver().setTimeBudget(1e-9); // no solve is that fast
    EXPECT_FALSE(controller->update(0.001, 0.001));
    EXPECT_EQ(controller->getReturnCode(), optim::ReturnCode::TimeBudgetExceeded);
    EXPECT_EQ(controller->getJointTorqueCommand(), last_good);
    EXPECT_GT(controller->getSolver().getSolveTime(), 1e-9);
    controller->getSolver().setTimeBudget(0.0); // none
    EXPECT_TRUE(controller->update(0.002, 0.001)) << optim::toString(controller->getReturnCode());
}

TEST(SolverBudgets, AreCheckedWhenSet)
{
    auto solver = optim::QPSolver::create(optim::QPSolverImplType::eiquadprog);
    EXPECT_THROW(solver->setIterationBudget(0), Error);
    EXPECT_THROW(solver->setIterationBudget(-3), Error);
    EXPECT_THROW(solver->setTimeBudget(-1e-3), Error);
    EXPECT_THROW(solver->setTimeBudget(std::numeric_limits<double>::quiet_NaN()), Error);
    EXPECT_THROW(solver->setTimeBudget(std::numeric_limits<double>::infinity()), Error);
    EXPECT_EQ(solver->getIterationBudget(), 1000);
    EXPECT_EQ(solver->getTimeBudget(), 0.0);
}
