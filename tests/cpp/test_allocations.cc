// After the first cycle with a given set of tasks and constraints, orca's own
// part of Controller::update makes no heap allocation. Counted with a
// malloc/calloc/realloc hook (Eigen and Pinocchio allocate through them), in a
// test binary of its own so that the hook sees nothing else.
#include "HeapAllocationCounter.h"
#include "TalosBalanceController.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <unistd.h>

using namespace orca;

// Every backend but qpOASES: its active-set steps (QProblem::performStep,
// addConstraint, Indexlist::copy) allocate with new[] inside the library at
// every hot start, which no caller can avoid; the benchmark reports the count.
class Allocations : public ::testing::TestWithParam<optim::QPSolverImplType> {};

namespace {
/// Threads of this process (Linux): one, unless something started a pool.
int threadCount()
{
    int count = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator("/proc/self/task"))
        ++count;
    return count;
}
/// The base 1 m up, level.
Eigen::Matrix4d standingBase()
{
    Eigen::Matrix4d base = Eigen::Matrix4d::Identity();
    base(2, 3) = 1.0;
    return base;
}

/// Talos at standingBase(), at rest, every joint at zero.
std::shared_ptr<robot::RobotModel> standingTalos()
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    const int n = robot->getNrOfDegreesOfFreedom();
    robot->setRobotState(standingBase(), Eigen::VectorXd::Zero(n), math::Vector6d::Zero(), Eigen::VectorXd::Zero(n),
                         Eigen::Vector3d(0, 0, -9.81));
    return robot;
}
} // namespace

TEST_P(Allocations, NonePerCycleAfterTheFirst)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    std::mt19937 rng(5);
    test::setRandomState(*robot, rng);
    optim::Controller controller("c", robot, optim::ResolutionStrategy::OneLevelWeighted, GetParam());
    // A time budget never reached, so that ProxQP runs in rounds (see QPSolver).
    controller.getSolver().setTimeBudget(1.0);
    auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
    servo->setControlFrame("arm_left_7_link");
    servo->pid()->setProportionalGain(50.0);
    servo->pid()->setDerivativeGain(10.0);
    controller.addTask<task::CartesianTask>("hand")->setServoController(servo);
    auto posture = controller.addTask<task::JointAccelerationTask>("posture");
    posture->pid()->setProportionalGain(10.0);
    posture->setRampDuration(0.01); // ramping must not allocate either
    controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
    // The humanoid's objects too: contacts, CoM, momentum, a wrench, a
    // selected orientation, the viable limits (one soft), and the callbacks.
    for (const std::string foot : {"left_sole_link", "right_sole_link"}) {
        auto contact = controller.addConstraint<constraint::Contact>(foot);
        contact->setContactFrame(foot);
        contact->setContactRectangle(-0.09, 0.09, -0.05, 0.05);
        contact->setRampDuration(0.01);
    }
    controller.addTask<task::CoMTask>("com");
    controller.addTask<task::AngularMomentumTask>("momentum")->setWeight(1e-3);
    auto push = controller.addTask<task::WrenchTask>("push");
    push->setFrame("arm_right_7_link");
    push->pid()->setProportionalGain(0.5);
    push->setCurrentWrench(math::Vector6d::Ones());
    auto torso_servo = std::make_shared<common::CartesianAccelerationPID>("torso_servo");
    torso_servo->setControlFrame("torso_2_link");
    auto torso = controller.addTask<task::CartesianTask>("torso");
    torso->setServoController(torso_servo);
    torso->setSelection((math::Vector6d() << 0, 0, 0, 1, 1, 1).finished());
    controller.addTask<task::RegularisationTask<optim::ControlVariable::ExternalWrenches>>("wrenches")->setWeight(1e-7);
    controller.addConstraint<constraint::JointPositionLimitConstraint>("position");
    // Soft, so that the slack variables are part of the count too.
    controller.addConstraint<constraint::JointVelocityLimitConstraint>("velocity")->makeSoft(1e4);
    int callbacks = 0;
    posture->onComputeBeginCallback([&](double, double) { ++callbacks; });
    controller.onUpdateEndCallback([&](double, double) { ++callbacks; });
    controller.activateTasksAndConstraints();

    const int n = robot->getNrOfDegreesOfFreedom();
    const Eigen::VectorXd q0 = robot->getJointPos();
    Eigen::VectorXd q = q0, qd = Eigen::VectorXd::Zero(n);
    Eigen::Matrix4d base = Eigen::Matrix4d::Identity();
    math::Vector6d base_velocity = math::Vector6d::Zero();
    const Eigen::Vector3d gravity(0, 0, -9.81);
    ASSERT_TRUE(controller.update(0.0, 0.001));

    long allocations = 0;
    int successes = 0;
    for (int k = 1; k <= 200; ++k) {
        // The state moves, so every cycle recomputes the model.
        q = q0 + 0.05 * std::sin(0.01 * k) * Eigen::VectorXd::Ones(n);
        qd.setConstant(0.5 * std::cos(0.01 * k));
        base(2, 3) = 0.01 * k;
        const long before = test::heap_allocations.load();
        robot->setRobotState(base, q, base_velocity, qd, gravity);
        successes += controller.update(k * 0.001, 0.001) ? 1 : 0;
        allocations += test::heap_allocations.load() - before;
    }
    EXPECT_EQ(successes, 200);
    // Nothing started or woke a thread (an OpenMP pool would show here).
    EXPECT_EQ(threadCount(), 1);
    EXPECT_EQ(callbacks, 2 * 201);
    EXPECT_EQ(allocations, 0) << "heap allocations in 200 cycles";
}

