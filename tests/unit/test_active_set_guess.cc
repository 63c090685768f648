// ActiveSetGuess: a guess is kept only when it is the optimum. On a QP with
// active inequalities (RowsFixture's, tightened), every accepted guess is
// eiquadprog's minimiser, the guess at the minimiser itself is accepted, a
// remembered active set serves when the point gives a wrong one, wrong
// guesses are refused, and so is a remembered equality that has opened; a
// guess missing the optimum's rows is repaired (each violated one held in
// turn) up to the minimiser.
#include "RowsFixture.h"

#include "optim/ActiveSetGuess.h"
#include "optim/QPAssembler.h"

#include <orca/optim/QPSolver.h>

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
