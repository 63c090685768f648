// Bad configuration gets an orca::Error naming what was wrong and what was
// expected (bad input in the control loop: test_invalid_input.cc).
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

#include <limits>

using namespace orca;

namespace {
/// Runs f, expects an orca::Error whose message contains every fragment.
template <class F>
void expectError(F&& f, std::initializer_list<std::string> fragments)
{
    try {
        f();
        ADD_FAILURE() << "no orca::Error thrown";
    } catch (const Error& e) {
        const std::string message = e.what();
        for (const auto& fragment : fragments)
            EXPECT_NE(message.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << message;
    }
}
} // namespace

TEST(Errors, MissingUrdfFile)
{
    robot::RobotModel robot("r");
    expectError([&] { robot.loadModelFromFile("/nonexistent/robot.urdf"); }, {"/nonexistent/robot.urdf", "readable file"});
    expectError([&] { robot.loadModelFromFile("package://no_such_package/robot.urdf"); }, {"no_such_package", "not found"});
}

TEST(Errors, MalformedUrdf)
{
    robot::RobotModel robot("r");
    expectError([&] { robot.loadModelFromString("<robot name='x'><link name='a'></robot"); }, {"not a valid URDF"});
    expectError([&] { robot.loadModelFromString("this is not xml"); }, {"not a valid URDF"});
    const std::string joint = "<joint name='J' type='revolute'><parent link='P'/><child link='C'/>"
                              "<axis xyz='0 0 1'/><limit effort='1' velocity='1' lower='-1' upper='1'/></joint>";
    const auto with = [&](const std::string& j, const std::string& p, const std::string& c) {
        std::string text = joint;
        text.replace(text.find("'J'"), 3, "'" + j + "'");
        text.replace(text.find("'P'"), 3, "'" + p + "'");
        text.replace(text.find("'C'"), 3, "'" + c + "'");
        return text;
    };
    expectError([&] {
        robot.loadModelFromString("<robot name='x'><link name='a'/><link name='b'/><link name='c'/>" +
                                  with("ab", "a", "b") + with("cb", "c", "b") + "</robot>");
    }, {"link 'b' is the child of joints 'ab' and 'cb'", "tree"});
    expectError([&] {
        robot.loadModelFromString("<robot name='x'><link name='a'/><link name='b'/>" + with("ab", "a", "b") +
                                  with("ba", "b", "a") + "</robot>");
    }, {"come back to it", "tree"});
    EXPECT_FALSE(robot.isInitialized());
    expectError([&] { robot.getMassMatrix(); }, {"loadModelFromFile"});
}

TEST(Errors, UnknownFrame)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    expectError([&] { robot->getTransform("panda_wrist"); }, {"unknown frame 'panda_wrist'", "panda_hand"});
    optim::Controller controller("c", robot);
    auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
    servo->setControlFrame("not_a_frame");
    auto task = std::make_shared<task::CartesianTask>("reach");
    task->setServoController(servo);
    expectError([&] { controller.addTask(task); }, {"not_a_frame"});
}

TEST(Errors, WrongVectorSizes)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    // (A state of the wrong size is refused without throwing: test_invalid_input.cc.)
    optim::Controller controller("c", robot);
    auto limits = controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
    expectError([&] { limits->setLimits(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(3)); }, {"torque", "size 3", "expected 8"});
    expectError([&] { limits->setLimits(Eigen::VectorXd::Ones(n), Eigen::VectorXd::Zero(n)); }, {"min <= max"});
    auto posture = controller.addTask<task::JointAccelerationTask>("posture");
    expectError([&] { posture->setDesired(Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(4)); },
                {"posture", "size 4", "expected 8"});
    expectError([&] { posture->pid()->setProportionalGain(Eigen::VectorXd::Ones(3)); }, {"proportional gain", "expected 8"});
}

TEST(Errors, UnknownOrDuplicateNames)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    optim::Controller controller("c", robot);
    controller.addTask<task::JointAccelerationTask>("posture");
    expectError([&] { controller.getTask("postur"); }, {"no task named 'postur'", "posture"});
    expectError([&] { controller.removeConstraint("limits"); }, {"no constraint named 'limits'"});
    expectError([&] { controller.addTask<task::JointAccelerationTask>("posture"); }, {"already added"});
    expectError([] { optim::Controller("c", std::make_shared<robot::RobotModel>()); }, {"must be loaded"});
}

namespace {
/// A user's task that fails while updating.
class ThrowingTask : public task::GenericTask {
public:
    explicit ThrowingTask(std::string name) : GenericTask(std::move(name), optim::ControlVariable::JointTorque) {}

protected:
    void onResize() override { euclidianNorm().resize(getVariableSize(), getVariableSize()); }
    void onUpdateAffineFunction(double, double) override { throw Error("sensor unavailable"); }
};
} // namespace

TEST(Errors, ATaskThatThrowsFailsTheCycleInsteadOfEscaping)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    optim::Controller controller("c", robot);
    controller.addTask<task::JointAccelerationTask>("posture");
    controller.activateTasksAndConstraints();
    ASSERT_TRUE(controller.update(0.0, 0.001));
    const Eigen::VectorXd last_good = controller.getJointTorqueCommand();
    controller.addTask<ThrowingTask>("throwing")->activate();
    bool ok = true;
    EXPECT_NO_THROW(ok = controller.update(0.001, 0.001));
    EXPECT_FALSE(ok);
    EXPECT_EQ(controller.getReturnCode(), optim::ReturnCode::TaskFailure);
    EXPECT_NE(controller.getErrorMessage().find("sensor unavailable"), std::string::npos);
    EXPECT_EQ(controller.getJointTorqueCommand(), last_good);
}

TEST(Errors, ARobotModelIsLoadedOnce)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    expectError([&] { robot->loadModelFromFile(test::kTalosUrdf); }, {"already holds", "panda.urdf", "new RobotModel"});
    EXPECT_EQ(robot->getNrOfDegreesOfFreedom(), 8);
}

TEST(Errors, AServoFrameIsCheckedWhenItIsSet)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    optim::Controller controller("c", robot);
    auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
    servo->setControlFrame("panda_hand");
    controller.addTask<task::CartesianTask>("hand")->setServoController(servo);
    controller.activateTasksAndConstraints();
    ASSERT_TRUE(controller.update(0.0, 0.001));
    expectError([&] { servo->setControlFrame("panda_handd"); }, {"unknown frame 'panda_handd'"});
    EXPECT_TRUE(controller.update(0.001, 0.001)); // still servoing the hand
    EXPECT_EQ(servo->getControlFrame(), "panda_hand");
}