INSTANTIATE_TEST_SUITE_P(Backends, Allocations,
                         ::testing::Values(optim::QPSolverImplType::eiquadprog, optim::QPSolverImplType::proxqp,
                                           optim::QPSolverImplType::daqp),
                         [](const auto& info) { return std::string(optim::toString(info.param)); });

// Both collision constraints, with pairs entering and leaving their
// influence distance (the rows bounded change from cycle to cycle) and an
// obstacle moved every cycle, never overlapping the robot: Coal's GJK is
// called without allocating (its whole query, which allocates inside Coal,
// only serves shapes whose cores overlap). ProxQP's factorisation update
// takes a temporary now and then as its active set changes (4 in these 300
// cycles): those are counted apart, through the call stack.
class CollisionAllocations : public ::testing::TestWithParam<optim::QPSolverImplType> {};

TEST_P(CollisionAllocations, NonePerCycleWithSelfCollisionAndAMovingObstacle)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    Eigen::VectorXd home(n);
    home << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02;
    robot->setRobotState(home, Eigen::VectorXd::Zero(n));
    optim::Controller controller("c", robot, optim::ResolutionStrategy::OneLevelWeighted, GetParam());
    controller.getSolver().setTimeBudget(1.0);
    auto posture = controller.addTask<task::JointAccelerationTask>("posture");
    posture->pid()->setProportionalGain(10.0);
    controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
    auto self = controller.addConstraint<constraint::SelfCollisionConstraint>("self");
    self->setSrdf("package://example-robot-data/robots/panda_description/srdf/panda.srdf");
    self->setInfluenceDistance(0.1);
    auto obstacles = controller.addConstraint<constraint::ObstacleAvoidanceConstraint>("obstacles");
    constraint::Obstacle ball;
    ball.name = "ball";
    ball.size = Eigen::VectorXd::Constant(1, 0.05);
    const Eigen::Vector3d hand = robot->getTransform("panda_hand").topRightCorner<3, 1>();
    ball.pose.topRightCorner<3, 1>() = hand + Eigen::Vector3d(0.0, 0.0, -0.3);
    obstacles->addObstacle(ball);
    obstacles->setInfluenceDistance(0.1);
    obstacles->setExactAcceleration(true); // its queries at the moved poses too
    obstacles->makeSoft(1e4);              // its slacks too
    controller.activateTasksAndConstraints();
    ASSERT_TRUE(controller.update(0.0, 0.001));

    long allocations = 0, in_proxqp = 0;
    int successes = 0;
    std::size_t fewest = 100, most = 0;
    test::attributed_code[0] = GetParam() == optim::QPSolverImplType::proxqp ? "proxsuite" : nullptr;
    Eigen::VectorXd q = home, qd = Eigen::VectorXd::Zero(n);
    Eigen::Matrix4d pose = ball.pose;
    for (int k = 1; k <= 300; ++k) {
        q[3] = home[3] + 0.4 * std::sin(0.02 * k); // the elbow folds and opens
        qd[3] = 0.008 * std::cos(0.02 * k);
        pose(2, 3) = ball.pose(2, 3) + 0.08 * std::sin(0.03 * k); // the ball comes near the fingers and goes
        const long before = test::heap_allocations.load(), before_in_proxqp = test::heap_allocations_attributed.load();
        robot->setRobotState(q, qd);
        obstacles->setObstaclePose("ball", pose);
        successes += controller.update(k * 0.001, 0.001) ? 1 : 0;
        allocations += test::heap_allocations.load() - before;
        in_proxqp += test::heap_allocations_attributed.load() - before_in_proxqp;
        const auto bounded = self->getBoundedPairs().size() + obstacles->getBoundedPairs().size();
        fewest = std::min(fewest, bounded);
        most = std::max(most, bounded);
    }
    test::attributed_code[0] = nullptr;
    EXPECT_EQ(successes, 300);
    EXPECT_LT(fewest, most) << "the pairs bounded should change over the run";
    EXPECT_EQ(allocations - in_proxqp, 0) << "heap allocations in 300 cycles with the collision constraints";
}

