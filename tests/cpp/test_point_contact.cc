// Point contacts on a Go1 (four ball feet): the rows against their closed
// form, Newton and Euler on the trunk, the reduced problem against the full
// one, and the forces through a contact's ramp.
#include "Backends.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace orca;

namespace {
const std::string kGo1Urdf = "package://example-robot-data/robots/go1_description/urdf/go1.urdf";
const std::vector<std::string> kFeet = {"FR_foot", "FL_foot", "RR_foot", "RL_foot"};
constexpr double kMu = 0.7, kMargin = 0.1, kFMin = 2.0, kFMax = 150.0;
constexpr double kPi = 3.14159265358979323846;

/// A standing posture (hip, thigh, knee of each leg) and a trunk pose and
/// twist drawn at random about it; gravity along the trunk's -z, so that the
/// feet can carry the weight.
void standingState(robot::RobotModel& robot, std::mt19937& rng, double spread)
{
    const int n = robot.getNrOfDegreesOfFreedom();
    Eigen::VectorXd q(n);
    for (int leg = 0; leg < 4; ++leg)
        q.segment<3>(3 * leg) << 0.0, 0.8, -1.6;
    q += test::randomVector(n, rng, 0.2 * spread);
    const Eigen::VectorXd r = test::randomVector(6, rng, spread);
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(0.3 * r[0], Eigen::Vector3d::UnitX()) *
                                  Eigen::AngleAxisd(0.3 * r[1], Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(r[2], Eigen::Vector3d::UnitZ()))
                                     .toRotationMatrix();
    pose.topRightCorner<3, 1>() = r.tail<3>();
    const Eigen::Vector3d gravity = pose.topLeftCorner<3, 3>() * Eigen::Vector3d(0, 0, -9.81);
    robot.setRobotState(pose, q, test::randomVector(6, rng, 0.3 * spread), test::randomVector(n, rng, spread),
                        gravity);
}

struct Go1Controller {
    std::unique_ptr<optim::Controller> controller;
    std::vector<std::shared_ptr<constraint::PointContact>> feet;
};

/// Go1 on its four feet: CoM, trunk orientation, posture, the forces
/// regularised, torque limits; the cones' normal against gravity.
Go1Controller go1Controller(const std::shared_ptr<robot::RobotModel>& robot, optim::QPSolverImplType solver,
                            bool reduce, optim::ResolutionStrategy strategy = optim::ResolutionStrategy::OneLevelWeighted,
                            double foot_radius = 0.0)
{
    Go1Controller go1;
    go1.controller = std::make_unique<optim::Controller>("go1", robot, strategy, solver);
    go1.controller->setProblemReduction(reduce);
    const Eigen::Matrix3d ground = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), -robot->getGravity())
                                       .toRotationMatrix();
    for (const auto& foot : kFeet) {
        auto contact = go1.controller->addConstraint<constraint::PointContact>(foot);
        contact->setContactFrame(foot);
        contact->setFrictionCoeff(kMu);
        contact->setMargin(kMargin);
        contact->setNumberOfFaces(6);
        contact->setConeOrientation(ground);
        contact->setNormalForceLimits(kFMin, kFMax);
        contact->setFootRadius(foot_radius);
        go1.feet.push_back(contact);
    }
    auto com = go1.controller->addTask<task::CoMTask>("com");
    com->pid()->setProportionalGain(30.0);
    com->setDesired(robot->getCenterOfMassPosition() + Eigen::Vector3d(0.01, -0.01, 0.02), Eigen::Vector3d::Zero(),
                    Eigen::Vector3d::Zero());
    auto servo = std::make_shared<common::CartesianAccelerationPID>("trunk_servo");
    servo->setControlFrame("trunk");
    servo->pid()->setProportionalGain(30.0);
    auto trunk = go1.controller->addTask<task::CartesianTask>("trunk");
    trunk->setServoController(servo);
    trunk->setSelection((math::Vector6d() << 0, 0, 0, 1, 1, 1).finished());
    auto posture = go1.controller->addTask<task::JointAccelerationTask>("posture");
    posture->setWeight(1e-3);
    posture->pid()->setProportionalGain(10.0);
    go1.controller->addTask<task::RegularisationTask<optim::ControlVariable::ExternalWrenches>>("forces")->setWeight(1e-4);
    go1.controller->addConstraint<constraint::JointTorqueLimitConstraint>("torque_limits");
    go1.controller->activateTasksAndConstraints();
    return go1;
}

