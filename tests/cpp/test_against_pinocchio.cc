// orca's dynamics against Pinocchio's own algorithms, called directly here.
#include "TestRobots.h"

#include <orca/orca.h>

#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <set>

using namespace orca;
using optim::ControlVariable;

namespace {

struct Reference {
    pinocchio::Model model;
    std::unique_ptr<pinocchio::Data> data;
};

Reference loadReference(const robot::RobotModel& robot)
{
    Reference ref;
    const std::string path = robot.getUrdfUrl();
    // Resolve the URI with a plain string replacement, not orca's resolver.
    const std::string prefix = "package://example-robot-data/robots/";
    const std::string file = std::string(ORCA_TEST_ROBOTS_DIR) + "/" + path.substr(prefix.size());
    if (robot.isFloatingBase())
        pinocchio::urdf::buildModel(file, pinocchio::JointModelFreeFlyer(), ref.model, false, /*mimic=*/true);
    else
        pinocchio::urdf::buildModel(file, ref.model, false, /*mimic=*/true);
    ref.data = std::make_unique<pinocchio::Data>(ref.model);
    return ref;
}

/// Pinocchio's (q, v) for the state orca was given: a continuous joint's
/// angle as (cos, sin), a mimic joint none (it follows its leader), and the
/// free flyer takes the root pose and the root twist expressed in the root frame.
void toPinocchio(const robot::RobotModel& robot, const Eigen::Matrix4d& world_H_base, const Eigen::VectorXd& base_vel,
                 const pinocchio::Model& model, Eigen::VectorXd& q, Eigen::VectorXd& v)
{
    q = pinocchio::neutral(model);
    v.setZero(model.nv);
    const int first = robot.isFloatingBase() ? 2 : 1;
    for (int j = first, i = 0; j < model.njoints; ++j) {
        const auto& joint = model.joints[j];
        if (joint.nv() == 0)
            continue; // a mimic joint
        if (joint.nq() == 2) {
            q[joint.idx_q()] = std::cos(robot.getJointPos()[i]);
            q[joint.idx_q() + 1] = std::sin(robot.getJointPos()[i]);
        } else {
            q[joint.idx_q()] = robot.getJointPos()[i];
        }
        v[joint.idx_v()] = robot.getJointVel()[i];
        ++i;
    }
    if (robot.isFloatingBase()) {
        const Eigen::Matrix3d R = world_H_base.topLeftCorner<3, 3>();
        q.head<3>() = world_H_base.topRightCorner<3, 1>();
        q.segment<4>(3) = Eigen::Quaterniond(R).coeffs();
        v.head<3>() = R.transpose() * base_vel.head<3>();
        v.segment<3>(3) = R.transpose() * base_vel.tail<3>();
    }
}

/// A random state (base pose and twist on a floating base, joint positions
/// within their limits, joint velocities) set on `robot`, as Pinocchio's (q, v).
void setRandomState(robot::RobotModel& robot, const Reference& ref, std::mt19937& rng, Eigen::VectorXd& pin_q,
                    Eigen::VectorXd& pin_v)
{
    const bool floating = robot.isFloatingBase();
    const Eigen::Matrix4d world_H_base = floating ? test::randomPose(rng) : Eigen::Matrix4d::Identity();
    const Eigen::VectorXd base_vel = test::randomVector(6, rng);
    const Eigen::VectorXd q = test::randomWithin(robot.getJointPosMin(), robot.getJointPosMax(), rng);
    const Eigen::VectorXd qd = test::randomVector(robot.getNrOfDegreesOfFreedom(), rng);
    if (floating)
        robot.setRobotState(world_H_base, q, base_vel, qd, Eigen::Vector3d(0, 0, -9.81));
    else
        robot.setRobotState(q, qd);
    toPinocchio(robot, world_H_base, base_vel, ref.model, pin_q, pin_v);
}

class DynamicsAgainstRnea : public ::testing::TestWithParam<std::pair<std::string, robot::BaseType>> {};

} // namespace