INSTANTIATE_TEST_SUITE_P(Backends, CollisionAllocations,
                         ::testing::Values(optim::QPSolverImplType::eiquadprog, optim::QPSolverImplType::proxqp,
                                           optim::QPSolverImplType::daqp),
                         [](const auto& info) { return std::string(optim::toString(info.param)); });

// Walking: the walking controller's update and the controller's cycle
// allocate nothing through a single support and a double support, past the
// cycle where a contact leaves or joins the QP (its size changes, and its
// set-up allocates then), in a walk replaced (a new target) in the step
// before. The state is held: only the cycle's own work is counted.
TEST(AllocationsWhileWalking, NoneThroughASingleAndADoubleSupportOfAReplacedWalk)
{
    std::ifstream file(ORCA_EXAMPLES_DIR "/talos_walk.yaml");
    std::stringstream text;
    text << file.rdbuf();
    const std::string yaml = text.str().substr(0, text.str().find("\nscenario:"));
    auto configuration = common::ControllerConfiguration::fromString(yaml);
    auto robot = configuration.robot;
    auto& controller = *configuration.controller;
    const int n = robot->getNrOfDegreesOfFreedom();
    Eigen::Matrix4d base = Eigen::Matrix4d::Identity();
    base(2, 3) = 1.0223;
    robot->setRobotState(base, configuration.home_posture, math::Vector6d::Zero(), Eigen::VectorXd::Zero(n),
                         Eigen::Vector3d(0, 0, -9.81));
    controller.activateTasksAndConstraints();
    for (const char* foot : {"left_sole", "right_sole"})
        controller.getTask(foot)->deactivate();
    const auto cartesian = [&](const char* name) {
        return std::dynamic_pointer_cast<task::CartesianTask>(controller.getTask(name));
    };
    const auto contact = [&](const char* name) {
        return std::dynamic_pointer_cast<constraint::Contact>(controller.getConstraint(name));
    };
    locomotion::WalkingController walker({std::dynamic_pointer_cast<task::CoMTask>(controller.getTask("com")),
                                          cartesian("left_sole"), cartesian("right_sole"), contact("left_foot"),
                                          contact("right_foot"), cartesian("torso")});
    const Eigen::Matrix4d left = robot->getTransform("left_sole_link"), right = robot->getTransform("right_sole_link");
    walker.walk(locomotion::FootstepPlan::walk(left, right, 4, 0.15, 0.17, 0.0), locomotion::WalkTiming{}, 0.05, 0.0);
    // A new target in step 1's swing: from step 2 on, three steps turning.
    const double replaced = 2.5;
    // The third step's swing and weight transfer: both single-support
    // layouts (left, right) and the double one have been seen by then (the
    // replaced walk's phases keep their times: the timing stays).
    const auto single = walker.pattern().schedule().phases()[5];
    const auto dual = walker.pattern().schedule().phases()[6];
    long in_single = 0, in_double = 0;
    const Eigen::VectorXd at_rest = Eigen::VectorXd::Zero(n);
    for (int k = 0; k * 0.001 < dual.begin + dual.duration - 1e-9; ++k) {
        const double t = k * 0.001;
        if (std::abs(t - replaced) < 1e-9) {
            walker.replace(walker.nextWalk(t, 3, 0.15, 0.17, 0.2), t);
            ASSERT_EQ(walker.stepsKept(t), 2);
        }
        const long before = test::heap_allocations.load();
        robot->setRobotState(base, configuration.home_posture, math::Vector6d::Zero(), at_rest,
                             Eigen::Vector3d(0, 0, -9.81));
        walker.update(t);
        controller.update(t, 0.001);
        const long allocations = test::heap_allocations.load() - before;
        // Inside each phase: a contact joins the QP at its first cycle and
        // leaves it at the last (its release ramp ending at the lift-off).
        const auto inside = [&](const locomotion::WalkSchedule::Phase& phase) {
            return t > phase.begin + 0.0015 && t < phase.begin + phase.duration - 0.0015;
        };
        in_single += inside(single) ? allocations : 0;
        in_double += inside(dual) ? allocations : 0;
    }
    EXPECT_EQ(single.kind, locomotion::WalkSchedule::Kind::Single);
    EXPECT_EQ(dual.kind, locomotion::WalkSchedule::Kind::Double);
    EXPECT_EQ(walker.plan().size(), 2 + 3);
    EXPECT_EQ(walker.pattern().schedule().phases()[5].begin, single.begin);
    EXPECT_EQ(in_single, 0) << "heap allocations in a single support";
    EXPECT_EQ(in_double, 0) << "heap allocations in a double support";
}

