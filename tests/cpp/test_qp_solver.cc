// QP solutions against the closed form (no active inequality) and against
// the KKT conditions (active torque limits), for every backend.
#include "FixedFunctions.h"
#include "Backends.h"
#include "TestRobots.h"

#include <orca/orca.h>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <tuple>

using namespace orca;
using optim::ControlVariable;

namespace {

/// Solves min 1/2 x'Hx + g'x s.t. A x = b by its KKT system.
Eigen::VectorXd equalityConstrainedMinimiser(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                                             const Eigen::MatrixXd& A, const Eigen::VectorXd& b)
{
    const auto n = H.rows(), m = A.rows();
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
    K.topLeftCorner(n, n) = H;
    K.topRightCorner(n, m) = A.transpose();
    K.bottomLeftCorner(m, n) = A;
    Eigen::VectorXd rhs(n + m);
    rhs << -g, b;
    return K.fullPivLu().solve(rhs).head(n);
}

/// The fixed tasks and constraints of a test on the robot and layout,
/// activated and updated once.
void activateAndUpdate(std::initializer_list<common::TaskBase*> objects, const std::shared_ptr<robot::RobotModel>& robot,
                       const std::shared_ptr<optim::ControlVariableMapping>& layout)
{
    for (common::TaskBase* o : objects) {
        o->setRobotModel(robot);
        o->setControlVariableMapping(layout);
        o->activate();
        o->update(0.0, 0.001);
    }
}

/// Every test runs on each backend.
class QPSolver : public ::testing::TestWithParam<optim::QPSolverImplType> {};

std::string backendName(const ::testing::TestParamInfo<optim::QPSolverImplType>& info)
{
    return optim::toString(info.param);
}

} // namespace

namespace orca::optim {
// GoogleTest prints a parameter through PrintTo, found next to the type.
inline void PrintTo(QPSolverImplType type, std::ostream* os)
{
    *os << toString(type);
}
} // namespace orca::optim

INSTANTIATE_TEST_SUITE_P(Backends, QPSolver,
                         test::everyBackend(),
                         backendName);

TEST_P(QPSolver, MatchesTheClosedFormWithoutActiveInequalities)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    auto layout = std::make_shared<optim::ControlVariableMapping>(robot->getNrOfDegreesOfFreedom(), false);
    const int N = layout->getTotalSize();
    std::mt19937 rng(21);
    auto solver = optim::QPSolver::create(GetParam());

    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::MatrixXd E = test::randomVector((N + 4) * N, rng).reshaped(N + 4, N);
        const Eigen::VectorXd f = test::randomVector(N + 4, rng);
        const Eigen::MatrixXd A = test::randomVector(5 * N, rng).reshaped(5, N);
        const Eigen::VectorXd b = test::randomVector(5, rng);
        const Eigen::MatrixXd Cin = test::randomVector(3 * N, rng).reshaped(3, N);
        const Eigen::VectorXd wide = Eigen::VectorXd::Constant(3, 1e6);
        test::FixedQuadraticTask task("task", ControlVariable::X, E, f);
        test::FixedLinearConstraint equality("eq", ControlVariable::X, A, b, b);
        test::FixedLinearConstraint inactive("in", ControlVariable::X, Cin, -wide, wide);
        activateAndUpdate({&task, &equality, &inactive}, robot, layout);
        optim::Problem problem;
        problem.build(N, {&task}, {&equality, &inactive});
        ASSERT_EQ(solver->solve(problem), optim::ReturnCode::Success);
        const Eigen::VectorXd expected = equalityConstrainedMinimiser(E.transpose() * E, E.transpose() * f, A, b);
        EXPECT_LT((solver->getPrimalSolution() - expected).norm(), 1e-6 * (1.0 + expected.norm())) << "trial " << trial;
    }
}

