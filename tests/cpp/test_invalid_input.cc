// Bad input in the control loop is refused, never thrown: a state with a NaN,
// an infinity, a wrong size or a base pose that is not a rigid transform, and
// a task or constraint that computes a NaN, each make update() return false
// with ReturnCode::InvalidInput and a message naming the input, while the
// command stays finite and within the torque limits; the next valid cycle
// solves again.
#include "TalosBalanceController.h"
#include "Backends.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

#include <functional>
#include <limits>

using namespace orca;

namespace {

constexpr double kDt = 0.001;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class InvalidInput : public ::testing::TestWithParam<optim::QPSolverImplType> {};

INSTANTIATE_TEST_SUITE_P(Backends, InvalidInput,
                         test::everyBackend(),
                         [](const auto& info) { return std::string(optim::toString(info.param)); });

/// update() after `input` fails with InvalidInput and a message holding
/// `fragment`, without throwing, and the command is finite and limited.
void expectRefused(optim::Controller& controller, const robot::RobotModel& robot, double time,
                   const std::function<void()>& input, const std::string& fragment)
{
    bool solved = true;
    EXPECT_NO_THROW(input()) << fragment;
    EXPECT_NO_THROW(solved = controller.update(time, kDt)) << fragment;
    EXPECT_FALSE(solved) << fragment;
    EXPECT_EQ(controller.getReturnCode(), optim::ReturnCode::InvalidInput) << fragment;
    EXPECT_NE(controller.getErrorMessage().find(fragment), std::string::npos)
        << "'" << fragment << "' not in: " << controller.getErrorMessage();
    const Eigen::VectorXd& command = controller.getJointTorqueCommand();
    EXPECT_TRUE(command.allFinite()) << fragment;
    EXPECT_TRUE((command.cwiseAbs().array() <= robot.getJointTorqueMax().array()).all()) << fragment;
}

/// A user's posture task that can be made to compute a NaN.
class FaultyTask : public task::GenericTask {
public:
    explicit FaultyTask(std::string name) : GenericTask(std::move(name), optim::ControlVariable::JointAcceleration) {}
    double value = 0.0;

protected:
    void onResize() override { euclidianNorm().resize(getVariableSize(), getVariableSize()); }
    void onUpdateAffineFunction(double, double) override
    {
        euclidianNorm().E().setIdentity();
        euclidianNorm().f().setConstant(value);
    }
};

/// A user's constraint on the joint torques whose C can be made infinite.
class FaultyConstraint : public constraint::GenericConstraint {
public:
    explicit FaultyConstraint(std::string name) : GenericConstraint(std::move(name), optim::ControlVariable::JointTorque)
    {
    }
    double coefficient = 1.0;

protected:
    void onResize() override { constraintFunction().resize(1, getVariableSize()); }
    void onUpdateConstraintFunction(double, double) override
    {
        constraintFunction().C().setConstant(coefficient);
        constraintFunction().lowerBound().setConstant(-1e4);
        constraintFunction().upperBound().setConstant(1e4);
    }
};

} // namespace

TEST_P(InvalidInput, AFixedBaseStateWithANaNAnInfinityOrAWrongSizeIsRefused)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    optim::Controller controller("c", robot, optim::ResolutionStrategy::OneLevelWeighted, GetParam());
    controller.addTask<task::JointAccelerationTask>("posture");
    controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
    controller.activateTasksAndConstraints();
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.1), v = Eigen::VectorXd::Zero(n);
    robot->setRobotState(q, v);
    ASSERT_TRUE(controller.update(0.0, kDt));

    double time = kDt;
    for (const double bad : {kNaN, kInf, -kInf}) {
        Eigen::VectorXd q_bad = q, v_bad = v;
        q_bad[3] = bad;
        v_bad[5] = bad;
        expectRefused(controller, *robot, time += kDt, [&] { robot->setRobotState(q_bad, v); }, "not finite");
        expectRefused(controller, *robot, time += kDt, [&] { robot->setRobotState(q, v_bad); }, "not finite");
        EXPECT_FALSE(robot->isStateValid());
        EXPECT_EQ(robot->getJointPos(), q); // the last valid state is kept
    }
    expectRefused(controller, *robot, time += kDt,
                  [&] { robot->setRobotState(Eigen::VectorXd::Zero(n - 1), v); },
                  "the joint position vector has size 7, expected 8");
    expectRefused(controller, *robot, time += kDt,
                  [&] { robot->setRobotState(q, Eigen::VectorXd::Zero(n + 2)); },
                  "the joint velocity vector has size 10, expected 8");
    EXPECT_NE(robot->getStateError().find("RobotModel"), std::string::npos) << robot->getStateError();

    robot->setRobotState(q, v);
    EXPECT_TRUE(robot->isStateValid());
    EXPECT_TRUE(robot->getStateError().empty());
    EXPECT_TRUE(controller.update(time += kDt, kDt)) << optim::toString(controller.getReturnCode());
}

