// Tasks' (E, f) against their equations, computed here from the robot's
// kinematics and the servo's gains.
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

using namespace orca;

namespace {
std::shared_ptr<optim::ControlVariableMapping> layoutOf(const robot::RobotModel& robot)
{
    return std::make_shared<optim::ControlVariableMapping>(robot.getNrOfDegreesOfFreedom(), robot.isFloatingBase());
}

template <class Object>
void attach(Object& object, const std::shared_ptr<robot::RobotModel>& robot,
            const std::shared_ptr<optim::ControlVariableMapping>& layout)
{
    object.setRobotModel(robot);
    object.setControlVariableMapping(layout);
    object.resize();
}
} // namespace

TEST(CartesianTask, AffineFunctionIsJacobianAndBiasMinusDesiredAcceleration)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    std::mt19937 rng(11);
    test::setRandomState(*robot, rng);
    auto layout = layoutOf(*robot);

    const std::string frame = "arm_left_7_link";
    auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
    servo->setControlFrame(frame);
    math::Vector6d kp, kd;
    kp << 100, 200, 300, 40, 50, 60;
    kd << 10, 20, 30, 4, 5, 6;
    servo->pid()->setProportionalGain(kp);
    servo->pid()->setDerivativeGain(kd);

    // Desired: shifted by dp and rotated by theta about a world axis, so the
    // error is known in closed form: [dp ; theta * axis].
    const Eigen::Matrix4d current = robot->getTransform(frame);
    const Eigen::Vector3d dp(0.01, -0.02, 0.03);
    const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -1).normalized();
    const double theta = 0.3;
    Eigen::Matrix4d desired = current;
    desired.topLeftCorner<3, 3>() = Eigen::AngleAxisd(theta, axis) * current.topLeftCorner<3, 3>();
    desired.topRightCorner<3, 1>() += dp;
    const math::Vector6d v_des = test::randomVector(6, rng);
    const math::Vector6d a_ff = test::randomVector(6, rng);
    servo->setDesired(desired, v_des, a_ff);

    task::CartesianTask task("hand");
    task.setServoController(servo);
    attach(task, robot, layout);
    task.activate();
    task.update(0.0, 0.001);

    math::Vector6d error;
    error << dp, theta * axis;
    const Eigen::MatrixXd J = robot->getFrameFreeFloatingJacobian(frame);
    const math::Vector6d velocity = J * robot->getGeneralizedVelocity();
    const math::Vector6d a_des = a_ff + kp.cwiseProduct(error) + kd.cwiseProduct(v_des - velocity);

    EXPECT_LT((task.getE() - J).norm(), 1e-12);
    EXPECT_LT((task.getf() - (robot->getFrameBiasAcc(frame) - a_des)).norm(), 1e-9 * a_des.norm());
    EXPECT_EQ(task.getControlVariable(), optim::ControlVariable::GeneralisedAcceleration);
}

TEST(CartesianTask, BaseFrameExpressesTheReferenceInThatFrame)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    std::mt19937 rng(5);
    test::setRandomState(*robot, rng);
    auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
    servo->setControlFrame("panda_hand");
    servo->setBaseFrame("panda_link3");
    servo->pid()->setProportionalGain(10.0);
    const Eigen::Matrix4d base = robot->getTransform("panda_link3");
    const Eigen::Matrix4d target_in_world = test::randomPose(rng);
    servo->setDesiredPose(base.inverse() * target_in_world);
    task::CartesianTask task("hand");
    task.setServoController(servo);
    attach(task, robot, layoutOf(*robot));
    task.activate();
    task.update(0.0, 0.001);
    EXPECT_LT((servo->getDesiredPoseInWorld() - target_in_world).norm(), 1e-12);
    EXPECT_LT((servo->getPoseError() - math::poseError(target_in_world, robot->getTransform("panda_hand"))).norm(),
              1e-12);
}