TEST_P(QPSolver, SatisfiesKktConditionsWithActiveTorqueLimits)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    const int n = robot->getNrOfDegreesOfFreedom();
    std::mt19937 rng(4);
    int active_total = 0;
    for (int trial = 0; trial < 5; ++trial) {
        test::setRandomState(*robot, rng);
        optim::Controller controller("controller", robot, optim::ResolutionStrategy::OneLevelWeighted, GetParam());
        auto servo = std::make_shared<common::CartesianAccelerationPID>("servo");
        servo->setControlFrame("panda_hand");
        servo->pid()->setProportionalGain(2000.0);
        servo->setDesiredPose(test::randomPose(rng));
        auto task = controller.addTask<task::CartesianTask>("hand");
        task->setServoController(servo);
        auto limits = controller.addConstraint<constraint::JointTorqueLimitConstraint>("torque");
        limits->setLimits(Eigen::VectorXd::Constant(n, -10.0), Eigen::VectorXd::Constant(n, 10.0));
        controller.activateTasksAndConstraints();
        ASSERT_TRUE(controller.update(0.0, 0.001)) << optim::toString(controller.getReturnCode());

        const auto& p = controller.getProblem();
        const Eigen::VectorXd& x = controller.getSolution();
        const Eigen::MatrixXd& A = p.getConstraintMatrix(); // the dynamics: all equalities here
        ASSERT_TRUE(p.getLowerBound() == p.getUpperBound());
        const double tol = 1e-6;
        EXPECT_LT((A * x - p.getLowerBound()).cwiseAbs().maxCoeff(), 1e-6);
        EXPECT_TRUE((x.array() >= p.getVariableLowerBound().array() - tol).all());
        EXPECT_TRUE((x.array() <= p.getVariableUpperBound().array() + tol).all());

        // Active bounds join the equalities; the minimiser of that equality
        // problem must be x, and the multipliers must have the right signs.
        std::vector<int> lower, upper;
        for (int i = 0; i < x.size(); ++i) {
            if (x[i] - p.getVariableLowerBound()[i] < 1e-5) lower.push_back(i);
            if (p.getVariableUpperBound()[i] - x[i] < 1e-5) upper.push_back(i);
        }
        const int n_active = static_cast<int>(lower.size() + upper.size());
        active_total += n_active;
        Eigen::MatrixXd Aa(A.rows() + n_active, x.size());
        Eigen::VectorXd ba(A.rows() + n_active);
        Aa.topRows(A.rows()) = A;
        ba.head(A.rows()) = p.getLowerBound();
        int r = static_cast<int>(A.rows());
        for (int i : lower) { Aa.row(r) = Eigen::RowVectorXd::Unit(x.size(), i); ba[r++] = p.getVariableLowerBound()[i]; }
        for (int i : upper) { Aa.row(r) = Eigen::RowVectorXd::Unit(x.size(), i); ba[r++] = p.getVariableUpperBound()[i]; }
        const Eigen::VectorXd x_kkt = equalityConstrainedMinimiser(p.getHessian(), p.getGradient(), Aa, ba);
        EXPECT_LT((x - x_kkt).norm(), 1e-5 * (1.0 + x.norm())) << "trial " << trial;

        // H x + g + A' lambda + mu = 0 with mu >= 0 on upper, <= 0 on lower bounds.
        const Eigen::VectorXd multipliers =
            Aa.transpose().colPivHouseholderQr().solve(-(p.getHessian() * x + p.getGradient()));
        const Eigen::VectorXd stationarity = p.getHessian() * x + p.getGradient() + Aa.transpose() * multipliers;
        EXPECT_LT(stationarity.norm(), 1e-5 * (1.0 + p.getGradient().norm()));
        const double mu_tol = 1e-6 * (1.0 + multipliers.cwiseAbs().maxCoeff());
        for (std::size_t k = 0; k < lower.size(); ++k)
            EXPECT_LE(multipliers[A.rows() + k], mu_tol);
        for (std::size_t k = 0; k < upper.size(); ++k)
            EXPECT_GE(multipliers[A.rows() + lower.size() + k], -mu_tol);
    }
    EXPECT_GT(active_total, 0) << "the torque limits never bound: the test checked nothing";
}

