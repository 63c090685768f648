// HeldLevels: a level's task residuals and soft slacks held as G v = h on
// the first QP's variables v.
#include "RowsFixture.h"

#include "optim/HeldLevels.h"
#include "optim/QPAssembler.h"

#include <gtest/gtest.h>

using namespace orca;

TEST(HeldLevels, HoldsATasksWeightedResidualThroughTheReduction)
{
    test::RowsFixture rows;
    optim::QPAssembler assembler;
    ASSERT_EQ(assembler.build(test::RowsFixture::kSize, rows.cost(), rows.constraints()), optim::ReturnCode::Success);
    const int nv = assembler.problem().getNumberOfVariables();
    optim::HeldLevels held;
    held.clear(nv);
    held.holdTasks(assembler, {rows.cost()[1]});
    ASSERT_EQ(held.G().rows(), 6);
    // G (v1 - v2) = W^1/2 E (X(v1) - X(v2)): the residual's change.
    const Eigen::VectorXd v1 = rows.random(nv, 1), v2 = rows.random(nv, 1);
    Eigen::VectorXd x1, x2;
    assembler.recover(v1, x1);
    assembler.recover(v2, x2);
    const Eigen::VectorXd sqrtW = rows.task_function.getNormWeights().cwiseSqrt();
    const Eigen::VectorXd expected = sqrtW.asDiagonal() * rows.task_function.E() * (x1 - x2);
    EXPECT_LT((held.G() * (v1 - v2) - expected).cwiseAbs().maxCoeff(), 1e-10);
    held.takeValuesAt(v1);
    EXPECT_LT((held.h() - held.G() * v1).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(HeldLevels, HoldsASoftInequalitysSlackAndASoftEqualitysRows)
{
    test::RowsFixture rows;
    auto constraints = rows.constraints();
    constraints[2].soft_weight = 10.0; // the 3 inequality rows: 3 slacks after y
    math::ConstraintFunction soft_equality;
    soft_equality.resize(1, test::RowsFixture::kSize);
    soft_equality.C() = rows.random(1, test::RowsFixture::kSize);
    soft_equality.lowerBound().setConstant(0.1);
    soft_equality.upperBound().setConstant(0.1);
    const std::string name = "soft equality";
    constraints.push_back({&soft_equality, &rows.all, false, 5.0, {}, &name});
    optim::QPAssembler assembler;
    ASSERT_EQ(assembler.build(test::RowsFixture::kSize, rows.cost(), constraints), optim::ReturnCode::Success);
    const auto& qp = assembler.problem();
    ASSERT_EQ(qp.getNumberOfSlackVariables(), 3);
    const int ny = qp.getNumberOfVariables() - 3;
    optim::HeldLevels held;
    held.clear(qp.getNumberOfVariables());
    held.holdSlacks(assembler, constraints);
    ASSERT_EQ(held.G().rows(), 4);
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(held.G().row(i).head(ny).isZero(0.0));
        EXPECT_EQ(held.G()(i, ny + i), 1.0);
    }
    // The equality's row is C P on y, without the slacks.
    Eigen::VectorXd v1 = rows.random(qp.getNumberOfVariables(), 1), v2 = rows.random(qp.getNumberOfVariables(), 1);
    Eigen::VectorXd x1, x2;
    assembler.recover(v1, x1);
    assembler.recover(v2, x2);
    EXPECT_NEAR(held.G().row(3).dot(v1 - v2), soft_equality.C().row(0).dot(x1 - x2), 1e-10);
    EXPECT_TRUE(held.G().row(3).tail(3).isZero(0.0));
}
