// The problem the solver gets (every equality eliminated, see
// src/optim/QPAssembler.h) has the minimiser of the full one: on random
// instances both give the same X, on every backend.
#include "FixedFunctions.h"
#include "TalosBalanceController.h"
#include "Backends.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

using namespace orca;

namespace {

class ReducedProblem : public ::testing::TestWithParam<optim::QPSolverImplType> {};

} // namespace

TEST_P(ReducedProblem, GivesTheSolutionOfTheFullProblemOnTalos)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    const int n = robot->getNrOfDegreesOfFreedom();
    std::mt19937 rng(51);
    // eiquadprog is an exact active-set method: both solutions agree to
    // round-off. The iterative backends agree to their tolerance.
    const double tolerance = GetParam() == optim::QPSolverImplType::eiquadprog ? 1e-8 : 1e-5;
    int compared = 0;
    for (int trial = 0; trial < 20; ++trial) {
        robot->setRobotState(test::randomPose(rng), test::randomVector(n, rng, 0.1), test::randomVector(6, rng, 0.2),
                             test::randomVector(n, rng, 0.3), Eigen::Vector3d(0, 0, -9.81));
        auto full = test::talosBalanceController(robot, GetParam(), false);
        auto reduced = test::talosBalanceController(robot, GetParam(), true);
        // Wherever the full problem is solved the reduced one is too (ProxQP
        // sometimes fails on the full problem, with its 56 equalities, where
        // the reduced one succeeds).
        const bool full_ok = full->update(0.0, 0.001);
        const bool reduced_ok = reduced->update(0.0, 0.001);
        if (!full_ok)
            continue;
        ASSERT_TRUE(reduced_ok) << optim::toString(reduced->getReturnCode());
        ++compared;
        const Eigen::VectorXd& x = full->getSolution();
        EXPECT_LT((reduced->getSolution() - x).norm(), tolerance * (1.0 + x.norm())) << "trial " << trial;
        // Far fewer variables, and no equality left.
        const auto& solved = reduced->getSolvedProblem();
        EXPECT_EQ(solved.getNumberOfVariables(), full->getProblem().getNumberOfVariables() - 56);
        EXPECT_TRUE((solved.getLowerBound().array() != solved.getUpperBound().array()).all());
    }
    EXPECT_GE(compared, 15);
}

// One controller kept over cycles keeps its choice of pivot variables while
// it stays good, and chooses again when the state has moved far: at every
// cycle the solution is still the full problem's.
TEST_P(ReducedProblem, KeepsGivingTheFullSolutionAsTheStateMovesFromCycleToCycle)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    const int n = robot->getNrOfDegreesOfFreedom();
    std::mt19937 rng(53);
    // The base upright (a random orientation puts gravity outside the
    // friction cones: infeasible), tilted and moved at random.
    const auto basePose = [&](double spread) {
        const Eigen::VectorXd r = test::randomVector(6, rng, spread);
        Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
        pose.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(0.2 * r[0], Eigen::Vector3d::UnitX()) *
                                      Eigen::AngleAxisd(0.2 * r[1], Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(r[2], Eigen::Vector3d::UnitZ()))
                                         .toRotationMatrix();
        pose.topRightCorner<3, 1>() = r.tail<3>();
        return pose;
    };
    robot->setRobotState(basePose(1.0), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(6),
                         Eigen::VectorXd::Zero(n), Eigen::Vector3d(0, 0, -9.81));
    auto full = test::talosBalanceController(robot, GetParam(), false);
    auto reduced = test::talosBalanceController(robot, GetParam(), true);
    int compared = 0;
    for (int cycle = 0; cycle < 30; ++cycle) {
        // Small steps, then a jump to an unrelated state every tenth cycle.
        const double spread = cycle % 10 == 9 ? 1.0 : 0.05;
        robot->setRobotState(basePose(spread), test::randomVector(n, rng, 0.1 * spread),
                             test::randomVector(6, rng, 0.2 * spread), test::randomVector(n, rng, 0.3 * spread),
                             Eigen::Vector3d(0, 0, -9.81));
        const bool full_ok = full->update(0.001 * cycle, 0.001);
        const bool reduced_ok = reduced->update(0.001 * cycle, 0.001);
        if (!full_ok)
            continue;
        ASSERT_TRUE(reduced_ok) << optim::toString(reduced->getReturnCode()) << " at cycle " << cycle;
        ++compared;
        const Eigen::VectorXd& x = full->getSolution();
        if (GetParam() == optim::QPSolverImplType::eiquadprog) {
            EXPECT_LT((reduced->getSolution() - x).norm(), 1e-8 * (1.0 + x.norm())) << "cycle " << cycle;
            continue;
        }
        // The iterative backends stop at a tolerance on the residuals: where
        // the cost is nearly flat (how the weight is shared between the
        // feet, regularised at 1e-7) that leaves solutions far apart whose
        // costs agree. So: as good a cost, and every constraint holding.
        const auto& problem = full->getProblem();
        const double cost = problem.evaluateCost(x);
        EXPECT_NEAR(problem.evaluateCost(reduced->getSolution()), cost, 1e-5 * (1.0 + std::abs(cost)))
            << "cycle " << cycle;
        const Eigen::VectorXd& xr = reduced->getSolution();
        const Eigen::VectorXd Ax = problem.getConstraintMatrix() * xr;
        const double slack = 1e-6 * (1.0 + xr.cwiseAbs().maxCoeff());
        EXPECT_TRUE((Ax.array() >= problem.getLowerBound().array() - slack).all() &&
                    (Ax.array() <= problem.getUpperBound().array() + slack).all() &&
                    (xr.array() >= problem.getVariableLowerBound().array() - slack).all() &&
                    (xr.array() <= problem.getVariableUpperBound().array() + slack).all())
            << "cycle " << cycle;
    }
    EXPECT_GE(compared, 25);
}