TEST(JointAccelerationTask, AffineFunctionIsMinusThePdAcceleration)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    std::mt19937 rng(2);
    test::setRandomState(*robot, rng);
    const int n = robot->getNrOfDegreesOfFreedom();
    task::JointAccelerationTask task("posture");
    const Eigen::VectorXd kp = test::randomVector(n, rng).cwiseAbs() * 100;
    task.pid()->setProportionalGain(kp);
    task.pid()->setDerivativeGain(7.0);
    attach(task, robot, layoutOf(*robot));
    const Eigen::VectorXd q_des = test::randomVector(n, rng), qd_des = test::randomVector(n, rng),
                          qdd_des = test::randomVector(n, rng);
    task.setDesired(q_des, qd_des, qdd_des);
    task.activate();
    task.update(0.0, 0.001);
    const Eigen::VectorXd a_des = qdd_des + kp.cwiseProduct(q_des - robot->getJointPos()) +
                                  7.0 * (qd_des - robot->getJointVel());
    EXPECT_LT((task.getE() - Eigen::MatrixXd::Identity(n, n)).norm(), 1e-15);
    EXPECT_LT((task.getf() + a_des).norm(), 1e-12);
}

TEST(TaskLifecycle, WeightRampsMonotonicallyOverTheRampDuration)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    task::RegularisationTask<optim::ControlVariable::JointTorque> task("reg");
    attach(task, robot, layoutOf(*robot));
    task.setWeight(2.0);
    task.setRampDuration(0.1);
    EXPECT_EQ(task.getState(), common::TaskState::Init);
    ASSERT_TRUE(task.activate());
    EXPECT_EQ(task.getState(), common::TaskState::Activating);
    double previous = task.getEffectiveWeight();
    EXPECT_EQ(previous, 0.0);
    for (int k = 0; k < 100; ++k) {
        task.update(k * 0.001, 0.001);
        EXPECT_GE(task.getEffectiveWeight(), previous);
        previous = task.getEffectiveWeight();
    }
    EXPECT_EQ(task.getState(), common::TaskState::Activated);
    EXPECT_DOUBLE_EQ(task.getEffectiveWeight(), 2.0);
    ASSERT_TRUE(task.deactivate());
    for (int k = 0; k < 100; ++k) {
        task.update(k * 0.001, 0.001);
        EXPECT_LE(task.getEffectiveWeight(), previous);
        previous = task.getEffectiveWeight();
    }
    EXPECT_EQ(task.getState(), common::TaskState::Deactivated);
    EXPECT_EQ(task.getEffectiveWeight(), 0.0);
}

TEST(TaskLifecycle, DeactivatingMidRampKeepsTheWeightContinuous)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    task::RegularisationTask<optim::ControlVariable::JointTorque> task("reg");
    attach(task, robot, layoutOf(*robot));
    task.setRampDuration(1.0);
    task.activate();
    for (int k = 0; k < 250; ++k)
        task.update(0.0, 0.001);
    const double before = task.getEffectiveWeight();
    ASSERT_TRUE(task.deactivate());
    task.update(0.0, 0.001);
    // No more than one cycle of the steepest ramp (smoothstep's slope is at most 1.5 / T).
    EXPECT_NEAR(task.getEffectiveWeight(), before, 1.5 * 0.001 / 1.0) << "the weight jumped";
    EXPECT_LT(task.getEffectiveWeight(), before);
}

TEST(ControllerLifecycle, DeactivatingKeepsTheDynamicsWhileTasksRampDown)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    std::mt19937 rng(13);
    test::setRandomState(*robot, rng);
    optim::Controller controller("c", robot);
    auto posture = controller.addTask<task::JointAccelerationTask>("posture");
    posture->pid()->setProportionalGain(10.0);
    posture->setRampDuration(0.05);
    controller.activateTasksAndConstraints();
    for (int k = 0; k < 60; ++k)
        ASSERT_TRUE(controller.update(k * 0.001, 0.001));
    controller.deactivateTasksAndConstraints();
    const auto& dynamics = *controller.getConstraint("DynamicsEquation");
    for (int k = 0; k < 60; ++k) {
        ASSERT_TRUE(controller.update(0.06 + k * 0.001, 0.001));
        EXPECT_TRUE(dynamics.isActive());
        const Eigen::VectorXd residual = dynamics.getConstraintMatrix() * controller.getSolution() - dynamics.getLowerBound();
        EXPECT_LT(residual.norm(), 1e-6);
    }
    EXPECT_TRUE(controller.tasksAndConstraintsDeactivated());
}

