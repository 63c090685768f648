// QPAssembler: the reduced QP (determined columns substituted, equalities
// eliminated) has the minimiser of the QP on X, and rows that do not
// determine what they declare are refused by name.
#include "RowsFixture.h"

#include "optim/QPAssembler.h"

#include <orca/optim/QPSolver.h>

#include <gtest/gtest.h>

using namespace orca;

namespace {
Eigen::VectorXd solve(optim::QPAssembler& assembler, const test::RowsFixture& rows)
{
    EXPECT_EQ(assembler.build(test::RowsFixture::kSize, rows.cost(), rows.constraints()), optim::ReturnCode::Success)
        << assembler.error();
    auto solver = optim::QPSolver::create(optim::QPSolverImplType::eiquadprog);
    EXPECT_EQ(solver->solve(assembler.problem()), optim::ReturnCode::Success);
    Eigen::VectorXd x;
    assembler.recover(solver->getPrimalSolution(), x);
    return x;
}
} // namespace

TEST(QPAssembler, TheReducedQPHasTheMinimiserOfTheQPOnX)
{
    test::RowsFixture rows;
    optim::QPAssembler reduced, full;
    full.setReduction(false);
    const Eigen::VectorXd x = solve(full, rows);
    const Eigen::VectorXd xr = solve(reduced, rows);
    EXPECT_LT((xr - x).norm(), 1e-8 * (1.0 + x.norm()));
    // 8 columns, 2 determined, 2 independent equalities: 4 variables left,
    // and every row an inequality (the bounds on the determined columns too).
    EXPECT_EQ(reduced.problem().getNumberOfVariables(), 4);
    EXPECT_EQ(full.problem().getNumberOfVariables(), 8);
    const auto& qp = reduced.problem();
    EXPECT_TRUE((qp.getLowerBound().array() != qp.getUpperBound().array()).all());
    EXPECT_EQ(qp.getNumberOfConstraints(), 3 + 2);
    // The determining rows and the equalities hold at the recovered X.
    EXPECT_LT((rows.determining.C() * xr - rows.determining.lowerBound()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((rows.equality.C() * xr - rows.equality.lowerBound()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(QPAssembler, RowsThatDoNotDetermineTheirColumnsAreRefusedByName)
{
    {
        test::RowsFixture rows;
        rows.determining.C()(0, 4) = 2.0; // not the identity
        optim::QPAssembler assembler;
        EXPECT_EQ(assembler.build(test::RowsFixture::kSize, rows.cost(), rows.constraints()),
                  optim::ReturnCode::InvalidInput);
        EXPECT_NE(assembler.error().find("'determining'"), std::string::npos) << assembler.error();
    }
    {
        test::RowsFixture rows;
        rows.determining.C()(1, 4) = 0.5; // another determined column in the row
        optim::QPAssembler assembler;
        EXPECT_EQ(assembler.build(test::RowsFixture::kSize, rows.cost(), rows.constraints()),
                  optim::ReturnCode::InvalidInput);
    }
    {
        test::RowsFixture rows;
        rows.determining.upperBound()[1] += 1.0; // not an equality
        optim::QPAssembler assembler;
        EXPECT_EQ(assembler.build(test::RowsFixture::kSize, rows.cost(), rows.constraints()),
                  optim::ReturnCode::InvalidInput);
        EXPECT_NE(assembler.error().find("'determining'"), std::string::npos) << assembler.error();
        // Without the reduction nothing is substituted: the rows are rows.
        assembler.setReduction(false);
        EXPECT_EQ(assembler.build(test::RowsFixture::kSize, rows.cost(), rows.constraints()),
                  optim::ReturnCode::Success);
    }
}

TEST(QPAssembler, ContradictoryEqualitiesAreInfeasible)
{
    test::RowsFixture rows;
    rows.equality.C().row(1) = rows.equality.C().row(0);
    rows.equality.lowerBound()[1] = rows.equality.lowerBound()[0] + 1.0;
    rows.equality.upperBound() = rows.equality.lowerBound();
    optim::QPAssembler assembler;
    EXPECT_EQ(assembler.build(test::RowsFixture::kSize, rows.cost(), rows.constraints()),
              optim::ReturnCode::PrimalInfeasible);
}
