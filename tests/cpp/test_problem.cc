// The assembled QP against a hand-built sum.
#include "FixedFunctions.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

using namespace orca;
using optim::ControlVariable;

TEST(Problem, HessianAndGradientAreTheWeightedSumOfTwoTasks)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    std::mt19937 rng(9);
    test::setRandomState(*robot, rng);
    auto layout = std::make_shared<optim::ControlVariableMapping>(robot->getNrOfDegreesOfFreedom(), true);
    layout->addExternalWrench("left_sole_link");
    const int N = layout->getTotalSize();

    // Task 1: a Cartesian task (on the generalised acceleration).
    auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
    servo->setControlFrame("arm_right_7_link");
    servo->pid()->setProportionalGain(50.0);
    servo->setDesiredPose(test::randomPose(rng));
    task::CartesianTask cartesian("cartesian");
    cartesian.setServoController(servo);
    // Task 2: on the wrench and the joint torques together (Composite), norm weighted.
    const int n = robot->getNrOfDegreesOfFreedom();
    const Eigen::MatrixXd E2 = test::randomVector(4 * (6 + n), rng).reshaped(4, 6 + n);
    const Eigen::VectorXd f2 = test::randomVector(4, rng);
    test::FixedQuadraticTask composite("composite", ControlVariable::Composite, E2, f2);
    composite.setCompositeVariables({ControlVariable::ExternalWrench, ControlVariable::JointTorque});
    composite.setExternalWrenchIndex(0);

    std::vector<task::GenericTask*> tasks{&cartesian, &composite};
    for (auto* task : tasks) {
        task->setRobotModel(robot);
        task->setControlVariableMapping(layout);
        task->resize();
        task->activate();
        task->update(0.0, 0.001);
    }
    cartesian.setWeight(0.7);
    composite.setWeight(0.2);
    const Eigen::Vector4d W2(1.0, 2.0, 0.5, 3.0);
    composite.setNormWeights(W2);
    composite.update(0.0, 0.001);

    optim::Problem problem;
    problem.build(N, tasks, {});

    // Hand-built: embed each E into the full columns of X, then sum.
    Eigen::MatrixXd E1_full = Eigen::MatrixXd::Zero(6, N);
    E1_full.leftCols(6 + n) = cartesian.getE();
    Eigen::MatrixXd E2_full = Eigen::MatrixXd::Zero(4, N);
    E2_full.middleCols(layout->getIndex(ControlVariable::ExternalWrench, 0), 6) = E2.leftCols(6);
    E2_full.middleCols(layout->getIndex(ControlVariable::JointTorque), n) = E2.rightCols(n);
    const Eigen::MatrixXd H = 0.7 * E1_full.transpose() * E1_full + 0.2 * E2_full.transpose() * W2.asDiagonal() * E2_full;
    const Eigen::VectorXd g = 0.7 * E1_full.transpose() * cartesian.getf() + 0.2 * E2_full.transpose() * W2.asDiagonal() * f2;
    EXPECT_LT((problem.getHessian() - H).norm(), 1e-10 * H.norm());
    EXPECT_LT((problem.getGradient() - g).norm(), 1e-10 * g.norm());

    // The cost is 1/2 sum w ||E x + f||^2_W up to a constant.
    const Eigen::VectorXd x1 = test::randomVector(N, rng), x2 = test::randomVector(N, rng);
    auto taskCost = [&](const Eigen::VectorXd& x) {
        const Eigen::VectorXd r1 = E1_full * x + cartesian.getf();
        const Eigen::VectorXd r2 = E2_full * x + f2;
        return 0.5 * (0.7 * r1.squaredNorm() + 0.2 * r2.dot(W2.asDiagonal() * r2));
    };
    EXPECT_NEAR(problem.evaluateCost(x1) - problem.evaluateCost(x2), taskCost(x1) - taskCost(x2), 1e-8);
}

TEST(Problem, ConstraintsBecomeRowsAndBoundsIntersect)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    auto layout = std::make_shared<optim::ControlVariableMapping>(robot->getNrOfDegreesOfFreedom(), false);
    const int n = robot->getNrOfDegreesOfFreedom();
    const int N = layout->getTotalSize();
    std::mt19937 rng(1);

    constraint::JointTorqueLimitConstraint urdf_limits("urdf");
    constraint::JointTorqueLimitConstraint tighter("tighter");
    const Eigen::VectorXd lo = Eigen::VectorXd::Constant(n, -5.0), hi = Eigen::VectorXd::Constant(n, 100.0);
    tighter.setLimits(lo, hi);
    const Eigen::MatrixXd C = test::randomVector(3 * n, rng).reshaped(3, n);
    const Eigen::Vector3d clb(-1, 0, 2), cub(1, 0, 3);
    test::FixedLinearConstraint rows("rows", ControlVariable::JointAcceleration, C, clb, cub);
    std::vector<constraint::GenericConstraint*> constraints{&urdf_limits, &tighter, &rows};
    for (auto* c : constraints) {
        c->setRobotModel(robot);
        c->setControlVariableMapping(layout);
        c->resize();
        c->activate();
        c->update(0.0, 0.001);
    }
    optim::Problem problem;
    problem.build(N, {}, constraints);

    ASSERT_EQ(problem.getNumberOfConstraints(), 3);
    EXPECT_EQ(problem.getConstraintMatrix().leftCols(n), C);
    EXPECT_TRUE(problem.getConstraintMatrix().rightCols(n).isZero());
    EXPECT_EQ(problem.getLowerBound(), clb);
    EXPECT_EQ(problem.getUpperBound(), cub);
    const Eigen::VectorXd urdf_max = robot->getJointTorqueMax();
    EXPECT_EQ(problem.getVariableLowerBound().tail(n), lo);
    EXPECT_EQ(problem.getVariableUpperBound().tail(n), urdf_max.cwiseMin(hi));
    EXPECT_TRUE(problem.getVariableUpperBound().head(n).array().isInf().all());
}