// -M dnu + S tau + sum J_i' w_i - (C + G) must equal S tau - rnea(q, v, dnu, fext).
TEST_P(DynamicsAgainstRnea, MatchesRneaAndCrbaAtRandomStates)
{
    const auto [url, base] = GetParam();
    auto robot = test::loadRobot(url, base);
    const Reference ref = loadReference(*robot);
    const bool floating = robot->isFloatingBase();
    const std::vector<std::string> wrench_frames =
        floating ? std::vector<std::string>{"left_sole_link", "right_sole_link"} : std::vector<std::string>{"panda_hand"};

    auto mapping = std::make_shared<optim::ControlVariableMapping>(robot->getNrOfDegreesOfFreedom(), floating);
    for (const auto& frame : wrench_frames)
        mapping->addExternalWrench(frame);
    constraint::DynamicsEquationConstraint dynamics;
    dynamics.setRobotModel(robot);
    dynamics.setControlVariableMapping(mapping);
    dynamics.resize();

    std::mt19937 rng(7);
    const int nv = robot->getGeneralizedVelocitySize();
    const int n = robot->getNrOfDegreesOfFreedom();
    for (int trial = 0; trial < 20; ++trial) {
        Eigen::VectorXd pin_q, pin_v;
        setRandomState(*robot, ref, rng, pin_q, pin_v);
        dynamics.update();

        const Eigen::VectorXd X = test::randomVector(mapping->getTotalSize(), rng, 10.0);
        const Eigen::VectorXd dnu = X.segment(mapping->getIndex(ControlVariable::GeneralisedAcceleration), nv);
        const Eigen::VectorXd tau_j = X.segment(mapping->getIndex(ControlVariable::JointTorque), n);

        // External wrenches, given at each frame origin in world axes, as
        // Pinocchio's forces in the local frame of the frame's parent joint.
        pinocchio::forwardKinematics(ref.model, *ref.data, pin_q);
        pinocchio::container::aligned_vector<pinocchio::Force> fext(ref.model.njoints, pinocchio::Force::Zero());
        for (std::size_t i = 0; i < wrench_frames.size(); ++i) {
            const auto& frame = ref.model.frames[ref.model.getFrameId(wrench_frames[i])];
            const pinocchio::SE3 oMf = ref.data->oMi[frame.parentJoint] * frame.placement;
            const pinocchio::SE3 world_aligned_at_frame(Eigen::Matrix3d::Identity(), oMf.translation());
            const Eigen::VectorXd w = X.segment(mapping->getIndex(ControlVariable::ExternalWrench, int(i)), 6);
            const pinocchio::Force wrench(w.head<3>(), w.tail<3>());
            fext[frame.parentJoint] +=
                (ref.data->oMi[frame.parentJoint].inverse() * world_aligned_at_frame).act(wrench);
        }
        const Eigen::VectorXd tau_rnea = pinocchio::rnea(ref.model, *ref.data, pin_q, pin_v, dnu, fext);

        Eigen::VectorXd S_tau = Eigen::VectorXd::Zero(nv);
        S_tau.tail(n) = tau_j;
        const Eigen::VectorXd residual = dynamics.getConstraintMatrix() * X - dynamics.getLowerBound();
        EXPECT_LT((residual - (S_tau - tau_rnea)).norm(), 1e-8 * (1.0 + tau_rnea.norm())) << "trial " << trial;
        EXPECT_EQ(dynamics.getLowerBound(), dynamics.getUpperBound());

        pinocchio::crba(ref.model, *ref.data, pin_q);
        Eigen::MatrixXd M = ref.data->M;
        M.triangularView<Eigen::StrictlyLower>() = M.transpose().triangularView<Eigen::StrictlyLower>();
        EXPECT_LT((robot->getMassMatrix() - M).norm(), 1e-9 * M.norm());
        const Eigen::VectorXd h = pinocchio::nonLinearEffects(ref.model, *ref.data, pin_q, pin_v);
        EXPECT_LT((robot->getGeneralizedBiasForces() - h).norm(), 1e-9 * (1.0 + h.norm()));
        const Eigen::VectorXd g = pinocchio::computeGeneralizedGravity(ref.model, *ref.data, pin_q);
        EXPECT_LT((robot->getGeneralizedGravityTorques() - g).norm(), 1e-9 * (1.0 + g.norm()));
    }
}