TEST(ControllerLifecycle, TheFloatingBaseIsNotActuated)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    std::mt19937 rng(14);
    test::setRandomState(*robot, rng);
    optim::Controller controller("c", robot);
    auto torques = controller.addTask<task::RegularisationTask<optim::ControlVariable::GeneralisedTorque>>("pull");
    torques->setWeight(1.0); // a task that would gladly use tau_fb
    controller.activateTasksAndConstraints();
    ASSERT_TRUE(controller.update(0.0, 0.001)) << optim::toString(controller.getReturnCode());
    const auto fb = controller.getControlVariableMapping().getSegment(optim::ControlVariable::FloatingBaseWrench);
    EXPECT_LT(controller.getSolution().segment(fb.start, fb.size).norm(), 1e-8);
}

TEST(CoMTask, AffineFunctionAndTheAccelerationItRealises)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    std::mt19937 rng(21);
    test::setRandomState(*robot, rng);
    optim::Controller controller("c", robot);
    auto com = controller.addTask<task::CoMTask>("com");
    com->pid()->setProportionalGain(Eigen::Vector3d(30, 40, 50));
    com->pid()->setDerivativeGain(10.0);
    const Eigen::Vector3d c_des = robot->getCenterOfMassPosition() + Eigen::Vector3d(0.02, -0.01, 0.03);
    const Eigen::Vector3d v_des(0.1, 0.0, -0.1), a_ff(0.5, 0.2, 0.0);
    com->setDesired(c_des, v_des, a_ff);
    controller.activateTasksAndConstraints();
    ASSERT_TRUE(controller.update(0.0, 0.001)) << optim::toString(controller.getReturnCode());

    const Eigen::Vector3d a_des = a_ff +
                                  Eigen::Vector3d(30, 40, 50).cwiseProduct(c_des - robot->getCenterOfMassPosition()) +
                                  10.0 * (v_des - robot->getCenterOfMassVelocity());
    EXPECT_LT((com->getE() - robot->getCenterOfMassJacobian()).norm(), 1e-12);
    EXPECT_LT((com->getf() - (robot->getCenterOfMassBiasAcc() - a_des)).norm(), 1e-9);
    // With no external force the CoM of a floating robot falls freely: the
    // dynamics (and tau_fb = 0) leave gravity as its only acceleration,
    // whatever the task asks.
    const Eigen::VectorXd dnu = controller.getSolution().head(robot->getGeneralizedVelocitySize());
    const Eigen::Vector3d achieved = robot->getCenterOfMassJacobian() * dnu + robot->getCenterOfMassBiasAcc();
    EXPECT_LT((achieved - robot->getGravity()).norm(), 1e-6);
}

TEST(JointTorqueTask, TheTorqueFollowsItsReference)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    std::mt19937 rng(22);
    test::setRandomState(*robot, rng);
    optim::Controller controller("c", robot);
    auto torque = controller.addTask<task::JointTorqueTask>("torque");
    const Eigen::VectorXd tau_des = test::randomVector(robot->getNrOfDegreesOfFreedom(), rng, 5.0);
    torque->setDesired(tau_des);
    // The global regularisation (1e-8 on the accelerations too) would pull the
    // light fingers' torques by ~1e-3 N.m: make it negligible here.
    controller.setGlobalRegularisationWeight(1e-12);
    controller.activateTasksAndConstraints();
    ASSERT_TRUE(controller.update(0.0, 0.001));
    EXPECT_EQ(torque->getE(), Eigen::MatrixXd::Identity(tau_des.size(), tau_des.size()));
    EXPECT_LT((controller.getJointTorqueCommand() - tau_des).norm(), 1e-5 * tau_des.norm());
}