TEST_P(QPSolver, WarmStartKeepsTheSameSolution)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    std::mt19937 rng(8);
    test::setRandomState(*robot, rng);
    optim::Controller controller("controller", robot, optim::ResolutionStrategy::OneLevelWeighted, GetParam());
    auto posture = controller.addTask<task::JointAccelerationTask>("posture");
    posture->pid()->setProportionalGain(10.0);
    controller.activateTasksAndConstraints();
    ASSERT_TRUE(controller.update(0.0, 0.001));
    const Eigen::VectorXd first = controller.getSolution();
    const int cold_iterations = controller.getSolver().getIterations();
    ASSERT_TRUE(controller.update(0.001, 0.001));
    EXPECT_LT((controller.getSolution() - first).norm(), 1e-6 * first.norm());
    // The same problem again: a warm start must need fewer iterations
    // (DAQP counts one when the unconstrained minimiser is the solution,
    // warm or cold). eiquadprog tries the last active set before its own
    // cold solve, which holds here: no working-set change.
    if (GetParam() == optim::QPSolverImplType::eiquadprog)
        EXPECT_EQ(controller.getSolver().getIterations(), 0);
    else if (GetParam() == optim::QPSolverImplType::daqp && cold_iterations == 1)
        EXPECT_EQ(controller.getSolver().getIterations(), 1);
    else
        EXPECT_LT(controller.getSolver().getIterations(), cold_iterations);
}

TEST_P(QPSolver, ReportsContradictoryEqualitiesWithoutThrowing)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    auto layout = std::make_shared<optim::ControlVariableMapping>(robot->getNrOfDegreesOfFreedom(), false);
    const int N = layout->getTotalSize();
    std::mt19937 rng(13);
    auto solver = optim::QPSolver::create(GetParam());

    const Eigen::MatrixXd E = test::randomVector((N + 4) * N, rng).reshaped(N + 4, N);
    const Eigen::VectorXd f = test::randomVector(N + 4, rng);
    const Eigen::RowVectorXd a = test::randomVector(N, rng).transpose();
    Eigen::MatrixXd twice(2, N);
    twice << a, a;
    const Eigen::Vector2d contradictory(0.0, 1.0);
    // The same number of rows, consistent: the solver must recover from the
    // failure on a problem of the same size (qpOASES would otherwise hotstart
    // from a failed solve).
    const Eigen::MatrixXd C = test::randomVector(2 * N, rng).reshaped(2, N);
    const Eigen::Vector2d d = test::randomVector(2, rng);
    test::FixedQuadraticTask task("task", ControlVariable::X, E, f);
    test::FixedLinearConstraint infeasible("infeasible", ControlVariable::X, twice, contradictory, contradictory);
    test::FixedLinearConstraint feasible("feasible", ControlVariable::X, C, d, d);
    activateAndUpdate({&task, &infeasible, &feasible}, robot, layout);

    optim::Problem problem;
    problem.build(N, {&task}, {&infeasible});
    optim::ReturnCode code = optim::ReturnCode::Success;
    EXPECT_NO_THROW(code = solver->solve(problem));
    EXPECT_NE(code, optim::ReturnCode::Success) << optim::toString(code);

    problem.build(N, {&task}, {&feasible});
    ASSERT_EQ(solver->solve(problem), optim::ReturnCode::Success);
    const Eigen::VectorXd expected = equalityConstrainedMinimiser(E.transpose() * E, E.transpose() * f, C, d);
    EXPECT_LT((solver->getPrimalSolution() - expected).norm(), 1e-6 * (1.0 + expected.norm()));
}

