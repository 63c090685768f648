// Controllers from YAML: the same controller as one built in C++, every kind
// of mistake reported with its YAML path, user types through the registry.
#include "FixedFunctions.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

using namespace orca;

namespace {

const std::string kPandaYaml = R"(
robot:
  name: panda
  urdf_url: package://example-robot-data/robots/panda_description/urdf/panda.urdf
  base_type: fixed
  gravity: [0, 0, -9.81]
  home_posture: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]
controller:
  name: controller
  resolution_strategy: OneLevelWeighted
  qp_solver: eiquadprog
  remove_gravity_torques: false
  tasks:
    - name: reach
      type: CartesianTask
      weight: 1.0
      servo:
        control_frame: panda_hand
        kp: [100, 100, 100, 80, 80, 80]
        kd: 20
        desired_pose: {position: [0.4, 0.1, 0.5], orientation: [0, 1, 0, 0]}
    - name: posture
      type: JointAccelerationTask
      weight: 1.0e-4
      kp: 25
      kd: 10
      desired_position: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]
    - name: small_torques
      type: RegularisationTask
      control_variable: JointTorque
      weight: 1.0e-6
  constraints:
    - name: torque_limits
      type: JointTorqueLimitConstraint
    - name: acceleration_limits
      type: JointAccelerationLimitConstraint
      min: -20
      max: 20
)";

/// Expects fromString to fail with a message holding every fragment.
void expectProblems(const std::string& yaml, std::initializer_list<std::string> fragments)
{
    try {
        common::ControllerConfiguration::fromString(yaml);
        ADD_FAILURE() << "the configuration was accepted";
    } catch (const Error& e) {
        const std::string message = e.what();
        for (const auto& fragment : fragments)
            EXPECT_NE(message.find(fragment), std::string::npos) << "'" << fragment << "' not in:\n" << message;
    }
}

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

} // namespace