// The CoM and the centroidal momentum (orca takes them from its CRBA and
// Newton-Euler passes) against Pinocchio's own centre-of-mass and centroidal
// algorithms, at dnu = 0 for the bias terms.
TEST_P(DynamicsAgainstRnea, CentreOfMassAndCentroidalMomentumMatchPinocchio)
{
    const auto [url, base] = GetParam();
    auto robot = test::loadRobot(url, base);
    const Reference ref = loadReference(*robot);
    std::mt19937 rng(11);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot->getGeneralizedVelocitySize());
    for (int trial = 0; trial < 10; ++trial) {
        Eigen::VectorXd pin_q, pin_v;
        setRandomState(*robot, ref, rng, pin_q, pin_v);

        pinocchio::centerOfMass(ref.model, *ref.data, pin_q, pin_v, zero);
        const double scale = 1.0 + ref.data->acom[0].norm();
        EXPECT_LT((robot->getCenterOfMassPosition() - ref.data->com[0]).norm(), 1e-10) << "trial " << trial;
        EXPECT_LT((robot->getCenterOfMassVelocity() - ref.data->vcom[0]).norm(), 1e-10) << "trial " << trial;
        EXPECT_LT((robot->getCenterOfMassBiasAcc() - ref.data->acom[0]).norm(), 1e-10 * scale) << "trial " << trial;

        pinocchio::computeCentroidalMomentumTimeVariation(ref.model, *ref.data, pin_q, pin_v, zero);
        const Eigen::Matrix<double, 6, 1> h = ref.data->hg.toVector(), dh = ref.data->dhg.toVector();
        EXPECT_LT((robot->getCentroidalMomentum() - h).norm(), 1e-10 * (1.0 + h.norm())) << "trial " << trial;
        EXPECT_LT((robot->getCentroidalMomentumBiasRate() - dh).norm(), 1e-9 * (1.0 + dh.norm())) << "trial " << trial;
        pinocchio::ccrba(ref.model, *ref.data, pin_q, pin_v);
        EXPECT_LT((robot->getCentroidalMomentumMatrix() - ref.data->Ag).norm(), 1e-10 * (1.0 + ref.data->Ag.norm()))
            << "trial " << trial;
    }
}

INSTANTIATE_TEST_SUITE_P(PandaAndTalos, DynamicsAgainstRnea,
                         ::testing::Values(std::make_pair(test::kPandaUrdf, robot::BaseType::Fixed),
                                           std::make_pair(test::kTalosUrdf, robot::BaseType::Floating)),
                         test::robotName);

// The standalone use from the original documentation, as written there.
TEST(DynamicsEquationStandalone, HoldsTheEquationAtTheModelState)
{
    const std::string urdf = test::kPandaUrdf;
    orca::constraint::DynamicsEquationConstraint dyn_eq;
    dyn_eq.loadRobotModel( urdf );
    dyn_eq.setGravity( Eigen::Vector3d(0,0,-9.81) );
    dyn_eq.update(); // <-- Now initialized

    const auto& robot = *dyn_eq.getRobotModel();
    const Reference ref = loadReference(robot);
    const int n = robot.getNrOfDegreesOfFreedom();
    Eigen::VectorXd q = pinocchio::neutral(ref.model);
    pinocchio::crba(ref.model, *ref.data, q);
    Eigen::MatrixXd M = ref.data->M;
    M.triangularView<Eigen::StrictlyLower>() = M.transpose().triangularView<Eigen::StrictlyLower>();

    Eigen::MatrixXd expected(n, 2 * n);
    expected << -M, Eigen::MatrixXd::Identity(n, n);
    EXPECT_LT((dyn_eq.getConstraintMatrix() - expected).norm(), 1e-9);
    const Eigen::VectorXd g = pinocchio::computeGeneralizedGravity(ref.model, *ref.data, q);
    EXPECT_LT((dyn_eq.getLowerBound() - g).norm(), 1e-9);
    EXPECT_LT((dyn_eq.getUpperBound() - g).norm(), 1e-9);
    EXPECT_GT(g.norm(), 1.0); // gravity really loads the arm at the neutral posture
}

