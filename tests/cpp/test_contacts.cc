// Contacts on Talos: every solution satisfies the dynamics, the friction
// cones, the centres of pressure and the normal force bounds; with both feet
// static the contact forces carry the robot's weight.
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

using namespace orca;

namespace {
constexpr double kMu = 0.6;
constexpr double kXMin = -0.08, kXMax = 0.12, kYMin = -0.05, kYMax = 0.05;
constexpr double kFMin = 20.0, kFMax = 1500.0;

std::shared_ptr<constraint::Contact> addFoot(optim::Controller& controller, const std::string& name,
                                             const std::string& frame)
{
    auto contact = controller.addConstraint<constraint::Contact>(name);
    contact->setContactFrame(frame);
    contact->setFrictionCoeff(kMu);
    contact->setNumberOfFaces(8);
    contact->setContactRectangle(kXMin, kXMax, kYMin, kYMax);
    contact->setNormalForceLimits(kFMin, kFMax);
    return contact;
}
} // namespace

TEST(Contacts, SolutionsRespectEveryContactConstraintAndCarryTheWeight)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    const int n = robot->getNrOfDegreesOfFreedom();
    const double tol = 1e-6;
    std::mt19937 rng(31);
    for (int trial = 0; trial < 10; ++trial) {
        // Feet about flat and static: a near-straight posture at rest.
        robot->setRobotState(test::randomPose(rng), test::randomVector(n, rng, 0.05), math::Vector6d::Zero(),
                             Eigen::VectorXd::Zero(n), Eigen::Vector3d(0, 0, -9.81));
        const Eigen::Matrix3d base_rotation = robot->getTransform(robot->getBaseFrame()).topLeftCorner<3, 3>();
        // Gravity along the feet's normal, so that standing is possible.
        const Eigen::Vector3d gravity = base_rotation * Eigen::Vector3d(0, 0, -9.81);
        robot->setRobotState(robot->getTransform(robot->getBaseFrame()), robot->getJointPos(), math::Vector6d::Zero(),
                             Eigen::VectorXd::Zero(n), gravity);

        optim::Controller controller("c", robot);
        auto left = addFoot(controller, "left_foot", "left_sole_link");
        auto right = addFoot(controller, "right_foot", "right_sole_link");
        auto com = controller.addTask<task::CoMTask>("com"); // holds the CoM: zero acceleration asked
        com->pid()->setProportionalGain(10.0);
        auto posture = controller.addTask<task::JointAccelerationTask>("posture");
        posture->setWeight(1e-3);
        controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
        controller.activateTasksAndConstraints();
        ASSERT_TRUE(controller.update(0.0, 0.001)) << optim::toString(controller.getReturnCode());

        const auto& dynamics = *controller.getConstraint("DynamicsEquation");
        const Eigen::VectorXd& x = controller.getSolution();
        EXPECT_LT((dynamics.getConstraintMatrix() * x - dynamics.getLowerBound()).norm(), 1e-6);

        Eigen::Vector3d total_force = Eigen::Vector3d::Zero();
        for (const auto& foot : {left, right}) {
            const math::Vector6d& w = foot->getWrench();
            const Eigen::Matrix3d R = robot->getTransform(foot->getContactFrame()).topLeftCorner<3, 3>();
            const Eigen::Vector3d f = R.transpose() * w.head<3>(), tau = R.transpose() * w.tail<3>();
            total_force += w.head<3>();
            // Normal force bounds and the (true, round) friction cone, which contains the pyramid.
            EXPECT_GE(f.z(), kFMin - tol);
            EXPECT_LE(f.z(), kFMax + tol);
            EXPECT_LE(f.head<2>().norm(), kMu * f.z() + tol) << foot->getName();
            // Centre of pressure in the sole.
            const double px = -tau.y() / f.z(), py = tau.x() / f.z();
            EXPECT_GE(px, kXMin - tol);
            EXPECT_LE(px, kXMax + tol);
            EXPECT_GE(py, kYMin - tol);
            EXPECT_LE(py, kYMax + tol);
            // The foot does not accelerate.
            const math::Vector6d foot_acc =
                robot->getFrameFreeFloatingJacobian(foot->getContactFrame()) * x.head(robot->getGeneralizedVelocitySize()) +
                robot->getFrameBiasAcc(foot->getContactFrame());
            EXPECT_LT(foot_acc.norm(), 1e-6);
        }
        // Newton: the contact forces and gravity accelerate the CoM; the CoM
        // task asked it to stay, so the feet carry the weight.
        const double mass = robot->getTotalMass();
        const Eigen::Vector3d com_acc =
            robot->getCenterOfMassJacobian() * x.head(robot->getGeneralizedVelocitySize()) + robot->getCenterOfMassBiasAcc();
        EXPECT_LT((total_force - mass * (com_acc - gravity)).norm(), 1e-5 * mass * 9.81);
        EXPECT_LT((total_force + mass * gravity).norm(), 1e-3 * mass * 9.81) << "trial " << trial;
    }
}

