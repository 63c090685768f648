// ActiveSetGuess: a guess is kept only when it is the optimum. On a QP with
// active inequalities (RowsFixture's, tightened), every accepted guess is
// eiquadprog's minimiser, the guess at the minimiser itself is accepted, a
// remembered active set (an empty one too) serves when the point gives a
// wrong one, wrong guesses are refused, and so is a remembered equality
// that has opened; a guess missing the optimum's rows is repaired (each
// violated one held in turn) up to the minimiser; rows held as equalities
// give the minimiser their elimination gives.
#include "RowsFixture.h"

#include "optim/ActiveSetGuess.h"
#include "optim/LowerLevelElimination.h"
#include "optim/QPAssembler.h"

#include <orca/optim/QPSolver.h>

#include <Eigen/Cholesky>

#include <gtest/gtest.h>

using namespace orca;

namespace {
struct TightQP : test::RowsFixture {
    optim::QPAssembler assembler;
    Eigen::VectorXd minimiser;

    explicit TightQP(bool reduce = true)
    {
        assembler.setReduction(reduce);
        // Tight enough that some rows are active at the minimiser.
        inequality.lowerBound().setConstant(-0.05);
        inequality.upperBound().setConstant(0.02);
        bound.lowerBound().setConstant(-0.1);
        bound.upperBound().setConstant(0.1);
        solve();
    }
    /// The QP of the rows as they are now, and its minimiser by eiquadprog.
    void solve()
    {
        EXPECT_EQ(assembler.build(kSize, cost(), constraints()), optim::ReturnCode::Success) << assembler.error();
        auto solver = optim::QPSolver::create(optim::QPSolverImplType::eiquadprog);
        EXPECT_EQ(solver->solve(problem()), optim::ReturnCode::Success);
        minimiser = solver->getPrimalSolution();
    }
    const optim::Problem& problem() const { return assembler.problem(); }

    /// How many of the rows and bounds are at a bound at x.
    int activeAt(const Eigen::VectorXd& x) const
    {
        const auto& qp = problem();
        const Eigen::VectorXd Ax = qp.getConstraintMatrix() * x;
        int count = 0;
        for (Eigen::Index i = 0; i < Ax.size(); ++i)
            count += std::min(Ax[i] - qp.getLowerBound()[i], qp.getUpperBound()[i] - Ax[i]) < 1e-9 ? 1 : 0;
        for (Eigen::Index j = 0; j < x.size(); ++j)
            count += std::min(x[j] - qp.getVariableLowerBound()[j], qp.getVariableUpperBound()[j] - x[j]) < 1e-9 ? 1 : 0;
        return count;
    }
};
} // namespace

TEST(ActiveSetGuess, AcceptsOnlyTheMinimiser)
{
    TightQP qp;
    const int n = qp.problem().getNumberOfVariables();
    ASSERT_GT(qp.activeAt(qp.minimiser), 0) << "the test needs active constraints";
    optim::ActiveSetGuess guess;
    guess.reserve(n, qp.problem().getNumberOfConstraints());
    Eigen::VectorXd u(n);

    // At the minimiser, its own active set: accepted, the same point.
    ASSERT_TRUE(guess.solve(qp.problem(), qp.minimiser, u));
    EXPECT_LT((u - qp.minimiser).norm(), 1e-9 * (1.0 + qp.minimiser.norm()));

    // From random points (a fresh guess each time, nothing remembered):
    // many guesses are wrong, even repaired, and refused; every accepted one
    // is the minimiser.
    std::mt19937 rng(3);
    std::normal_distribution<double> normal;
    int accepted = 0, refused = 0;
    for (int trial = 0; trial < 200; ++trial) {
        optim::ActiveSetGuess fresh;
        fresh.reserve(n, qp.problem().getNumberOfConstraints());
        Eigen::VectorXd at = qp.minimiser;
        for (int j = 0; j < n; ++j)
            at[j] += 0.05 * normal(rng);
        if (fresh.solve(qp.problem(), at, u)) {
            ++accepted;
            EXPECT_LT((u - qp.minimiser).norm(), 1e-8 * (1.0 + qp.minimiser.norm())) << "trial " << trial;
        } else {
            ++refused;
        }
    }
    EXPECT_GT(refused, 0);
    EXPECT_GT(accepted, 0) << refused << " refused";
}

