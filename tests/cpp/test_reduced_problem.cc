// The problem the solver gets (every equality eliminated, see
// src/optim/ReducedProblem.h) has the minimiser of the full one: on random
// instances both give the same X, on every backend.
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

using namespace orca;

namespace {

/// Talos on two contacts with the balance tasks and every limit, at a random
/// near-standing state.
std::unique_ptr<optim::Controller> talosController(std::shared_ptr<robot::RobotModel> robot,
                                                   optim::QPSolverImplType solver, bool reduce)
{
    auto controller = std::make_unique<optim::Controller>("talos", robot, optim::ResolutionStrategy::OneLevelWeighted,
                                                          solver);
    controller->setProblemReduction(reduce);
    for (const std::string foot : {"left_sole_link", "right_sole_link"}) {
        auto contact = controller->addConstraint<constraint::Contact>(foot);
        contact->setContactFrame(foot);
        contact->setFrictionCoeff(0.6);
        contact->setContactRectangle(-0.09, 0.09, -0.05, 0.05);
        contact->setNormalForceLimits(10.0, 1500.0);
    }
    auto com = controller->addTask<task::CoMTask>("com");
    com->pid()->setProportionalGain(50.0);
    com->setDesired(robot->getCenterOfMassPosition() + Eigen::Vector3d(0.0, 0.05, -0.02), Eigen::Vector3d::Zero(),
                    Eigen::Vector3d::Zero());
    auto servo = std::make_shared<common::CartesianAccelerationPID>("torso_servo");
    servo->setControlFrame("torso_2_link");
    servo->pid()->setProportionalGain(30.0);
    auto torso = controller->addTask<task::CartesianTask>("torso");
    torso->setServoController(servo);
    torso->setSelection((math::Vector6d() << 0, 0, 0, 1, 1, 1).finished());
    torso->setWeight(0.1);
    controller->addTask<task::AngularMomentumTask>("momentum")->setWeight(1e-3);
    auto posture = controller->addTask<task::JointAccelerationTask>("posture");
    posture->setWeight(1e-2);
    posture->pid()->setProportionalGain(20.0);
    controller->addTask<task::RegularisationTask<optim::ControlVariable::ExternalWrenches>>("wrenches")->setWeight(1e-7);
    controller->addConstraint<constraint::JointTorqueLimitConstraint>("torque_limits");
    controller->addConstraint<constraint::JointPositionLimitConstraint>("position_limits");
    controller->addConstraint<constraint::JointVelocityLimitConstraint>("velocity_limits");
    controller->activateTasksAndConstraints();
    return controller;
}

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
        auto full = talosController(robot, GetParam(), false);
        auto reduced = talosController(robot, GetParam(), true);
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

TEST_P(ReducedProblem, GivesTheSolutionOfTheFullProblemOnThePandaWithActiveLimits)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    std::mt19937 rng(52);
    const double tolerance = GetParam() == optim::QPSolverImplType::eiquadprog ? 1e-8 : 1e-5;
    for (int trial = 0; trial < 20; ++trial) {
        test::setRandomState(*robot, rng);
        const Eigen::Matrix4d target = test::randomPose(rng);
        Eigen::VectorXd solutions[2];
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
            ASSERT_TRUE(controller.update(0.0, 0.001)) << optim::toString(controller.getReturnCode());
            solutions[reduce] = controller.getSolution();
        }
        EXPECT_LT((solutions[1] - solutions[0]).norm(), tolerance * (1.0 + solutions[0].norm())) << "trial " << trial;
    }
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
                         ::testing::Values(optim::QPSolverImplType::proxqp, optim::QPSolverImplType::eiquadprog,
                                           optim::QPSolverImplType::qpOASES),
                         [](const auto& info) { return std::string(optim::toString(info.param)); });