/// How far a foot is from holding, at the solution's dnu: the acceleration of
/// its frame's origin for a point foot; for a ball foot of centre c touching
/// at p, a_c - alpha x (c - p), which rolling without slipping makes zero.
Eigen::Vector3d pointAcceleration(const robot::RobotModel& robot, const constraint::PointContact& foot,
                                  const Eigen::VectorXd& dnu)
{
    const int index = robot.getFrameIndex(foot.getContactFrame());
    Eigen::MatrixXd J(6, robot.getGeneralizedVelocitySize());
    robot.getFrameFreeFloatingJacobian(index, J);
    const math::Vector6d acceleration = J * dnu + robot.getFrameBiasAcc(index);
    const Eigen::Vector3d centre_to_point =
        foot.getContactPosition() - robot.getTransform(index).topRightCorner<3, 1>();
    return acceleration.head<3>() + acceleration.tail<3>().cross(centre_to_point);
}

class PointContacts : public ::testing::TestWithParam<optim::QPSolverImplType> {};
} // namespace

// The rows of one contact, row block by row block: the point's acceleration
// (3 rows on dnu), the pyramid and the normal force (on f), tau = 0 (on tau).
TEST(PointContact, RowsAreTheClosedForm)
{
    auto robot = test::loadRobot(kGo1Urdf, robot::BaseType::Floating);
    std::mt19937 rng(7);
    standingState(*robot, rng, 1.0);
    auto go1 = go1Controller(robot, optim::QPSolverImplType::eiquadprog, true);
    const auto& foot = go1.feet[1];
    foot->setExistenceDamping(3.0);
    constexpr int faces = 6;
    ASSERT_TRUE(go1.controller->update(0.0, 0.001))
        << optim::toString(go1.controller->getReturnCode()) << ": " << go1.controller->getErrorMessage();

    const int nv = robot->getGeneralizedVelocitySize();
    const Eigen::MatrixXd& C = foot->getConstraintMatrix();
    const Eigen::VectorXd &lb = foot->getLowerBound(), &ub = foot->getUpperBound();
    ASSERT_EQ(C.rows(), 3 + faces + 1 + 3);
    ASSERT_EQ(C.cols(), nv + 6);

    // The point does not accelerate: J_lin dnu = -dJ_lin nu - Kd J_lin nu.
    const Eigen::MatrixXd J = robot->getFrameFreeFloatingJacobian(foot->getContactFrame());
    const Eigen::Vector3d rhs = -robot->getFrameBiasAcc(foot->getContactFrame()).head<3>() -
                                3.0 * J.topRows<3>() * robot->getGeneralizedVelocity();
    EXPECT_LT((C.topLeftCorner(3, nv) - J.topRows<3>()).norm(), 1e-12);
    EXPECT_TRUE(C.topRightCorner(3, 6).isZero());
    EXPECT_LT((lb.head<3>() - rhs).norm(), 1e-12);
    EXPECT_LT((ub.head<3>() - rhs).norm(), 1e-12);

    // The friction rows act on the force only.
    const Eigen::MatrixXd F = C.block(3, nv, faces + 1, 3);
    EXPECT_TRUE(C.block(3, 0, faces + 1, nv).isZero());
    EXPECT_TRUE(C.block(3, nv + 3, faces + 1, 3).isZero());
    // The pyramid is inscribed in the cone of mu - margin about the ground's
    // normal, in world axes whatever the foot's orientation: every force
    // inside the pyramid's inscribed cone (mu' cos(pi / n)) is admitted, none
    // outside the cone itself, and its edges lie on the cone.
    const Eigen::Vector3d normal = -robot->getGravity().normalized();
    const Eigen::Matrix3d ground =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), normal).toRotationMatrix();
    const double mu = kMu - kMargin;
    const auto force = [&](double normal_force, double tangential, double angle) {
        return Eigen::Vector3d(ground * Eigen::Vector3d(tangential * std::cos(angle), tangential * std::sin(angle),
                                                        normal_force));
    };
    const auto admitted = [&](const Eigen::Vector3d& f) {
        return ((F.topRows(faces) * f).array() <= ub.segment(3, faces).array() + 1e-9).all();
    };
    std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi), share(0.0, 1.0);
    for (int k = 0; k < 1000; ++k) {
        const double theta = angle(rng), fn = 1.0 + 100.0 * share(rng);
        EXPECT_TRUE(admitted(force(fn, 0.999 * mu * std::cos(kPi / faces) * fn, theta)));
        EXPECT_FALSE(admitted(force(fn, 1.001 * mu * fn, theta)));
    }
    for (int edge = 0; edge < faces; ++edge) {
        const Eigen::Vector3d f = force(10.0, 10.0 * mu, 2.0 * kPi * (edge + 0.5) / faces);
        EXPECT_TRUE(admitted(f));
        EXPECT_FALSE(admitted(f + 1e-3 * (f - 10.0 * normal)));
    }
    // The normal force within its bounds, scaled by the ramp (1: activated).
    EXPECT_LT((F.row(faces).transpose() - normal).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(lb[3 + faces], kFMin);
    EXPECT_DOUBLE_EQ(ub[3 + faces], kFMax);

    // tau = 0, the identity on the torque's columns, which it declares determined.
    const int torque_row = 3 + faces + 1;
    EXPECT_TRUE(C.block(torque_row, nv + 3, 3, 3).isIdentity());
    EXPECT_TRUE(C.block(torque_row, 0, 3, nv + 3).isZero());
    EXPECT_TRUE(lb.tail<3>().isZero() && ub.tail<3>().isZero());
    const auto determined = foot->determinedColumns();
    EXPECT_EQ(determined.first_row, torque_row);
    EXPECT_EQ(determined.columns.start, foot->getSegments()[1].start + 3);
    EXPECT_EQ(determined.columns.size, 3);
}