// The same contact twice: 12 of the equalities repeat others. The partition
// leaves them out, and they still hold at the solution.
TEST_P(ReducedProblem, RedundantEqualitiesAreLeftOutAndStillHold)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    const int n = robot->getNrOfDegreesOfFreedom();
    std::mt19937 rng(54);
    robot->setRobotState(test::randomPose(rng), test::randomVector(n, rng, 0.1), test::randomVector(6, rng, 0.2),
                         test::randomVector(n, rng, 0.3), Eigen::Vector3d(0, 0, -9.81));
    auto controller = test::talosBalanceController(robot, GetParam(), true);
    auto again = controller->addConstraint<constraint::Contact>("left_again");
    again->setContactFrame("left_sole_link");
    again->setFrictionCoeff(0.6);
    again->setContactRectangle(-0.09, 0.09, -0.05, 0.05);
    again->setNormalForceLimits(10.0, 1500.0);
    again->activate();
    ASSERT_TRUE(controller->update(0.0, 0.001)) << optim::toString(controller->getReturnCode());
    ASSERT_TRUE(controller->update(0.001, 0.001)) << optim::toString(controller->getReturnCode());
    // 6 more wrench variables; 6 + 3 x 6 equalities (besides the 38 giving
    // the torques), of which 18 are independent.
    const auto& full = controller->getProblem();
    EXPECT_EQ(controller->getSolvedProblem().getNumberOfVariables(), full.getNumberOfVariables() - 38 - 18);
    const Eigen::VectorXd& x = controller->getSolution();
    const Eigen::VectorXd Ax = full.getConstraintMatrix() * x;
    const double scale = 1.0 + x.cwiseAbs().maxCoeff();
    for (int i = 0; i < full.getNumberOfConstraints(); ++i) {
        if (full.getLowerBound()[i] != full.getUpperBound()[i])
            continue;
        EXPECT_NEAR(Ax[i], full.getLowerBound()[i], 1e-8 * scale) << "equality row " << i;
    }
}

TEST_P(ReducedProblem, GivesTheSolutionOfTheFullProblemOnThePandaWithActiveLimits)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    std::mt19937 rng(52);
    const double tolerance = GetParam() == optim::QPSolverImplType::eiquadprog ? 1e-8 : 1e-5;
    int feasible = 0, active = 0; // trials solved, and of them with a torque at its limit
    for (int trial = 0; trial < 20; ++trial) {
        test::setRandomState(*robot, rng);
        const Eigen::Matrix4d target = test::randomPose(rng);
        Eigen::VectorXd solutions[2];
        bool solved[2];
        std::string codes[2];
        bool torque_limit_active = false;
        for (int reduce = 0; reduce < 2; ++reduce) {
            optim::Controller controller("panda", robot, optim::ResolutionStrategy::OneLevelWeighted, GetParam());
            controller.setProblemReduction(reduce == 1);
            auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
            servo->setControlFrame("panda_hand");
            servo->pid()->setProportionalGain(500.0);
            servo->setDesiredPose(target);
            controller.addTask<task::CartesianTask>("hand")->setServoController(servo);
            controller.addTask<task::JointAccelerationTask>("posture")->setWeight(1e-4);
            controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque_limits")
                ->setLimits(Eigen::VectorXd::Constant(n, -15.0), Eigen::VectorXd::Constant(n, 15.0));
            controller.addConstraint<constraint::JointAccelerationLimitConstraint>("acceleration_limits")
                ->setLimits(Eigen::VectorXd::Constant(n, -10.0), Eigen::VectorXd::Constant(n, 10.0));
            controller.activateTasksAndConstraints();
            solved[reduce] = controller.update(0.0, 0.001);
            codes[reduce] = optim::toString(controller.getReturnCode());
            solutions[reduce] = controller.getSolution();
            torque_limit_active = controller.getJointTorqueCommand().cwiseAbs().maxCoeff() > 15.0 - 1e-6;
        }
        // Some random states need more torque against gravity than the limits
        // allow: both problems must then say so.
        ASSERT_EQ(solved[0], solved[1]) << "trial " << trial << ": " << codes[0] << ", reduced " << codes[1];
        if (!solved[0])
            continue;
        ++feasible;
        active += torque_limit_active ? 1 : 0;
        EXPECT_LT((solutions[1] - solutions[0]).norm(), tolerance * (1.0 + solutions[0].norm())) << "trial " << trial;
    }
    EXPECT_GE(feasible, 15);
    EXPECT_GE(active, 5);
}



