// Soft constraints: a slack variable per inequality row (an equality row goes
// to the cost), weighed like a task. A problem infeasible with the
// constraint hard is solved with it soft, the slack's price is its weight
// (closed form below), and the reduced problem keeps giving the full one's
// solution.
#include "FixedFunctions.h"
#include "TalosBalanceController.h"
#include "Backends.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <gtest/gtest.h>

#include <limits>
#include <tuple>

using namespace orca;

namespace {

constexpr double kDt = 0.001;

using Case = std::tuple<optim::QPSolverImplType, bool>; // backend, reduced problem

std::string caseName(const ::testing::TestParamInfo<Case>& info)
{
    return std::string(optim::toString(std::get<0>(info.param))) + (std::get<1>(info.param) ? "Reduced" : "Full");
}

class SoftConstraints : public ::testing::TestWithParam<Case> {};

INSTANTIATE_TEST_SUITE_P(Backends, SoftConstraints,
                         ::testing::Combine(test::everyBackend(),
                                            ::testing::Bool()),
                         caseName);

/// The Panda at rest with a posture task of weight 1 that wants no
/// acceleration (it stands at its desired posture), and an acceleration limit.
struct PandaAtRest {
    std::shared_ptr<robot::RobotModel> robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    optim::Controller controller;
    std::shared_ptr<constraint::JointAccelerationLimitConstraint> limits;
    Eigen::VectorXd q0 = Eigen::VectorXd::Constant(n, 0.1);