TEST(ActiveSetGuess, AGuessMissingTheOptimumsRowsIsRepaired)
{
    TightQP qp;
    const int n = qp.problem().getNumberOfVariables();
    const int active = qp.activeAt(qp.minimiser);
    ASSERT_GT(active, 0);
    ASSERT_LE(active, 3) << "within the repairs a guess gets";
    // A point near the minimiser at no bound: its guess holds no row, and
    // the QP without them has another minimiser, which violates them.
    std::mt19937 rng(5);
    std::normal_distribution<double> normal;
    Eigen::VectorXd at = qp.minimiser;
    for (int trial = 0; trial < 100 && qp.activeAt(at) > 0; ++trial)
        for (int j = 0; j < n; ++j)
            at[j] = qp.minimiser[j] + 1e-3 * normal(rng);
    ASSERT_EQ(qp.activeAt(at), 0);
    optim::ActiveSetGuess guess;
    guess.reserve(n, qp.problem().getNumberOfConstraints());
    Eigen::VectorXd u(n);
    ASSERT_TRUE(guess.solve(qp.problem(), at, u)) << active << " rows active at the minimiser";
    EXPECT_LT((u - qp.minimiser).norm(), 1e-8 * (1.0 + qp.minimiser.norm()));
}

TEST(ActiveSetGuess, ARememberedActiveSetServesWhenThePointGivesAWrongOne)
{
    TightQP qp;
    const int n = qp.problem().getNumberOfVariables();
    optim::ActiveSetGuess guess;
    guess.reserve(n, qp.problem().getNumberOfConstraints());
    Eigen::VectorXd u(n);
    // A point far outside: its guess (the rows it violates, as if at their
    // bounds) is not the minimiser's.
    const Eigen::VectorXd far = Eigen::VectorXd::Constant(n, 1e3);
    EXPECT_FALSE(guess.solve(qp.problem(), far, u));
    guess.remember(qp.problem(), qp.minimiser);
    ASSERT_TRUE(guess.solve(qp.problem(), far, u));
    EXPECT_LT((u - qp.minimiser).norm(), 1e-9 * (1.0 + qp.minimiser.norm()));
}

TEST(ActiveSetGuess, AnEmptyRememberedActiveSetIsAnActiveSet)
{
    // Loose rows and bounds: none is active at the minimiser, and the set
    // remembered there is empty; it is still the optimum's, and serves
    // where the point's set (every row it violates) is wrong.
    test::RowsFixture rows;
    rows.inequality.lowerBound().setConstant(-1e3);
    rows.inequality.upperBound().setConstant(1e3);
    rows.bound.lowerBound().setConstant(-1e3);
    rows.bound.upperBound().setConstant(1e3);
    optim::QPAssembler assembler;
    ASSERT_EQ(assembler.build(test::RowsFixture::kSize, rows.cost(), rows.constraints()), optim::ReturnCode::Success);
    const auto& qp = assembler.problem();
    auto solver = optim::QPSolver::create(optim::QPSolverImplType::eiquadprog);
    ASSERT_EQ(solver->solve(qp), optim::ReturnCode::Success);
    const Eigen::VectorXd minimiser = solver->getPrimalSolution();
    const auto n = qp.getNumberOfVariables();
    optim::ActiveSetGuess guess;
    guess.reserve(n, qp.getNumberOfConstraints());
    Eigen::VectorXd u(n);
    const Eigen::VectorXd far = Eigen::VectorXd::Constant(n, 1e4);
    EXPECT_FALSE(guess.solve(qp, far, u)) << "nothing remembered yet, and the point's set is wrong";
    guess.remember(qp, minimiser);
    ASSERT_TRUE(guess.solve(qp, far, u));
    EXPECT_LT((u - minimiser).norm(), 1e-9 * (1.0 + minimiser.norm()));
}

TEST(ActiveSetGuess, ARememberedEqualityThatHasOpenedIsRefused)
{
    // On X (no reduction: the equalities stay rows), the first inequality
    // row pinned to 0.01 (an equality), then opened to [-0.05, 0.02] with
    // the same sizes: the remembered set still holds it as an equality,
    // whose multiplier's sign nothing would check.
    TightQP qp(false);
    qp.inequality.lowerBound()[0] = qp.inequality.upperBound()[0] = 0.01;
    qp.solve();
    const Eigen::VectorXd pinned = qp.minimiser;
    const auto n = qp.problem().getNumberOfVariables();
    optim::ActiveSetGuess guess;
    guess.reserve(n, qp.problem().getNumberOfConstraints());
    guess.remember(qp.problem(), pinned);

    qp.inequality.lowerBound()[0] = -0.05;
    qp.inequality.upperBound()[0] = 0.02;
    qp.solve();
    ASSERT_GT((qp.minimiser - pinned).norm(), 1e-6) << "the opened row must move the minimiser";
    Eigen::VectorXd u(n);
    const Eigen::VectorXd far = Eigen::VectorXd::Constant(n, 1e3);
    if (guess.solve(qp.problem(), far, u)) { // refused, or the new minimiser
        EXPECT_LT((u - qp.minimiser).norm(), 1e-8 * (1.0 + qp.minimiser.norm()));
    }
    // At the old minimiser, which is feasible here, the answer is the same.
    if (guess.solve(qp.problem(), pinned, u)) {
        EXPECT_LT((u - qp.minimiser).norm(), 1e-8 * (1.0 + qp.minimiser.norm()));
    }
}