TEST_P(QPSolver, ABoundTurningInfiniteBetweenSolvesGivesTheFreshSolution)
{
    // A contact's ramp ending turns its normal force bound infinite: the
    // solver that saw the finite bound must solve the new problem as a fresh
    // one does (eiquadprog keeps its rows, padded, to avoid reallocating).
    auto robot = test::loadRobot(test::kPandaUrdf);
    std::mt19937 rng(9);
    test::setRandomState(*robot, rng);
    const int n = robot->getNrOfDegreesOfFreedom();
    const auto build = [&](double acceleration_bound) {
        auto controller = std::make_unique<optim::Controller>(
            "controller", robot, optim::ResolutionStrategy::OneLevelWeighted, GetParam());
        auto posture = controller->addTask<task::JointAccelerationTask>("posture");
        posture->pid()->setProportionalGain(100.0);
        posture->setDesired(robot->getJointPosMax(), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
        auto limits = controller->addConstraint<constraint::JointAccelerationLimitConstraint>("limits");
        limits->setLimits(Eigen::VectorXd::Constant(n, -acceleration_bound), Eigen::VectorXd::Constant(n, acceleration_bound));
        controller->addConstraint<constraint::JointTorqueLimitConstraint>("torques");
        controller->activateTasksAndConstraints();
        return std::make_tuple(std::move(controller), limits);
    };
    auto [reused, limits] = build(1.0);
    ASSERT_TRUE(reused->update(0.0, 0.001));
    EXPECT_LT(reused->getJointAccelerationCommand().cwiseAbs().maxCoeff(), 1.0 + 1e-6); // the bound was active
    const double inf = std::numeric_limits<double>::infinity();
    limits->setLimits(Eigen::VectorXd::Constant(n, -inf), Eigen::VectorXd::Constant(n, inf));
    ASSERT_TRUE(reused->update(0.001, 0.001));
    auto [fresh, unused] = build(inf);
    ASSERT_TRUE(fresh->update(0.001, 0.001));
    EXPECT_LT((reused->getSolution() - fresh->getSolution()).norm(), 1e-6 * (1.0 + fresh->getSolution().norm()));
    EXPECT_GT(reused->getJointAccelerationCommand().cwiseAbs().maxCoeff(), 2.0);
}

// A Hessian that is singular (a task on all of X whose matrix repeats a
// column, nothing else): eiquadprog's factorisation of it, unchecked, meets a
// zero pivot to round-off. Whatever a backend reports, a success must be a
// minimiser: H x + g = 0.
TEST_P(QPSolver, ASingularHessianGivesAMinimiserOrAFailureNeverAWrongOptimum)
{
    auto robot = test::loadRobot(test::kPandaUrdf);
    auto layout = std::make_shared<optim::ControlVariableMapping>(robot->getNrOfDegreesOfFreedom(), false);
    const int N = layout->getTotalSize();
    std::mt19937 rng(31);
    auto solver = optim::QPSolver::create(GetParam());
    int successes = 0;
    for (int trial = 0; trial < 10; ++trial) {
        Eigen::MatrixXd E = test::randomVector((N + 4) * N, rng).reshaped(N + 4, N);
        E.col(trial + 1) = E.col(trial);
        const Eigen::VectorXd f = test::randomVector(N + 4, rng);
        test::FixedQuadraticTask task("task", ControlVariable::X, E, f);
        activateAndUpdate({&task}, robot, layout);
        optim::Problem problem;
        problem.build(N, {&task}, {});
        optim::ReturnCode code = optim::ReturnCode::Success;
        ASSERT_NO_THROW(code = solver->solve(problem));
        if (code != optim::ReturnCode::Success)
            continue;
        ++successes;
        const Eigen::VectorXd& x = solver->getPrimalSolution();
        ASSERT_TRUE(x.allFinite());
        const Eigen::VectorXd gradient = problem.getHessian() * x + problem.getGradient();
        EXPECT_LT(gradient.norm(), 1e-6 * (1.0 + problem.getGradient().norm() + problem.getHessian().norm() * x.norm()))
            << "trial " << trial << ": reported optimal, not a minimiser";
    }
    // ProxQP's proximal steps handle a singular Hessian.
    if (GetParam() == optim::QPSolverImplType::proxqp) {
        EXPECT_EQ(successes, 10);
    }
}