TEST_P(ReducedProblem, ContradictoryEqualitiesAreReportedAndAFullyDeterminedXIsChecked)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    robot->setRobotState(0.5 * (robot->getJointPosMin() + robot->getJointPosMax()), Eigen::VectorXd::Zero(n));
    optim::Controller controller("panda", robot, optim::ResolutionStrategy::OneLevelWeighted, GetParam());
    // The accelerations fixed by their bounds: X is determined, nothing is left to optimise.
    auto acceleration = controller.addConstraint<constraint::JointAccelerationLimitConstraint>("fixed");
    acceleration->setLimits(Eigen::VectorXd::Constant(n, 0.5), Eigen::VectorXd::Constant(n, 0.5));
    auto torque = controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque_limits");
    controller.activateTasksAndConstraints();
    ASSERT_TRUE(controller.update(0.0, 0.001)) << optim::toString(controller.getReturnCode());
    EXPECT_EQ(controller.getSolvedProblem().getNumberOfVariables(), 0);
    const Eigen::VectorXd expected =
        robot->getMassMatrix() * Eigen::VectorXd::Constant(n, 0.5) + robot->getGeneralizedBiasForces();
    EXPECT_LT((controller.getJointTorqueCommand() - expected).norm(), 1e-9 * expected.norm());
    // ... and infeasible when the torques it implies break their limits.
    torque->setLimits(Eigen::VectorXd::Constant(n, -1e-3), Eigen::VectorXd::Constant(n, 1e-3));
    EXPECT_FALSE(controller.update(0.001, 0.001));
    EXPECT_EQ(controller.getReturnCode(), optim::ReturnCode::PrimalInfeasible);
    // Two contradictory equalities on the same acceleration.
    auto other = std::make_shared<constraint::JointAccelerationLimitConstraint>("contradiction");
    controller.addConstraint(other);
    torque->deactivate();
    other->setLimits(Eigen::VectorXd::Constant(n, 0.7), Eigen::VectorXd::Constant(n, 0.7));
    other->activate();
    EXPECT_FALSE(controller.update(0.002, 0.001));
    EXPECT_EQ(controller.getReturnCode(), optim::ReturnCode::PrimalInfeasible);
}

INSTANTIATE_TEST_SUITE_P(Backends, ReducedProblem,
                         test::everyBackend(),
                         [](const auto& info) { return std::string(optim::toString(info.param)); });

namespace {
/// An equality on the joint accelerations that declares it gives them.
class DeterminingConstraint : public test::FixedLinearConstraint {
public:
    using FixedLinearConstraint::FixedLinearConstraint;
    optim::DeterminedColumns determinedColumns() const override { return {0, getSegments().front()}; }
};
} // namespace

// Rows that give columns of X outright are substituted, not solved for;
// each block must involve no column another block gives. The dynamics gives
// the torques from the accelerations: rows declaring that they give either
// are refused, and the message names both constraints.
TEST(DeterminedColumns, ADeclarationThatContradictsTheDynamicsIsRefusedByName)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    std::mt19937 rng(55);
    test::setRandomState(*robot, rng);
    const Eigen::VectorXd b = test::randomVector(n, rng);
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    for (const auto variable : {optim::ControlVariable::JointAcceleration, optim::ControlVariable::JointTorque}) {
        optim::Controller controller("panda", robot, optim::ResolutionStrategy::OneLevelWeighted,
                                     optim::QPSolverImplType::eiquadprog);
        controller.addTask<task::JointAccelerationTask>("posture");
        controller.addConstraint(std::make_shared<DeterminingConstraint>("declared", variable, I, b, b));
        controller.activateTasksAndConstraints();
        EXPECT_FALSE(controller.update(0.0, 0.001));
        EXPECT_EQ(controller.getReturnCode(), optim::ReturnCode::InvalidInput);
        const std::string& message = controller.getErrorMessage();
        EXPECT_NE(message.find("'declared'"), std::string::npos) << message;
        EXPECT_NE(message.find("'DynamicsEquation'"), std::string::npos) << message;
        EXPECT_TRUE(std::isfinite(controller.getJointTorqueCommand().sum()));
        // Undeclared, the same rows are an equality like any other.
        controller.removeConstraint("declared");
        auto plain = std::make_shared<test::FixedLinearConstraint>("plain", variable, I, b, b);
        controller.addConstraint(plain);
        plain->activate();
        ASSERT_TRUE(controller.update(0.001, 0.001)) << optim::toString(controller.getReturnCode());
    }
}