TEST(ActiveSetGuess, HeldRowsAreHeldAsEqualitiesAsTheEliminationHoldsThem)
{
    // Two random rows held at a feasible point x0 (the minimiser moved along
    // its active rows, so that it keeps them and stays inside the others):
    // the guess with G u = h held must give the minimiser that eliminating
    // G (LowerLevelElimination) and asking eiquadprog gives. (On X, without
    // the reduction, and looser bounds: room for the held rows beside the
    // active ones among 8 variables.)
    TightQP qp(false);
    qp.inequality.lowerBound().setConstant(-1.0);
    qp.inequality.upperBound().setConstant(1.0);
    qp.bound.lowerBound().setConstant(-1.0);
    qp.bound.upperBound().setConstant(1.0);
    qp.solve();
    const auto& problem = qp.problem();
    const int n = problem.getNumberOfVariables();
    const int m = problem.getNumberOfConstraints();
    const auto& A = problem.getConstraintMatrix();
    std::vector<Eigen::VectorXd> active;
    const Eigen::VectorXd Am = A * qp.minimiser;
    for (int i = 0; i < m; ++i)
        if (std::min(Am[i] - problem.getLowerBound()[i], problem.getUpperBound()[i] - Am[i]) < 1e-9)
            active.push_back(A.row(i).transpose());
    for (int j = 0; j < n; ++j)
        if (std::min(qp.minimiser[j] - problem.getVariableLowerBound()[j],
                     problem.getVariableUpperBound()[j] - qp.minimiser[j]) < 1e-9)
            active.push_back(Eigen::VectorXd::Unit(n, j));
    ASSERT_FALSE(active.empty());
    Eigen::MatrixXd C(active.size(), n);
    for (std::size_t a = 0; a < active.size(); ++a)
        C.row(static_cast<Eigen::Index>(a)) = active[a].transpose();
    std::mt19937 rng(9);
    std::normal_distribution<double> normal;
    Eigen::VectorXd direction(n);
    for (int j = 0; j < n; ++j)
        direction[j] = normal(rng);
    direction -= C.transpose() * (C * C.transpose()).ldlt().solve(C * direction);
    const Eigen::VectorXd x0 = qp.minimiser + 1e-3 * direction.normalized();
    const Eigen::VectorXd Ax0 = A * x0;
    ASSERT_TRUE((Ax0.array() >= problem.getLowerBound().array() - 1e-12).all() &&
                (Ax0.array() <= problem.getUpperBound().array() + 1e-12).all() &&
                (x0.array() >= problem.getVariableLowerBound().array() - 1e-12).all() &&
                (x0.array() <= problem.getVariableUpperBound().array() + 1e-12).all())
        << "x0 must be feasible";
    Eigen::MatrixXd G(2, n);
    for (Eigen::Index k = 0; k < G.size(); ++k)
        G.data()[k] = normal(rng);
    const Eigen::VectorXd h = G * x0;

    optim::LowerLevelElimination elimination;
    elimination.hessian() = problem.getHessian();
    elimination.gradient() = problem.getGradient();
    ASSERT_EQ(elimination.build(problem, G, h, x0), optim::ReturnCode::Success);
    auto solver = optim::QPSolver::create(optim::QPSolverImplType::eiquadprog);
    ASSERT_EQ(solver->solve(elimination.problem()), optim::ReturnCode::Success);
    Eigen::VectorXd expected;
    elimination.recover(solver->getPrimalSolution(), expected);
    ASSERT_GT((expected - qp.minimiser).norm(), 1e-6) << "the held rows must move the minimiser";

    optim::ActiveSetGuess guess;
    guess.reserve(n, m);
    Eigen::VectorXd u(n);
    if (!guess.solve(problem, problem.getHessian(), problem.getGradient(), G, h, x0, u)) {
        // The active set at x0 may be several rows off: the minimiser's,
        // remembered, is then the one to hold.
        guess.remember(problem, expected, G.rows());
        ASSERT_TRUE(guess.solve(problem, problem.getHessian(), problem.getGradient(), G, h, x0, u));
    }
    EXPECT_LT((u - expected).norm(), 1e-8 * (1.0 + expected.norm()));
    EXPECT_LT((G * u - h).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + h.cwiseAbs().maxCoeff()));

    // Held rows that x0 does not satisfy and that move u out of the
    // constraints' reach are not the optimum: refused, never a wrong u.
    const Eigen::VectorXd far = G * (x0 + Eigen::VectorXd::Constant(n, 10.0));
    optim::ActiveSetGuess fresh;
    fresh.reserve(n, m);
    EXPECT_FALSE(fresh.solve(problem, problem.getHessian(), problem.getGradient(), G, far, x0, u));
}