TEST_P(InvalidInput, AFloatingBaseStateMustHaveARigidBasePose)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    const int n = robot->getNrOfDegreesOfFreedom();
    Eigen::Matrix4d base = Eigen::Matrix4d::Identity();
    base(2, 3) = 1.0;
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n);
    const math::Vector6d twist = math::Vector6d::Zero();
    const Eigen::Vector3d gravity(0, 0, -9.81);
    robot->setRobotState(base, q, twist, v, gravity);
    auto controller = test::talosBalanceController(robot, GetParam());
    ASSERT_TRUE(controller->update(0.0, kDt)) << optim::toString(controller->getReturnCode());

    double time = 0.0;
    const auto refuse = [&](const Eigen::Matrix4d& pose, const std::string& fragment) {
        expectRefused(*controller, *robot, time += kDt, [&] { robot->setRobotState(pose, q, twist, v, gravity); },
                      fragment);
    };
    Eigen::Matrix4d squashed = base;
    squashed(0, 0) = 2.0;
    refuse(squashed, "rotation is not a rotation");
    Eigen::Matrix4d mirrored = base; // orthogonal, but a reflection
    mirrored(1, 1) = -1.0;
    refuse(mirrored, "rotation is not a rotation");
    Eigen::Matrix4d sheared = base;
    sheared(3, 0) = 0.5;
    refuse(sheared, "last row");
    Eigen::Matrix4d lost = base;
    lost(0, 3) = kNaN;
    refuse(lost, "base pose");
    expectRefused(*controller, *robot, time += kDt,
                  [&] { robot->setRobotState(base, q, twist, v, Eigen::Vector3d(0, kInf, 0)); }, "gravity");
    expectRefused(*controller, *robot, time += kDt, [&] { robot->setRobotState(q, v); }, "floating base");

    robot->setRobotState(base, q, twist, v, gravity);
    EXPECT_TRUE(controller->update(time += kDt, kDt)) << optim::toString(controller->getReturnCode());
}

TEST_P(InvalidInput, ATaskOrConstraintThatComputesANaNIsNamed)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    for (const bool reduce : {true, false}) {
        optim::Controller controller("c", robot, optim::ResolutionStrategy::OneLevelWeighted, GetParam());
        controller.setProblemReduction(reduce);
        auto task = controller.addTask<FaultyTask>("user_posture");
        auto constraint = controller.addConstraint<FaultyConstraint>("user_limit");
        controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
        controller.activateTasksAndConstraints();
        robot->setRobotState(Eigen::VectorXd::Constant(n, 0.1), Eigen::VectorXd::Zero(n));
        ASSERT_TRUE(controller.update(0.0, kDt));

        for (const double bad : {kNaN, kInf}) {
            expectRefused(controller, *robot, kDt, [&] { task->value = bad; }, "task 'user_posture'");
            task->value = 0.0;
            expectRefused(controller, *robot, 2 * kDt, [&] { constraint->coefficient = bad; },
                          "constraint 'user_limit'");
            constraint->coefficient = 1.0;
        }
        EXPECT_TRUE(controller.update(3 * kDt, kDt)) << optim::toString(controller.getReturnCode());
    }
}