// One controller cycle: the torque is the inverse dynamics of the returned
// accelerations, and those realise the Cartesian task's desired acceleration.
TEST(ControllerCycle, TorqueIsRneaOfTheAccelerationsAndTheTaskIsRealised)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    const Reference ref = loadReference(*robot);
    std::mt19937 rng(3);
    for (int trial = 0; trial < 5; ++trial) {
        test::setRandomState(*robot, rng);
        optim::Controller controller("controller", robot);
        auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
        servo->setControlFrame("panda_hand");
        servo->pid()->setProportionalGain(100.0);
        servo->pid()->setDerivativeGain(20.0);
        Eigen::Matrix4d target = robot->getTransform("panda_hand");
        target.topRightCorner<3, 1>() += Eigen::Vector3d(0.05, -0.03, 0.02);
        servo->setDesired(target, math::Vector6d::Zero(), math::Vector6d::Zero());
        auto task = std::make_shared<task::CartesianTask>("hand");
        task->setServoController(servo);
        controller.addTask(task);
        controller.activateTasksAndConstraints();

        ASSERT_TRUE(controller.update(0.0, 0.001)) << optim::toString(controller.getReturnCode());
        const Eigen::VectorXd dnu = controller.getJointAccelerationCommand();
        Eigen::VectorXd pin_q, pin_v;
        toPinocchio(*robot, Eigen::Matrix4d::Identity(), Eigen::VectorXd::Zero(6), ref.model, pin_q, pin_v);
        const Eigen::VectorXd tau = pinocchio::rnea(ref.model, *ref.data, pin_q, pin_v, dnu);
        const auto torques = controller.getControlVariableMapping().getSegment(optim::ControlVariable::JointTorque);
        EXPECT_LT((controller.getSolution().segment(torques.start, torques.size) - tau).norm(), 1e-6 * tau.norm())
            << "trial " << trial;
        // The command sent is that torque within the URDF's effort limits
        // (random states ask for more than the Panda's motors give).
        const Eigen::VectorXd& limit = robot->getJointTorqueMax();
        const auto clamped = [&](const Eigen::VectorXd& t) { return t.cwiseMax(-limit).cwiseMin(limit).eval(); };
        EXPECT_LT((controller.getJointTorqueCommand() - clamped(tau)).norm(), 1e-6 * tau.norm()) << "trial " << trial;

        const Eigen::VectorXd achieved =
            robot->getFrameFreeFloatingJacobian("panda_hand") * dnu + robot->getFrameBiasAcc("panda_hand");
        const math::Vector6d desired = servo->getCommand();
        EXPECT_LT((achieved - desired).norm(), 1e-4 * desired.norm()) << "trial " << trial;

        controller.removeGravityTorquesFromSolution(true);
        ASSERT_TRUE(controller.update(0.0, 0.001));
        const Eigen::VectorXd g = pinocchio::computeGeneralizedGravity(ref.model, *ref.data, pin_q);
        EXPECT_LT((controller.getJointTorqueCommand() - clamped(tau - g)).norm(), 1e-6 * tau.norm());
    }
}