// A ball foot: the contact is at the ball's lowest point along the ground's
// normal, and its rows take the Jacobian there; they ask the ball to roll
// without slipping.
TEST(PointContact, ABallFootHoldsItsLowestPoint)
{
    auto robot = test::loadRobot(kGo1Urdf, robot::BaseType::Floating);
    std::mt19937 rng(23);
    standingState(*robot, rng, 1.0);
    auto go1 = go1Controller(robot, optim::QPSolverImplType::eiquadprog, true,
                             optim::ResolutionStrategy::OneLevelWeighted, 0.02);
    ASSERT_TRUE(go1.controller->update(0.0, 0.001)) << go1.controller->getErrorMessage();
    const int nv = robot->getGeneralizedVelocitySize();
    const Eigen::Vector3d normal = -robot->getGravity().normalized();
    for (const auto& foot : go1.feet) {
        const Eigen::Vector3d centre = robot->getTransform(foot->getContactFrame()).topRightCorner<3, 1>();
        EXPECT_LT((foot->getContactPosition() - (centre - 0.02 * normal)).norm(), 1e-12);
        // The existence rows: the Jacobian at that point, J_lin - [p - c]x J_ang.
        const Eigen::MatrixXd J = robot->getFrameFreeFloatingJacobian(foot->getContactFrame());
        Eigen::Matrix3d lever;
        const Eigen::Vector3d r = foot->getContactPosition() - centre;
        lever << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
        const Eigen::MatrixXd J_point = J.topRows<3>() - lever * J.bottomRows<3>();
        EXPECT_LT((foot->getConstraintMatrix().topLeftCorner(3, nv) - J_point).norm(), 1e-12);
    }
    EXPECT_THROW(go1.feet[0]->setFootRadius(-0.01), Error);
}