TEST(ControllerConfiguration, YamlAndCppControllersGiveIdenticalTorques)
{
    auto config = common::ControllerConfiguration::fromString(kPandaYaml);
    auto& yaml_robot = *config.robot;
    const int n = yaml_robot.getNrOfDegreesOfFreedom();

    // The same controller, written in C++.
    auto robot = test::loadRobot(test::kPandaUrdf);
    optim::Controller controller("controller", robot);
    auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
    servo->setControlFrame("panda_hand");
    math::Vector6d kp;
    kp << 100, 100, 100, 80, 80, 80;
    servo->pid()->setProportionalGain(kp);
    servo->pid()->setDerivativeGain(20.0);
    Eigen::Matrix4d target = Eigen::Matrix4d::Identity();
    target.topLeftCorner<3, 3>() = Eigen::Quaterniond(0, 1, 0, 0).toRotationMatrix();
    target.topRightCorner<3, 1>() << 0.4, 0.1, 0.5;
    servo->setDesiredPose(target);
    controller.addTask<task::CartesianTask>("reach")->setServoController(servo);
    auto posture = controller.addTask<task::JointAccelerationTask>("posture");
    posture->setWeight(1e-4);
    posture->pid()->setProportionalGain(25.0);
    posture->pid()->setDerivativeGain(10.0);
    posture->setDesired(config.home_posture, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
    controller.addTask<task::RegularisationTask<optim::ControlVariable::JointTorque>>("small_torques")->setWeight(1e-6);
    controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque_limits");
    controller.addConstraint<constraint::JointAccelerationLimitConstraint>("acceleration_limits")
        ->setLimits(Eigen::VectorXd::Constant(n, -20), Eigen::VectorXd::Constant(n, 20));

    config.controller->activateTasksAndConstraints();
    controller.activateTasksAndConstraints();
    std::mt19937 rng(12);
    // States around the home posture, where every limit can hold.
    for (int k = 0; k < 5; ++k) {
        const Eigen::VectorXd q = config.home_posture + test::randomVector(n, rng, 0.01);
        const Eigen::VectorXd qd = test::randomVector(n, rng, 0.2);
        robot->setRobotState(q, qd);
        yaml_robot.setRobotState(q, qd);
        ASSERT_TRUE(controller.update(k * 0.001, 0.001)) << optim::toString(controller.getReturnCode());
        ASSERT_TRUE(config.controller->update(k * 0.001, 0.001)) << optim::toString(config.controller->getReturnCode());
        const Eigen::VectorXd& tau = controller.getJointTorqueCommand();
        EXPECT_LT((config.controller->getJointTorqueCommand() - tau).norm(), 1e-12 * (1.0 + tau.norm()));
    }
}

TEST(ControllerConfiguration, EveryKindOfMistakeNamesItsPath)
{
    expectProblems(replaced(kPandaYaml, "type: JointAccelerationTask", "type: JointAccelerationTsk"),
                   {"controller.tasks[1].type", "unknown type 'JointAccelerationTsk'", "JointAccelerationTask"});
    expectProblems(replaced(kPandaYaml, "kd: 20", "kdd: 20"),
                   {"controller.tasks[0].servo.kdd: unknown key", "kd"});
    expectProblems(replaced(kPandaYaml, "kp: [100, 100, 100, 80, 80, 80]", "kp: [100, 100]"),
                   {"controller.tasks[0].servo.kp", "6 numbers", "a list of 2"});
    expectProblems(replaced(kPandaYaml, "control_frame: panda_hand", "control_frame: panda_palm"),
                   {"controller.tasks[0].servo.control_frame", "unknown frame 'panda_palm'"});
    expectProblems(replaced(kPandaYaml, "panda_description/urdf/panda.urdf", "panda_description/urdf/nope.urdf"),
                   {"robot.urdf_url", "nope.urdf"});
    expectProblems(replaced(kPandaYaml, "weight: 1.0e-4", "weight: -1"), {"controller.tasks[1].weight", "expected a finite value >= 0"});
    expectProblems(replaced(kPandaYaml, "qp_solver: eiquadprog", "qp_solver: gurobi"),
                   {"controller.qp_solver", "expected one of", "eiquadprog", "'gurobi'"});
    expectProblems(replaced(kPandaYaml, "  - name: posture\n", "  - nom: posture\n"), {"controller.tasks[1].name: missing"});
    expectProblems(replaced(kPandaYaml, "qp_solver: eiquadprog", "qp_solver: eiquadprog\n  qp_iteration_budget: 0"),
                   {"controller.qp_iteration_budget", "expected a positive number"});
    expectProblems(replaced(kPandaYaml, "qp_solver: eiquadprog", "qp_solver: eiquadprog\n  qp_time_budget: -0.001"),
                   {"controller.qp_time_budget", "expected a finite, non-negative number of seconds"});
    expectProblems(replaced(kPandaYaml, "qp_solver: eiquadprog",
                            "qp_solver: eiquadprog\n  fallback: {hold_cycles: 5, joint_damping: -1}"),
                   {"controller.fallback", "joint_damping", "expected a finite value >= 0"});
    expectProblems(replaced(kPandaYaml, "qp_solver: eiquadprog",
                            "qp_solver: eiquadprog\n  fallback: {hold_cyles: 5}"),
                   {"controller.fallback.hold_cyles: unknown key"});
    expectProblems(replaced(kPandaYaml, "qp_solver: eiquadprog", "qp_solver: eiquadprog\n  torque_rate_limit: [1, 2]"),
                   {"controller.torque_rate_limit"});
    expectProblems(replaced(kPandaYaml, "      min: -20\n", "      min: -20\n      soft_weight: -5\n"),
                   {"controller.constraints[1].soft_weight", "expected a finite weight > 0"});
    expectProblems("robot: [1, 2", {"not valid YAML"});
}

TEST(ControllerConfiguration, ReportsEveryProblemAtOnce)
{
    std::string yaml = replaced(kPandaYaml, "kd: 20", "kdd: 20");
    yaml = replaced(yaml, "desired_position: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]",
                    "desired_position: [0.0, 1.0]");
    yaml = replaced(yaml, "type: JointTorqueLimitConstraint", "type: TorqueLimit");
    expectProblems(yaml, {"3 problems", "controller.tasks[0].servo.kdd", "controller.tasks[1].desired_position",
                          "controller.constraints[0].type"});
}

namespace {
/// A user's task: a joint-space spring to a configurable rest posture.
class UserPostureTask : public task::GenericTask {
public:
    explicit UserPostureTask(std::string name)
        : GenericTask(std::move(name), optim::ControlVariable::JointAcceleration)
    {
    }
    void setStiffness(double stiffness) { stiffness_ = stiffness; }
    double stiffness() const { return stiffness_; }

protected:
    void onResize() override
    {
        euclidianNorm().resize(robot().getNrOfDegreesOfFreedom(), getVariableSize());
        euclidianNorm().E().setIdentity();
    }
    void onUpdateAffineFunction(double, double) override { euclidianNorm().f() = stiffness_ * robot().getJointPos(); }

private:
    double stiffness_ = 0.0;
};
} // namespace

TEST(ControllerConfiguration, UserTypesJoinTheRegistry)
{
    common::Factory::instance().registerTask<UserPostureTask>(
        "UserPostureTask", [](UserPostureTask& task, const common::ConfigurationNode& node) {
            task.setStiffness(node.getDouble("stiffness"));
        });
    const std::string yaml = replaced(kPandaYaml, "    - name: small_torques\n", R"(    - name: spring
      type: UserPostureTask
      stiffness: 3.5
    - name: small_torques
)");
    auto config = common::ControllerConfiguration::fromString(yaml);
    auto spring = std::dynamic_pointer_cast<UserPostureTask>(config.controller->getTask("spring"));
    ASSERT_TRUE(spring);
    EXPECT_EQ(spring->stiffness(), 3.5);
    config.controller->activateTasksAndConstraints();
    EXPECT_TRUE(config.controller->update(0.0, 0.001));
    expectProblems(replaced(yaml, "      stiffness: 3.5\n", ""), {"controller.tasks[2].stiffness: missing"});
}

TEST(ControllerConfiguration, SolverBudgetsFallbackAndRateLimitAreRead)
{
    const std::string yaml = replaced(kPandaYaml, "qp_solver: eiquadprog",
                                      "qp_solver: eiquadprog\n"
                                      "  qp_iteration_budget: 200\n"
                                      "  qp_time_budget: 0.0005\n"
                                      "  fallback: {hold_cycles: 7, joint_damping: 1.5}\n"
                                      "  torque_rate_limit: 500");
    auto config = common::ControllerConfiguration::fromString(yaml);
    auto& controller = *config.controller;
    EXPECT_EQ(controller.getSolver().getIterationBudget(), 200);
    EXPECT_EQ(controller.getSolver().getTimeBudget(), 0.0005);
    EXPECT_EQ(controller.getFallbackPolicy().hold_cycles, 7);
    EXPECT_EQ(controller.getFallbackPolicy().joint_damping, 1.5);
    const int n = config.robot->getNrOfDegreesOfFreedom();
    EXPECT_EQ(controller.getTorqueRateLimit(), Eigen::VectorXd::Constant(n, 500.0));
}

TEST(ControllerConfiguration, AConstraintIsMadeSoftByItsWeight)
{
    auto config = common::ControllerConfiguration::fromString(
        replaced(kPandaYaml, "      min: -20\n", "      min: -20\n      soft_weight: 1.0e+4\n"));
    EXPECT_TRUE(config.controller->getConstraint("acceleration_limits")->isSoft());
    EXPECT_EQ(config.controller->getConstraint("acceleration_limits")->getSoftWeight(), 1e4);
    EXPECT_FALSE(config.controller->getConstraint("torque_limits")->isSoft());
    auto hard = common::ControllerConfiguration::fromString(
        replaced(kPandaYaml, "      min: -20\n", "      min: -20\n      soft_weight: 0\n"));
    EXPECT_FALSE(hard.controller->getConstraint("acceleration_limits")->isSoft());
}

TEST(ControllerConfiguration, PriorityLevelsMakeACascade)
{
    std::string yaml = replaced(kPandaYaml, "resolution_strategy: OneLevelWeighted", "resolution_strategy: MultiLevelWeighted");
    yaml = replaced(yaml, "      weight: 1.0e-4\n", "      weight: 1.0e-4\n      priority_level: 1\n");
    yaml = replaced(yaml, "      weight: 1.0e-6\n", "      weight: 1.0e-6\n      priority_level: 2\n");
    auto config = common::ControllerConfiguration::fromString(yaml);
    EXPECT_EQ(config.controller->getTask("posture")->getPriorityLevel(), 1);
    EXPECT_EQ(config.controller->getTask("reach")->getPriorityLevel(), 0);
    config.controller->activateTasksAndConstraints();
    ASSERT_TRUE(config.controller->update(0.0, 0.001)) << optim::toString(config.controller->getReturnCode());
    EXPECT_EQ(config.controller->getNumberOfSolvedLevels(), 3);
    expectProblems(replaced(yaml, "priority_level: 1", "priority_level: -1"), {"controller.tasks[1].priority_level"});
}