namespace {

// A branching tree with every kind of joint orca accepts: revolute joints on
// an axis of their frame and on an oblique one, a continuous (unbounded)
// joint, prismatic joints on an axis and on an oblique one, and a fixed
// joint whose link Pinocchio merges into its parent's body. The links' centres
// of mass are off their frames and their inertias are not diagonal.
std::string link(const std::string& name, double mass, const std::string& com_xyz, const std::string& com_rpy)
{
    return "<link name='" + name + "'><inertial><origin xyz='" + com_xyz + "' rpy='" + com_rpy + "'/><mass value='" +
           std::to_string(mass) +
           "'/><inertia ixx='0.05' ixy='0.004' ixz='-0.003' iyy='0.04' iyz='0.002' izz='0.03'/></inertial></link>";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& xyz, const std::string& rpy, const std::string& axis)
{
    std::string limits = type == "prismatic" ? "lower='-0.3' upper='0.4'" : "lower='-2.5' upper='2.0'";
    return "<joint name='" + name + "' type='" + type + "'><parent link='" + parent + "'/><child link='" + child +
           "'/><origin xyz='" + xyz + "' rpy='" + rpy + "'/>" +
           (type == "fixed" ? "" : "<axis xyz='" + axis + "'/><limit " + limits + " effort='50' velocity='3'/>") +
           "</joint>";
}

std::string everyJointKindUrdf()
{
    return "<robot name='tree'>" + link("base", 3.0, "0.01 0.02 0.05", "0 0 0") +
           link("upper", 1.5, "0.1 0 0.02", "0.2 0.1 0") + link("spinner", 0.8, "0 0.03 0.1", "0 0.3 0.5") +
           link("slider", 0.6, "0.02 0.01 0", "0 0 0.7") + link("side", 1.1, "0 -0.05 0.02", "0.4 0 0") +
           link("oblique_slider", 0.4, "0.01 0.01 0.01", "0 0 0") + link("tool", 0.3, "0 0 0.04", "0.1 0.2 0.3") +
           joint("shoulder", "revolute", "base", "upper", "0 0 0.3", "0.3 -0.2 0.1", "0 0 1") +
           joint("wrist", "continuous", "upper", "spinner", "0.4 0 0", "0 1.2 0", "0.6 0 0.8") +
           joint("lift", "prismatic", "spinner", "slider", "0 0.1 0.2", "0.5 0 0", "0 1 0") +
           joint("elbow", "revolute", "upper", "side", "0.2 0.1 0", "0 0 -0.8", "0.36 0.48 0.8") +
           joint("reach", "prismatic", "side", "oblique_slider", "0 0 0.15", "0 0 0", "0.48 0.6 0.64") +
           joint("tool_mount", "fixed", "oblique_slider", "tool", "0.05 0 0.02", "0.3 0 0", "") + "</robot>";
}

class EveryJointKind : public ::testing::TestWithParam<robot::BaseType> {};

} // namespace