// Standing on four points, on every backend, reduced and full: the feet do
// not accelerate (ball feet roll without slipping), push no torque, stay in their cones and bounds, and the
// forces and gravity give the centroidal momentum's rate (Newton and Euler
// about the CoM), whatever the trunk's pose and twist.
TEST_P(PointContacts, SolutionsHoldTheFeetAndObeyNewtonAndEuler)
{
    auto robot = test::loadRobot(kGo1Urdf, robot::BaseType::Floating);
    const int nv = robot->getGeneralizedVelocitySize();
    // eiquadprog is exact; the iterative backends hold the rows to their tolerance.
    const double tol = GetParam() == optim::QPSolverImplType::eiquadprog ? 1e-8 : 1e-5;
    std::mt19937 rng(11);
    for (int trial = 0; trial < 10; ++trial) {
        standingState(*robot, rng, 0.5);
        for (const bool reduce : {true, false}) {
            // Half the trials on ball feet of 2 cm, in contact at their lowest point.
            auto go1 = go1Controller(robot, GetParam(), reduce, optim::ResolutionStrategy::OneLevelWeighted,
                                     trial % 2 == 0 ? 0.0 : 0.02);
            ASSERT_TRUE(go1.controller->update(0.0, 0.001))
                << optim::toString(go1.controller->getReturnCode()) << " trial " << trial;
            const Eigen::VectorXd dnu = go1.controller->getSolution().head(nv);
            const double mass = robot->getTotalMass(), weight = mass * 9.81;
            const Eigen::Vector3d c = robot->getCenterOfMassPosition();
            const Eigen::Vector3d normal = -robot->getGravity().normalized();
            math::Vector6d wrench_about_com = math::Vector6d::Zero();
            for (const auto& foot : go1.feet) {
                const Eigen::Vector3d f = foot->getForce();
                EXPECT_LT(foot->getWrench().tail<3>().norm(), 1e-9) << "a point contact pushed a torque";
                EXPECT_LT(pointAcceleration(*robot, *foot, dnu).norm(), tol * 100.0);
                const double fn = f.dot(normal);
                EXPECT_GE(fn, kFMin - tol * weight);
                EXPECT_LE(fn, kFMax + tol * weight);
                EXPECT_LE((f - fn * normal).norm(), (kMu - kMargin) * fn + tol * weight) << foot->getName();
                const Eigen::Vector3d p = foot->getContactPosition(); // where the force acts
                wrench_about_com.head<3>() += f;
                wrench_about_com.tail<3>() += (p - c).cross(f);
            }
            // d/dt [m dc ; L_c] = [sum f + m g ; sum (p - c) x f].
            wrench_about_com.head<3>() += mass * robot->getGravity();
            const math::Vector6d momentum_rate =
                robot->getCentroidalMomentumMatrix() * dnu + robot->getCentroidalMomentumBiasRate();
            EXPECT_LT((wrench_about_com - momentum_rate).norm(), 1e-6 * weight) << "trial " << trial;
            // Newton alone, through the CoM's acceleration.
            const Eigen::Vector3d com_acc = robot->getCenterOfMassJacobian() * dnu + robot->getCenterOfMassBiasAcc();
            EXPECT_LT((wrench_about_com.head<3>() - mass * com_acc).norm(), 1e-6 * weight);
        }
    }
}

// The reduced problem has the full problem's minimiser, and each point
// contact costs it three variables: the 3 existence rows eliminate 3 of dnu,
// the force adds 3, the torque is substituted (tau = 0).
TEST_P(PointContacts, ReducedProblemGivesTheFullSolutionWithThreeVariablesPerContact)
{
    auto robot = test::loadRobot(kGo1Urdf, robot::BaseType::Floating);
    const int nv = robot->getGeneralizedVelocitySize();
    const double tol = GetParam() == optim::QPSolverImplType::eiquadprog ? 1e-8 : 1e-5;
    std::mt19937 rng(13);
    for (int trial = 0; trial < 10; ++trial) {
        standingState(*robot, rng, 0.5);
        auto full = go1Controller(robot, GetParam(), false);
        auto reduced = go1Controller(robot, GetParam(), true);
        ASSERT_TRUE(full.controller->update(0.0, 0.001)) << optim::toString(full.controller->getReturnCode());
        ASSERT_TRUE(reduced.controller->update(0.0, 0.001)) << optim::toString(reduced.controller->getReturnCode());
        const Eigen::VectorXd& x = full.controller->getSolution();
        EXPECT_LT((reduced.controller->getSolution() - x).norm(), tol * (1.0 + x.norm())) << "trial " << trial;
        // Of dnu, the floating base's 6 rows of the dynamics and each foot's 3
        // existence rows leave nv - 6 - 3 per foot; each foot's force adds 3.
        EXPECT_EQ(reduced.controller->getSolvedProblem().getNumberOfVariables(), (nv - 6 - 3 * 4) + 3 * 4);
    }
}