TEST(CartesianTask, SelectionKeepsTheChosenRowsOnly)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    std::mt19937 rng(12);
    test::setRandomState(*robot, rng);
    auto layout = layoutOf(*robot);
    const Eigen::Matrix4d pose = test::randomPose(rng);
    const math::Vector6d velocity = test::randomVector(6, rng), acceleration = test::randomVector(6, rng);
    const auto make = [&](const std::string& name) {
        auto task = std::make_shared<task::CartesianTask>(name);
        auto servo = std::make_shared<common::CartesianAccelerationPID>(name + "_servo");
        servo->setControlFrame("torso_2_link");
        servo->pid()->setProportionalGain(30.0);
        servo->pid()->setDerivativeGain(11.0);
        servo->setDesired(pose, velocity, acceleration);
        task->setServoController(servo);
        attach(*task, robot, layout);
        return task;
    };
    auto full = make("full");
    auto orientation = make("orientation");
    orientation->setSelection((math::Vector6d() << 0, 0, 0, 1, 1, 1).finished());
    full->activate();
    orientation->activate();
    full->update(0.0, 0.001);
    orientation->update(0.0, 0.001);
    ASSERT_EQ(orientation->getE().rows(), 3);
    EXPECT_LT((orientation->getE() - full->getE().bottomRows(3)).norm(), 1e-12);
    EXPECT_LT((orientation->getf() - full->getf().tail(3)).norm(), 1e-12);
    EXPECT_THROW(orientation->setSelection(math::Vector6d::Zero()), Error);
    EXPECT_THROW(orientation->setSelection(math::Vector6d::Constant(0.5)), Error);
}

TEST(WrenchTask, TheWrenchFollowsItsReferenceAndEntersTheDynamics)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    std::mt19937 rng(13);
    test::setRandomState(*robot, rng);
    optim::Controller controller("c", robot);
    controller.addTask<task::JointAccelerationTask>("posture")->setWeight(1e-4);
    auto push = controller.addTask<task::WrenchTask>("push");
    push->setFrame("panda_hand");
    const math::Vector6d desired = (math::Vector6d() << 0.0, 0.0, -15.0, 0.5, 0.0, 0.0).finished();
    push->setDesired(desired);
    controller.activateTasksAndConstraints();
    ASSERT_TRUE(controller.update(0.0, 0.001));
    EXPECT_LT((push->getWrench() - desired).norm(), 1e-5);
    // M dnu + C + G = tau + J' w, at the solution.
    const Eigen::VectorXd& x = controller.getSolution();
    const Eigen::VectorXd dnu = x.head(n), tau = x.segment(n, n), w = x.segment(2 * n, 6);
    const Eigen::MatrixXd J = robot->getFrameFreeFloatingJacobian("panda_hand");
    const Eigen::VectorXd residual =
        robot->getMassMatrix() * dnu + robot->getGeneralizedBiasForces() - tau - J.transpose() * w;
    EXPECT_LT(residual.norm(), 1e-6 * (1.0 + tau.norm()));
    // With a measurement the PID corrects: w_cmd = w_des + Kp (w_des - w_measured).
    push->pid()->setProportionalGain(0.5);
    math::Vector6d measured = desired;
    measured[2] = -10.0;
    push->setCurrentWrench(measured);
    ASSERT_TRUE(controller.update(0.001, 0.001));
    EXPECT_NEAR(push->getCommand()[2], -15.0 + 0.5 * (-15.0 + 10.0), 1e-12);
    EXPECT_NEAR(push->getWrench()[2], push->getCommand()[2], 1e-5);
}

TEST(AngularMomentumTask, AffineFunctionIsTheCentroidalMomentumRate)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    std::mt19937 rng(14);
    test::setRandomState(*robot, rng);
    auto layout = layoutOf(*robot);
    task::AngularMomentumTask task("momentum");
    attach(task, robot, layout);
    task.pid()->setProportionalGain(4.0);
    const Eigen::Vector3d L_ref(0.1, -0.2, 0.3), rate_ref(1.0, 0.0, -1.0);
    task.setDesired(L_ref, rate_ref);
    task.activate();
    task.update(0.0, 0.001);
    const Eigen::Vector3d L = robot->getCentroidalMomentum().tail<3>();
    const Eigen::Vector3d rate_des = rate_ref + 4.0 * (L_ref - L);
    EXPECT_LT((task.getDesiredRate() - rate_des).norm(), 1e-12);
    // Any dnu: E dnu + f is the momentum rate it produces minus the one asked for.
    const Eigen::VectorXd dnu = test::randomVector(robot->getGeneralizedVelocitySize(), rng);
    const Eigen::Vector3d rate = (robot->getCentroidalMomentumMatrix() * dnu).tail<3>() +
                                 robot->getCentroidalMomentumBiasRate().tail<3>();
    EXPECT_LT((task.getE() * dnu + task.getf() - (rate - rate_des)).norm(), 1e-9);
}