    /// regularisation: the weight of the controller's global regularisation.
    explicit PandaAtRest(const Case& c, double regularisation)
        : controller("c", robot, optim::ResolutionStrategy::OneLevelWeighted, std::get<0>(c))
    {
        controller.setProblemReduction(std::get<1>(c));
        controller.setGlobalRegularisationWeight(regularisation);
        robot->setRobotState(q0, Eigen::VectorXd::Zero(n));
        auto posture = controller.addTask<task::JointAccelerationTask>("posture");
        posture->pid()->setProportionalGain(100.0);
        posture->pid()->setDerivativeGain(20.0);
        posture->setDesired(q0, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
        limits = controller.addConstraint<constraint::JointAccelerationLimitConstraint>("acceleration");
        controller.activateTasksAndConstraints();
    }
    Eigen::VectorXd acceleration() const { return controller.getJointAccelerationCommand(); }
    Eigen::VectorXd torque() const
    {
        const auto t = controller.getControlVariableMapping().getSegment(optim::ControlVariable::JointTorque);
        return controller.getSolution().segment(t.start, t.size);
    }
};

/// ProxQP, an augmented Lagrangian method, proves infeasibility by a
/// certificate its iterations may not reach within the iteration budget.
bool isInfeasibility(optim::ReturnCode code, optim::QPSolverImplType backend)
{
    return code == optim::ReturnCode::PrimalInfeasible ||
           (backend == optim::QPSolverImplType::proxqp && code == optim::ReturnCode::MaxIterationsReached);
}

} // namespace

TEST_P(SoftConstraints, TheSlackIsPricedAtTheConstraintsWeight)
{
    // Per joint: min 1/2 a^2 + 1/2 w (a - 1)^2 for a below a lower limit of
    // 1 (an inequality: one slack), or with a required a = 1 (an equality:
    // a cost), both give a = w / (1 + w) and a violation of -1 / (1 + w).
    for (const bool equality : {false, true}) {
        for (const double w : {1.0, 3.0}) {
            PandaAtRest p(GetParam(), 1e-12); // next to nothing, for the closed form
            const double upper = equality ? 1.0 : 2.0;
            p.limits->setLimits(Eigen::VectorXd::Ones(p.n), Eigen::VectorXd::Constant(p.n, upper));
            p.limits->makeSoft(w);
            ASSERT_TRUE(p.controller.update(0.0, kDt)) << optim::toString(p.controller.getReturnCode());
            const auto& solved = p.controller.getSolvedProblem();
            EXPECT_EQ(solved.getNumberOfSlackVariables(), equality ? 0 : p.n);
            const double expected = w / (1.0 + w);
            EXPECT_LT((p.acceleration().array() - expected).abs().maxCoeff(), 1e-6)
                << "equality " << equality << ", w " << w << ": " << p.acceleration().transpose();
            EXPECT_LT((p.limits->getViolation().array() + 1.0 / (1.0 + w)).abs().maxCoeff(), 1e-6);
            // The torques still follow the dynamics exactly: M a + C + G.
            const Eigen::VectorXd tau =
                p.robot->getMassMatrix() * p.acceleration() + p.robot->getGeneralizedBiasForces();
            EXPECT_LT((p.torque() - tau).norm(), 1e-8 * (1.0 + tau.norm()));
        }
    }
}

TEST_P(SoftConstraints, ASoftConstraintKeepsFeasibleWhatIsInfeasibleWhenHard)
{
    // Torques too weak to hold the arm against gravity, accelerations
    // limited too much to let it fall.
    PandaAtRest p(GetParam(), 1e-8);
    const Eigen::VectorXd weak = Eigen::VectorXd::Constant(p.n, 1e-3);
    p.controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque")->setLimits(-weak, weak);
    p.controller.getConstraint("torque")->activate();
    const double a_max = 1e-2;
    p.limits->setLimits(Eigen::VectorXd::Constant(p.n, -a_max), Eigen::VectorXd::Constant(p.n, a_max));
    EXPECT_FALSE(p.controller.update(0.0, kDt));
    EXPECT_TRUE(isInfeasibility(p.controller.getReturnCode(), std::get<0>(GetParam())))
        << optim::toString(p.controller.getReturnCode());
    EXPECT_TRUE(p.controller.getJointTorqueCommand().allFinite());
    EXPECT_TRUE((p.controller.getJointTorqueCommand().cwiseAbs().array() <= p.robot->getJointTorqueMax().array()).all());

    // Soft acceleration limits: the arm falls, as slowly as the hard torque
    // limits allow.
    p.limits->makeSoft(1e4);
    ASSERT_TRUE(p.controller.update(kDt, kDt)) << optim::toString(p.controller.getReturnCode());
    EXPECT_EQ(p.controller.getCommandSource(), optim::CommandSource::Solution);
    const Eigen::VectorXd tau = p.torque(), a = p.acceleration();
    EXPECT_TRUE((tau.cwiseAbs().array() <= 1e-3 + 1e-7).all()) << tau.transpose();
    const Eigen::VectorXd dynamics = p.robot->getMassMatrix() * a + p.robot->getGeneralizedBiasForces();
    EXPECT_LT((tau - dynamics).norm(), 1e-6 * (1.0 + dynamics.norm()));
    // The reported violation is the acceleration outside [-a_max, a_max].
    Eigen::VectorXd outside(p.n);
    for (int i = 0; i < p.n; ++i)
        outside[i] = a[i] > a_max ? a[i] - a_max : a[i] < -a_max ? a[i] + a_max : 0.0;
    EXPECT_LT((p.limits->getViolation() - outside).norm(), 1e-9 * (1.0 + outside.norm()));
    EXPECT_GT(outside.cwiseAbs().maxCoeff(), 1.0); // gravity wins by far

    // Hard again: infeasible again.
    p.limits->makeHard();
    EXPECT_FALSE(p.controller.update(2 * kDt, kDt));
    EXPECT_TRUE(isInfeasibility(p.controller.getReturnCode(), std::get<0>(GetParam())))
        << optim::toString(p.controller.getReturnCode());
}

TEST_P(SoftConstraints, ContradictoryEqualitiesOnTheHandHoldOnceOneIsSoft)
{
    // Two equality constraints J ddq = a (the hand's acceleration at rest,
    // where its bias acceleration is zero) asking for different accelerations.
    PandaAtRest p(GetParam(), 1e-8);
    const Eigen::MatrixXd J = p.robot->getFrameFreeFloatingJacobian("panda_hand");
    ASSERT_LT(p.robot->getFrameBiasAcc("panda_hand").norm(), 1e-12);
    const math::Vector6d a1 = (math::Vector6d() << 0.5, 0.0, -0.2, 0.0, 0.3, 0.0).finished();
    const math::Vector6d a2 = (math::Vector6d() << -0.5, 0.4, 0.0, 0.1, 0.0, 0.0).finished();
    auto first = std::make_shared<test::FixedLinearConstraint>("first", optim::ControlVariable::JointAcceleration, J,
                                                               a1, a1);
    auto second = std::make_shared<test::FixedLinearConstraint>("second", optim::ControlVariable::JointAcceleration,
                                                                J, a2, a2);
    p.controller.addConstraint(first);
    p.controller.addConstraint(second);
    first->activate();
    second->activate();
    EXPECT_FALSE(p.controller.update(0.0, kDt));
    EXPECT_TRUE(isInfeasibility(p.controller.getReturnCode(), std::get<0>(GetParam())))
        << optim::toString(p.controller.getReturnCode());
    EXPECT_TRUE(p.controller.getJointTorqueCommand().allFinite());
    EXPECT_TRUE((p.controller.getJointTorqueCommand().cwiseAbs().array() <= p.robot->getJointTorqueMax().array()).all());

    // The second soft: the first holds, the second is off by a1 - a2.
    second->makeSoft(1e3);
    ASSERT_TRUE(p.controller.update(kDt, kDt)) << optim::toString(p.controller.getReturnCode());
    EXPECT_LT((J * p.acceleration() - a1).norm(), 1e-6);
    EXPECT_LT((second->getViolation() - (a1 - a2)).norm(), 1e-6);
}

TEST(SoftConstraintsOnTalos, TheReducedProblemGivesTheFullSolution)
{
    // Soft limits on X's columns of every kind (position limits on joint
    // accelerations, torque limits on the determined torques) and a soft
    // contact (its equalities leave the elimination for the cost), on a
    // moving state.
    std::mt19937 rng(3);
    for (const bool soft_contact : {false, true}) {
        auto robot = test::loadRobot(test::kTalosUrdf, robot::BaseType::Floating);
        test::setRandomState(*robot, rng);
        auto full = test::talosBalanceController(robot, optim::QPSolverImplType::eiquadprog, false);
        auto reduced = test::talosBalanceController(robot, optim::QPSolverImplType::eiquadprog, true);
        for (auto* c : {full.get(), reduced.get()}) {
            c->getConstraint("position_limits")->makeSoft(1e3);
            c->getConstraint("torque_limits")->makeSoft(1e5);
            if (soft_contact)
                c->getConstraint("left_sole_link")->makeSoft(1e4);
        }
        const int n = robot->getNrOfDegreesOfFreedom();
        const Eigen::VectorXd q0 = robot->getJointPos();
        for (int k = 0; k < 5; ++k) {
            Eigen::Matrix4d base = Eigen::Matrix4d::Identity();
            base(2, 3) = 1.0 + 0.01 * k;
            robot->setRobotState(base, q0 + 0.02 * k * Eigen::VectorXd::Ones(n), math::Vector6d::Zero(),
                                 0.3 * Eigen::VectorXd::Ones(n), Eigen::Vector3d(0, 0, -9.81));
            ASSERT_TRUE(full->update(k * kDt, kDt)) << optim::toString(full->getReturnCode());
            ASSERT_TRUE(reduced->update(k * kDt, kDt)) << optim::toString(reduced->getReturnCode());
            const Eigen::VectorXd& x = full->getSolution();
            EXPECT_LT((reduced->getSolution() - x).norm(), 1e-8 * (1.0 + x.norm()))
                << "soft contact " << soft_contact << ", cycle " << k;
            EXPECT_LT(reduced->getSolvedProblem().getNumberOfVariables(), full->getSolvedProblem().getNumberOfVariables());
            EXPECT_EQ(reduced->getSolvedProblem().getNumberOfSlackVariables(),
                      full->getSolvedProblem().getNumberOfSlackVariables());
            const auto& contact = *reduced->getConstraint("left_sole_link");
            EXPECT_EQ(contact.getViolation().size(), soft_contact ? contact.getConstraintFunction().rows() : 0);
        }
    }
}

TEST(SoftConstraintsSettings, BadWeightsAndTheEquationOfMotionAreRefused)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    optim::Controller controller("c", robot);
    auto limits = controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
    for (const double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
        try {
            limits->makeSoft(bad);
            ADD_FAILURE() << "weight " << bad << " accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("'torque'"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("soft weight"), std::string::npos) << e.what();
        }
    }
    EXPECT_FALSE(limits->isSoft());
    limits->makeSoft(10.0);
    EXPECT_TRUE(limits->isSoft());
    EXPECT_EQ(limits->getSoftWeight(), 10.0);
    limits->makeHard();
    EXPECT_FALSE(limits->isSoft());
    EXPECT_EQ(limits->getSoftWeight(), 0.0);
    try {
        controller.getConstraint("DynamicsEquation")->makeSoft(1.0);
        ADD_FAILURE() << "a soft equation of motion was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("cannot be made soft"), std::string::npos) << e.what();
    }
}
