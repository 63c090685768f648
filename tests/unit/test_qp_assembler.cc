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

// An identity task with a low-rank correction (ResolutionStrategy::Generalized's
// view of a posture) costs what the same rows made dense cost: the same H and
// g, with the reduction and without, at the first level and a lower one.
TEST(QPAssembler, ALowRankCorrectionCostsWhatItsDenseRowsCost)
{
    test::RowsFixture rows;
    std::vector<optim::Segment> selected{{1, 3}, {6, 2}};
    math::WeightedEuclidianNormFunction identity, dense;
    identity.setIdentity(5);
    identity.f() = rows.random(5, 1);
    Eigen::VectorXd W(5);
    W << 2.0, 0.0, 0.5, 1.0, 3.0;
    identity.setNormWeights(W);
    // Rank 2 on X's first 6 columns (the determined ones among them); the
    // third column of K, row of B and entry of b are past the rank: unread.
    optim::LowRankCorrection correction;
    correction.rank = 2;
    correction.K = rows.random(5, 3);
    correction.B = rows.random(3, 6);
    correction.b = rows.random(3, 1);
    // E_S - K B and f + K b, on all of X.
    dense.resize(5, test::RowsFixture::kSize);
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(5, test::RowsFixture::kSize);
    E.block(0, 1, 3, 3).setIdentity();
    E.block(3, 6, 2, 2).setIdentity();
    E.leftCols(6) -= correction.K.leftCols(2) * correction.B.topRows(2);
    dense.E() = E;
    dense.f() = identity.f() + correction.K.leftCols(2) * correction.b.head(2);
    dense.setNormWeights(W);
    std::string name = "posture";
    auto corrected_cost = rows.cost(), dense_cost = rows.cost();
    corrected_cost.push_back({&identity, &selected, 0.9, 0, &name, &correction});
    dense_cost.push_back({&dense, &rows.all, 0.9, 0, &name});

    for (const bool reduce : {true, false}) {
        optim::QPAssembler corrected, reference;
        corrected.setReduction(reduce);
        reference.setReduction(reduce);
        ASSERT_EQ(corrected.build(test::RowsFixture::kSize, corrected_cost, rows.constraints()),
                  optim::ReturnCode::Success)
            << corrected.error();
        ASSERT_EQ(reference.build(test::RowsFixture::kSize, dense_cost, rows.constraints()),
                  optim::ReturnCode::Success);
        const auto& H = corrected.problem().getHessian();
        const auto& expected_H = reference.problem().getHessian();
        ASSERT_EQ(H.rows(), expected_H.rows());
        EXPECT_LT((H - expected_H).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + expected_H.cwiseAbs().maxCoeff()))
            << "reduce " << reduce;
        EXPECT_LT((corrected.problem().getGradient() - reference.problem().getGradient()).cwiseAbs().maxCoeff(),
                  1e-12 * (1.0 + reference.problem().getGradient().cwiseAbs().maxCoeff()))
            << "reduce " << reduce;
        // The correction matters here: without it the cost differs.
        optim::QPAssembler uncorrected;
        uncorrected.setReduction(reduce);
        auto plain = corrected_cost;
        plain.back().correction = nullptr;
        ASSERT_EQ(uncorrected.build(test::RowsFixture::kSize, plain, rows.constraints()), optim::ReturnCode::Success);
        EXPECT_GT((uncorrected.problem().getHessian() - expected_H).cwiseAbs().maxCoeff(), 1e-3);

        // A lower level of a cascade on the same variables.
        const std::vector<optim::WeightedRows> shared{rows.cost().front()}, first{rows.cost().back()};
        ASSERT_EQ(corrected.build(test::RowsFixture::kSize, shared, first, rows.constraints()),
                  optim::ReturnCode::Success);
        ASSERT_EQ(reference.build(test::RowsFixture::kSize, shared, first, rows.constraints()),
                  optim::ReturnCode::Success);
        Eigen::MatrixXd lower_H, expected_lower_H;
        Eigen::VectorXd lower_g, expected_lower_g;
        ASSERT_EQ(corrected.buildLowerLevelCost({corrected_cost.back()}, lower_H, lower_g),
                  optim::ReturnCode::Success);
        ASSERT_EQ(reference.buildLowerLevelCost({dense_cost.back()}, expected_lower_H, expected_lower_g),
                  optim::ReturnCode::Success);
        EXPECT_LT((lower_H - expected_lower_H).cwiseAbs().maxCoeff(),
                  1e-12 * (1.0 + expected_lower_H.cwiseAbs().maxCoeff()));
        EXPECT_LT((lower_g - expected_lower_g).cwiseAbs().maxCoeff(),
                  1e-12 * (1.0 + expected_lower_g.cwiseAbs().maxCoeff()));
    }
}

TEST(QPAssembler, ACorrectionThatCannotBeReadIsRefusedByName)
{
    test::RowsFixture rows;
    optim::LowRankCorrection correction;
    correction.rank = 1;
    correction.K = rows.random(6, 1);
    correction.B = rows.random(1, test::RowsFixture::kSize);
    correction.b = rows.random(1, 1);
    optim::QPAssembler assembler;
    auto cost = rows.cost();
    cost.back().correction = &correction; // on the fixture's task, whose E is not the identity
    EXPECT_EQ(assembler.build(test::RowsFixture::kSize, cost, rows.constraints()), optim::ReturnCode::InvalidInput);
    EXPECT_NE(assembler.error().find("'task'"), std::string::npos) << assembler.error();
    EXPECT_NE(assembler.error().find("identity"), std::string::npos) << assembler.error();
    // On an identity task, K with the wrong number of rows.
    math::WeightedEuclidianNormFunction identity;
    identity.setIdentity(3);
    std::vector<optim::Segment> columns{{0, 3}};
    std::string name = "posture";
    cost.back() = {&identity, &columns, 1.0, 0, &name, &correction};
    EXPECT_EQ(assembler.build(test::RowsFixture::kSize, cost, rows.constraints()), optim::ReturnCode::InvalidInput);
    EXPECT_NE(assembler.error().find("'posture'"), std::string::npos) << assembler.error();
    correction.K = rows.random(3, 1);
    EXPECT_EQ(assembler.build(test::RowsFixture::kSize, cost, rows.constraints()), optim::ReturnCode::Success)
        << assembler.error();
}