TEST(Contacts, AnInactiveContactExertsNothingAndForcesRampOnActivation)
{
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    const int n = robot->getNrOfDegreesOfFreedom();
    robot->setRobotState(Eigen::Matrix4d::Identity(), Eigen::VectorXd::Zero(n), math::Vector6d::Zero(),
                         Eigen::VectorXd::Zero(n), Eigen::Vector3d(0, 0, -9.81));
    optim::Controller controller("c", robot);
    auto left = addFoot(controller, "left_foot", "left_sole_link");
    auto right = addFoot(controller, "right_foot", "right_sole_link");
    controller.addTask<task::CoMTask>("com")->pid()->setProportionalGain(10.0);
    controller.addTask<task::JointAccelerationTask>("posture")->setWeight(1e-3);
    // Without a cost on the forces their split between the feet is not
    // unique, and the solver may jump between splits: regularise them.
    controller.addTask<task::RegularisationTask<optim::ControlVariable::ExternalWrenches>>("wrenches")->setWeight(1e-5);
    right->setRampDuration(0.1);
    for (const auto& object : controller.getTasks())
        object->activate();
    controller.getConstraint("DynamicsEquation")->activate();
    controller.getConstraint("FloatingBaseNotActuated")->activate();
    left->activate();
    const double mass = robot->getTotalMass(), weight = mass * 9.81;
    // Newton, vertically: the feet's forces and gravity accelerate the CoM.
    const auto vertical_newton_residual = [&] {
        const Eigen::VectorXd dnu = controller.getSolution().head(robot->getGeneralizedVelocitySize());
        const double com_acc_z = (robot->getCenterOfMassJacobian() * dnu + robot->getCenterOfMassBiasAcc())[2];
        return left->getWrench()[2] + right->getWrench()[2] - mass * (com_acc_z + 9.81);
    };
    ASSERT_TRUE(controller.update(0.0, 0.001));
    EXPECT_LT(right->getWrench().norm(), 1e-6) << "an inactive contact pushed";
    EXPECT_LT(std::abs(vertical_newton_residual()), 1e-6 * weight);

    // The right foot comes in: its force stays under the ramped bound and moves continuously.
    right->activate();
    double previous = 0.0;
    for (int k = 1; k <= 100; ++k) {
        ASSERT_TRUE(controller.update(k * 0.001, 0.001)) << optim::toString(controller.getReturnCode()) << " at " << k;
        const double fz = right->getWrench()[2];
        EXPECT_LE(fz, right->getRampFactor() * 2.0 * weight + 1e-6);
        EXPECT_LT(std::abs(fz - previous), 0.05 * weight) << "the force jumped at cycle " << k;
        previous = fz;
    }
    // The left foot leaves: its force ramps down to nothing, the right one takes it all.
    left->setRampDuration(0.1);
    left->deactivate();
    previous = left->getWrench()[2];
    for (int k = 101; k <= 200; ++k) {
        ASSERT_TRUE(controller.update(k * 0.001, 0.001));
        const double fz = left->getWrench()[2];
        EXPECT_LT(std::abs(fz - previous), 0.05 * weight) << "the force jumped at cycle " << k;
        previous = fz;
        EXPECT_LT(std::abs(vertical_newton_residual()), 1e-6 * weight);
    }
    EXPECT_EQ(left->getState(), common::TaskState::Deactivated);
    ASSERT_TRUE(controller.update(0.201, 0.001));
    EXPECT_LT(left->getWrench().norm(), 1e-6);
    EXPECT_LT(std::abs(vertical_newton_residual()), 1e-6 * weight);
    EXPECT_GT(right->getWrench()[2], kFMin);
}