TEST(AllocationsByPriority, NonePerCycleAfterTheFirstWithThreeLevels)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    const int n = robot->getNrOfDegreesOfFreedom();
    Eigen::Matrix4d base = Eigen::Matrix4d::Identity();
    base(2, 3) = 1.0;
    const Eigen::Vector3d gravity(0, 0, -9.81);
    // Knees bent: with straight legs the held CoM and torso rows lose rank
    // against the contacts, and a level whose number of independent
    // equalities changes has a QP of another size (which allocates).
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
    const auto& names = robot->getJointNames();
    for (int i = 0; i < n; ++i) {
        if (names[i] == "leg_left_4_joint" || names[i] == "leg_right_4_joint")
            q0[i] = 0.6;
        if (names[i] == "leg_left_3_joint" || names[i] == "leg_right_3_joint" || names[i] == "leg_left_5_joint" ||
            names[i] == "leg_right_5_joint")
            q0[i] = -0.3;
    }
    robot->setRobotState(base, q0, math::Vector6d::Zero(), Eigen::VectorXd::Zero(n), gravity);
    auto controller = test::talosBalanceController(robot, optim::QPSolverImplType::eiquadprog, true,
                                                   optim::ResolutionStrategy::MultiLevelWeighted);
    controller->getTask("torso")->setPriorityLevel(1);
    for (const std::string name : {"momentum", "posture", "wrenches"})
        controller->getTask(name)->setPriorityLevel(2);
    controller->getConstraint("velocity_limits")->makeSoft(1e4); // its slack held below the first level
    ASSERT_TRUE(controller->update(0.0, 0.001));
    ASSERT_EQ(controller->getNumberOfSolvedLevels(), 3);
    long allocations = 0;
    int successes = 0;
    for (int k = 1; k <= 200; ++k) {
        const Eigen::VectorXd q = q0 + 0.05 * std::sin(0.01 * k) * Eigen::VectorXd::Ones(n);
        const Eigen::VectorXd qd = Eigen::VectorXd::Constant(n, 0.5 * std::cos(0.01 * k));
        const long before = test::heap_allocations.load();
        robot->setRobotState(base, q, math::Vector6d::Zero(), qd, gravity);
        successes += controller->update(k * 0.001, 0.001) ? 1 : 0;
        allocations += test::heap_allocations.load() - before;
    }
    EXPECT_EQ(successes, 200);
    EXPECT_EQ(allocations, 0) << "heap allocations in 200 cycles of three levels";
}