// Placements, Jacobians, velocities and accelerations of every frame, M, the
// bias and gravity forces, the CoM and the centroidal momentum, against
// Pinocchio's algorithms, at random states of the tree.
TEST_P(EveryJointKind, MatchPinocchioOnEveryFrame)
{
    const std::string path = ::testing::TempDir() + "/every_joint_kind.urdf";
    std::ofstream(path) << everyJointKindUrdf();
    auto robot = test::loadRobot(path, GetParam());
    pinocchio::Model model;
    if (robot->isFloatingBase())
        pinocchio::urdf::buildModel(path, pinocchio::JointModelFreeFlyer(), model);
    else
        pinocchio::urdf::buildModel(path, model);
    pinocchio::Data data(model);
    ASSERT_EQ(robot->getNrOfDegreesOfFreedom(), 5);
    std::set<std::string> kinds;
    for (std::size_t j = robot->isFloatingBase() ? 2 : 1; j < model.joints.size(); ++j)
        kinds.insert(model.joints[j].shortname());
    const std::set<std::string> expected = {"JointModelRZ", "JointModelRevoluteUnboundedUnaligned", "JointModelPY",
                                            "JointModelRevoluteUnaligned", "JointModelPrismaticUnaligned"};
    EXPECT_EQ(kinds, expected);

    std::mt19937 rng(5);
    for (int trial = 0; trial < 10; ++trial) {
        const bool floating = robot->isFloatingBase();
        const Eigen::Matrix4d world_H_base = floating ? test::randomPose(rng) : Eigen::Matrix4d::Identity();
        const Eigen::VectorXd base_vel = test::randomVector(6, rng);
        const Eigen::VectorXd joint_pos = test::randomVector(5, rng, 2.0);
        const Eigen::VectorXd joint_vel = test::randomVector(5, rng, 2.0);
        if (floating)
            robot->setRobotState(world_H_base, joint_pos, base_vel, joint_vel, Eigen::Vector3d(0.5, -0.3, -9.81));
        else
            robot->setRobotState(joint_pos, joint_vel);
        model.gravity.linear(robot->getGravity());
        Eigen::VectorXd q, v;
        toPinocchio(*robot, world_H_base, base_vel, model, q, v);
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv);

        pinocchio::forwardKinematics(model, data, q, v, zero);
        pinocchio::updateFramePlacements(model, data);
        pinocchio::computeJointJacobians(model, data, q);
        for (std::size_t f = 0; f < model.frames.size(); ++f) {
            const int frame = static_cast<int>(f);
            const std::string& name = model.frames[f].name;
            EXPECT_LT((robot->getTransform(frame) - data.oMf[f].toHomogeneousMatrix()).norm(), 1e-12)
                << name << ", trial " << trial;
            Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, model.nv);
            pinocchio::getFrameJacobian(model, data, f, pinocchio::LOCAL_WORLD_ALIGNED, J);
            EXPECT_LT((robot->getFrameFreeFloatingJacobian(name) - J).norm(), 1e-12) << name << ", trial " << trial;
            const auto velocity = pinocchio::getFrameVelocity(model, data, f, pinocchio::LOCAL_WORLD_ALIGNED);
            EXPECT_LT((robot->getFrameVelocity(frame) - velocity.toVector()).norm(), 1e-12)
                << name << ", trial " << trial;
            const auto acceleration =
                pinocchio::getFrameClassicalAcceleration(model, data, f, pinocchio::LOCAL_WORLD_ALIGNED);
            EXPECT_LT((robot->getFrameBiasAcc(frame) - acceleration.toVector()).norm(), 1e-11)
                << name << ", trial " << trial;
        }

        pinocchio::crba(model, data, q);
        Eigen::MatrixXd M = data.M;
        M.triangularView<Eigen::StrictlyLower>() = M.transpose().triangularView<Eigen::StrictlyLower>();
        EXPECT_LT((robot->getMassMatrix() - M).norm(), 1e-12 * M.norm()) << "trial " << trial;
        const Eigen::VectorXd h = pinocchio::nonLinearEffects(model, data, q, v);
        EXPECT_LT((robot->getGeneralizedBiasForces() - h).norm(), 1e-11 * (1.0 + h.norm())) << "trial " << trial;
        const Eigen::VectorXd g = pinocchio::computeGeneralizedGravity(model, data, q);
        EXPECT_LT((robot->getGeneralizedGravityTorques() - g).norm(), 1e-11 * (1.0 + g.norm())) << "trial " << trial;

        pinocchio::centerOfMass(model, data, q, v, zero);
        EXPECT_LT((robot->getCenterOfMassPosition() - data.com[0]).norm(), 1e-12) << "trial " << trial;
        EXPECT_LT((robot->getCenterOfMassVelocity() - data.vcom[0]).norm(), 1e-12) << "trial " << trial;
        EXPECT_LT((robot->getCenterOfMassBiasAcc() - data.acom[0]).norm(), 1e-11) << "trial " << trial;
        pinocchio::computeCentroidalMomentumTimeVariation(model, data, q, v, zero);
        EXPECT_LT((robot->getCentroidalMomentum() - data.hg.toVector()).norm(), 1e-12) << "trial " << trial;
        EXPECT_LT((robot->getCentroidalMomentumBiasRate() - data.dhg.toVector()).norm(), 1e-11) << "trial " << trial;
        pinocchio::ccrba(model, data, q, v);
        EXPECT_LT((robot->getCentroidalMomentumMatrix() - data.Ag).norm(), 1e-12) << "trial " << trial;
    }
}

INSTANTIATE_TEST_SUITE_P(FixedAndFloating, EveryJointKind,
                         ::testing::Values(robot::BaseType::Fixed, robot::BaseType::Floating),
                         [](const auto& info) { return info.param == robot::BaseType::Fixed ? "Fixed" : "Floating"; });