TEST(Contacts, AContactIsItsPartsUsedAlone)
{
    // The same two feet, once as Contacts and once as a wrench owner (a
    // WrenchTask of weight 0) with a ContactExistenceConditionConstraint and
    // a LinearizedCoulombConstraint each: the same solution.
    auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
    const int n = robot->getNrOfDegreesOfFreedom();
    std::mt19937 rng(32);
    robot->setRobotState(test::randomPose(rng), test::randomVector(n, rng, 0.05), test::randomVector(6, rng, 0.1),
                         test::randomVector(n, rng, 0.1), Eigen::Vector3d(0, 0, -9.81));
    const auto common_tasks = [](optim::Controller& controller) {
        controller.addTask<task::CoMTask>("com")->pid()->setProportionalGain(10.0);
        controller.addTask<task::JointAccelerationTask>("posture")->setWeight(1e-3);
        controller.addTask<task::RegularisationTask<optim::ControlVariable::ExternalWrenches>>("wrenches")
            ->setWeight(1e-5);
    };
    optim::Controller whole("whole", robot, optim::ResolutionStrategy::OneLevelWeighted,
                            optim::QPSolverImplType::eiquadprog);
    common_tasks(whole);
    optim::Controller parts("parts", robot, optim::ResolutionStrategy::OneLevelWeighted,
                            optim::QPSolverImplType::eiquadprog);
    common_tasks(parts);
    for (const std::string frame : {"left_sole_link", "right_sole_link"}) {
        auto contact = whole.addConstraint<constraint::Contact>(frame + "_contact");
        contact->setContactFrame(frame);
        contact->setFrictionCoeff(kMu);
        contact->setNumberOfFaces(6);
        contact->setNormalForceLimits(kFMin, kFMax);
        contact->setExistenceDamping(2.0);

        auto owner = parts.addTask<task::WrenchTask>(frame + "_wrench");
        owner->setFrame(frame);
        owner->setWeight(0.0);
        auto existence = parts.addConstraint<constraint::ContactExistenceConditionConstraint>(frame + "_existence");
        existence->setContactFrame(frame);
        existence->setExistenceDamping(2.0);
        auto friction = std::make_shared<constraint::LinearizedCoulombConstraint>(frame + "_friction");
        friction->setExternalWrenchIndex(owner->getExternalWrenchIndex());
        friction->setContactFrame(frame);
        friction->setFrictionCoeff(kMu);
        friction->setNumberOfFaces(6);
        friction->setNormalForceLimits(kFMin, kFMax);
        parts.addConstraint(friction);
    }
    whole.activateTasksAndConstraints();
    parts.activateTasksAndConstraints();
    ASSERT_TRUE(whole.update(0.0, 0.001));
    ASSERT_TRUE(parts.update(0.0, 0.001));
    ASSERT_EQ(whole.getSolution().size(), parts.getSolution().size());
    EXPECT_LT((whole.getSolution() - parts.getSolution()).norm(), 1e-6 * (1.0 + whole.getSolution().norm()));
    // And the parts alone respect what they stand for.
    const auto& wrench = std::dynamic_pointer_cast<task::WrenchTask>(parts.getTask("left_sole_link_wrench"))->getWrench();
    const Eigen::Matrix3d R = robot->getTransform("left_sole_link").topLeftCorner<3, 3>();
    const Eigen::Vector3d f = R.transpose() * wrench.head<3>();
    EXPECT_GE(f.z(), kFMin - 1e-6);
    EXPECT_LE(f.head<2>().norm(), kMu * f.z() + 1e-6);
}