TEST(AllocationsByPriority, NonePerCycleAfterTheFirstWithGeneralizedPriorities)
{
    const auto robot = standingTalos();
    const int n = robot->getNrOfDegreesOfFreedom();
    const Eigen::Matrix4d base = standingBase();
    const Eigen::Vector3d gravity(0, 0, -9.81);
    auto controller = test::talosBalanceController(robot, optim::QPSolverImplType::eiquadprog, true,
                                                   optim::ResolutionStrategy::Generalized);
    controller->setTaskPriority("com", "posture", 1.0);
    controller->setTaskPriority("torso", "posture", 0.5);
    ASSERT_TRUE(controller->update(0.0, 0.001));
    // An exchange in progress all along: the CoM gets a task above it.
    controller->exchangeTaskPriorities("com", "posture", 1.0);
    long allocations = 0;
    int successes = 0;
    for (int k = 1; k <= 200; ++k) {
        // Halfway, the momentum goes above the posture too: more rows above
        // it, a correction of a higher rank than any before.
        if (k == 100)
            controller->setTaskPriority("momentum", "posture", 1.0);
        const Eigen::VectorXd q = 0.05 * std::sin(0.01 * k) * Eigen::VectorXd::Ones(n);
        const Eigen::VectorXd qd = Eigen::VectorXd::Constant(n, 0.5 * std::cos(0.01 * k));
        const long before = test::heap_allocations.load();
        robot->setRobotState(base, q, math::Vector6d::Zero(), qd, gravity);
        successes += controller->update(k * 0.001, 0.001) ? 1 : 0;
        allocations += test::heap_allocations.load() - before;
    }
    EXPECT_TRUE(controller->priorityTransitionInProgress());
    EXPECT_EQ(successes, 200);
    EXPECT_EQ(allocations, 0) << "heap allocations in 200 cycles with generalized priorities";
}

TEST(AllocationsWithTheRecorder, NonePerCycleWithTheRecorderOnNorInItsWriter)
{
    const auto robot = standingTalos();
    const int n = robot->getNrOfDegreesOfFreedom();
    const Eigen::Matrix4d base = standingBase();
    const Eigen::Vector3d gravity(0, 0, -9.81);
    auto controller = test::talosBalanceController(robot, optim::QPSolverImplType::eiquadprog);
    const auto path = std::filesystem::temp_directory_path() / ("orca_allocations_" + std::to_string(::getpid()) + ".csv");
    // Room for every cycle: the writer may lag behind a loop that is not paced.
    runtime::CycleRecorder recorder(*controller, path.string(), 2048);
    ASSERT_TRUE(controller->update(0.0, 0.001));
    recorder.record(0.0);
    // Counted over the cycles and whatever the writer thread does meanwhile.
    Eigen::VectorXd q(n), qd(n);
    const long before = test::heap_allocations.load();
    int successes = 0;
    for (int k = 1; k <= 1000; ++k) {
        q.setConstant(0.05 * std::sin(0.01 * k));
        qd.setConstant(0.5 * std::cos(0.01 * k));
        robot->setRobotState(base, q, math::Vector6d::Zero(), qd, gravity);
        successes += controller->update(k * 0.001, 0.001) ? 1 : 0;
        recorder.record(k * 0.001);
    }
    while (recorder.getWrittenCycles() < recorder.getRecordedCycles())
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const long allocations = test::heap_allocations.load() - before;
    recorder.close();
    EXPECT_EQ(successes, 1000);
    EXPECT_EQ(recorder.getDroppedCycles(), 0u);
    EXPECT_EQ(recorder.getWrittenCycles(), 1001u);
    EXPECT_EQ(allocations, 0) << "heap allocations in 1000 recorded cycles";
    std::filesystem::remove(path);
}