// The same four feet under strict priorities: the contacts are constraints
// of every level.
TEST_P(PointContacts, HoldInEveryResolutionStrategy)
{
    auto robot = test::loadRobot(kGo1Urdf, robot::BaseType::Floating);
    const int nv = robot->getGeneralizedVelocitySize();
    const double tol = GetParam() == optim::QPSolverImplType::eiquadprog ? 1e-7 : 1e-5;
    std::mt19937 rng(17);
    standingState(*robot, rng, 0.3);
    for (const auto strategy : {optim::ResolutionStrategy::MultiLevelWeighted, optim::ResolutionStrategy::Generalized}) {
        auto go1 = go1Controller(robot, GetParam(), true, strategy);
        go1.controller->getTask("posture")->setPriorityLevel(1);
        ASSERT_TRUE(go1.controller->update(0.0, 0.001))
        << optim::toString(go1.controller->getReturnCode()) << ": " << go1.controller->getErrorMessage();
        const Eigen::VectorXd dnu = go1.controller->getSolution().head(nv);
        Eigen::Vector3d total = robot->getTotalMass() * robot->getGravity();
        for (const auto& foot : go1.feet) {
            EXPECT_LT(foot->getWrench().tail<3>().norm(), 1e-9);
            EXPECT_LT(pointAcceleration(*robot, *foot, dnu).norm(), tol * 100.0);
            total += foot->getForce();
        }
        const Eigen::Vector3d com_acc = robot->getCenterOfMassJacobian() * dnu + robot->getCenterOfMassBiasAcc();
        EXPECT_LT((total - robot->getTotalMass() * com_acc).norm(), 1e-6 * robot->getTotalMass() * 9.81);
    }
}

// A foot leaves and comes back: its force ramps to zero and back, never
// jumping by more than 5 % of the weight in a cycle, and Newton holds throughout.
TEST_P(PointContacts, ForcesMoveContinuouslyThroughTheRamps)
{
    auto robot = test::loadRobot(kGo1Urdf, robot::BaseType::Floating);
    const int nv = robot->getGeneralizedVelocitySize();
    std::mt19937 rng(19);
    standingState(*robot, rng, 0.0);
    auto go1 = go1Controller(robot, GetParam(), true);
    const double mass = robot->getTotalMass(), weight = mass * 9.81;
    const auto& foot = go1.feet[2];
    foot->setRampDuration(0.1);
    ASSERT_TRUE(go1.controller->update(0.0, 0.001));
    const auto newton_residual = [&] {
        const Eigen::VectorXd dnu = go1.controller->getSolution().head(nv);
        Eigen::Vector3d total = mass * robot->getGravity();
        for (const auto& f : go1.feet)
            total += f->getForce();
        return (total - mass * (robot->getCenterOfMassJacobian() * dnu + robot->getCenterOfMassBiasAcc())).norm();
    };
    std::vector<Eigen::Vector3d> previous;
    for (const auto& f : go1.feet)
        previous.push_back(f->getForce());
    EXPECT_GT(foot->getForce().norm(), 0.1 * weight) << "the foot should carry its share before it leaves";
    const auto step = [&](int k) {
        ASSERT_TRUE(go1.controller->update(k * 0.001, 0.001))
            << optim::toString(go1.controller->getReturnCode()) << " at cycle " << k << ": "
            << go1.controller->getErrorMessage();
        for (std::size_t i = 0; i < go1.feet.size(); ++i) {
            EXPECT_LT((go1.feet[i]->getForce() - previous[i]).norm(), 0.05 * weight)
                << kFeet[i] << "'s force jumped at cycle " << k;
            previous[i] = go1.feet[i]->getForce();
        }
        EXPECT_LT(newton_residual(), 1e-5 * weight) << "cycle " << k;
    };
    foot->deactivate();
    for (int k = 1; k <= 110; ++k)
        step(k);
    EXPECT_EQ(foot->getState(), common::TaskState::Deactivated);
    EXPECT_LT(foot->getForce().norm(), 1e-6);
    foot->activate();
    for (int k = 111; k <= 220; ++k)
        step(k);
    EXPECT_EQ(foot->getState(), common::TaskState::Activated);
    EXPECT_GT(foot->getForce().norm(), 0.1 * weight);
}

INSTANTIATE_TEST_SUITE_P(Backends, PointContacts,
                         test::everyBackend(),
                         [](const auto& info) { return std::string(optim::toString(info.param)); });