// The other paths of the robot model: a planar joint (Pinocchio's
// algorithms) and a mimic joint (the coupling folded into the results).
TEST(AllocationsByJointKind, NonePerCycleWithAPlanarAndAMimicJoint)
{
    const auto link = [](const std::string& name) {
        return "<link name='" + name + "'><inertial><origin xyz='0.05 0.02 0.1'/><mass value='1.5'/>"
               "<inertia ixx='0.02' iyy='0.03' izz='0.04' ixy='0' ixz='0' iyz='0'/></inertial></link>";
    };
    const auto joint = [](const std::string& name, const std::string& type, const std::string& parent,
                          const std::string& child, const std::string& extra) {
        return "<joint name='" + name + "' type='" + type + "'><parent link='" + parent + "'/><child link='" + child +
               "'/><origin xyz='0 0 0.2'/><axis xyz='0 1 0'/><limit effort='100' velocity='5' lower='-2' upper='2'/>" +
               extra + "</joint>";
    };
    auto robot = std::make_shared<robot::RobotModel>("planar_arm");
    robot->loadModelFromString("<robot name='planar_arm'><link name='world'/>" + link("base") + link("upper") +
                               link("lower") + link("finger") + joint("base", "planar", "world", "base", "") +
                               joint("shoulder", "revolute", "base", "upper", "") +
                               joint("elbow", "revolute", "upper", "lower", "") +
                               joint("finger", "revolute", "lower", "finger", "<mimic joint='elbow' multiplier='0.5'/>") +
                               "</robot>");
    ASSERT_TRUE(robot->usesPinocchioAlgorithms());
    ASSERT_EQ(robot->getNrOfDegreesOfFreedom(), 5);
    ASSERT_EQ(robot->getMimicJoints().size(), 1u);
    const int n = robot->getNrOfDegreesOfFreedom();
    robot->setRobotState(Eigen::VectorXd::Constant(n, 0.1), Eigen::VectorXd::Zero(n));
    optim::Controller controller("c", robot, optim::ResolutionStrategy::OneLevelWeighted,
                                 optim::QPSolverImplType::eiquadprog);
    auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
    servo->setControlFrame("finger");
    servo->pid()->setProportionalGain(50.0);
    servo->pid()->setDerivativeGain(10.0);
    controller.addTask<task::CartesianTask>("tip")->setServoController(servo);
    controller.addTask<task::JointAccelerationTask>("posture")->setWeight(1e-3);
    controller.addTask<task::CoMTask>("com")->setWeight(1e-3);
    controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
    controller.activateTasksAndConstraints();
    ASSERT_TRUE(controller.update(0.0, 0.001));
    long allocations = 0;
    int successes = 0;
    for (int k = 1; k <= 200; ++k) {
        const Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.1 + 0.05 * std::sin(0.01 * k));
        const Eigen::VectorXd qd = Eigen::VectorXd::Constant(n, 0.5 * std::cos(0.01 * k));
        const long before = test::heap_allocations.load();
        robot->setRobotState(q, qd);
        successes += controller.update(k * 0.001, 0.001) ? 1 : 0;
        allocations += test::heap_allocations.load() - before;
    }
    EXPECT_EQ(successes, 200);
    EXPECT_EQ(allocations, 0) << "heap allocations in 200 cycles on a planar arm with a mimic joint";
}

// The real-time loop with the simulated robot: nothing allocated between
// one cycle's read and the next, once the controller has run its first cycles.
TEST(AllocationsInTheLoop, NoneBetweenCycles)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    Eigen::VectorXd home(n);
    home << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02;
    optim::Controller controller("c", robot);
    auto posture = controller.addTask<task::JointAccelerationTask>("posture");
    posture->pid()->setProportionalGain(100.0);
    posture->pid()->setDerivativeGain(20.0);
    posture->setDesired(home, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
    controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
    controller.setCommandMode(optim::CommandMode::JointImpedance);
    controller.setDriveGains(Eigen::VectorXd::Constant(n, 50.0), Eigen::VectorXd::Constant(n, 1.0));
    controller.activateTasksAndConstraints();
    runtime::SimulatedRobot simulated(test::kPandaUrdf, home, 0.001, 2);
    struct Counting : runtime::RobotInterface {
        runtime::RobotInterface& inner;
        std::vector<long> at_read;
        explicit Counting(runtime::RobotInterface& r) : inner(r) { at_read.reserve(400); }
        bool readState(robot::RobotModel& robot) override
        {
            at_read.push_back(test::heap_allocations.load()); // reserved: no allocation
            return inner.readState(robot);
        }
        void writeCommand(const optim::Controller& c) override { inner.writeCommand(c); }
    } counting(simulated);
    runtime::RealTimeLoop loop(controller, *robot, counting, 0.001);
    const auto report = loop.run(300);
    ASSERT_EQ(report.cycles, 300);
    EXPECT_EQ(report.failed_cycles, 0);
    EXPECT_EQ(counting.at_read.back() - counting.at_read[5], 0) << "heap allocations in 295 cycles of the loop";
}
