// EqualityPartition: B z = c solved for pivots as z_pivot = z0_pivot - K y.
#include "optim/EqualityPartition.h"

#include <gtest/gtest.h>

#include <random>

using orca::optim::EqualityPartition;

namespace {
Eigen::MatrixXd randomMatrix(int rows, int cols, std::mt19937& rng)
{
    std::normal_distribution<double> normal;
    Eigen::MatrixXd M(rows, cols);
    for (Eigen::Index k = 0; k < M.size(); ++k)
        M.data()[k] = normal(rng);
    return M;
}

/// z from the partition for given free values y.
Eigen::VectorXd fromFree(const EqualityPartition& p, const Eigen::VectorXd& y)
{
    Eigen::VectorXd z(static_cast<Eigen::Index>(p.pivots().size() + p.free().size()));
    const Eigen::VectorXd pivots = p.z0Pivot() - p.K() * y;
    for (std::size_t k = 0; k < p.pivots().size(); ++k)
        z[p.pivots()[k]] = pivots[static_cast<Eigen::Index>(k)];
    for (std::size_t k = 0; k < p.free().size(); ++k)
        z[p.free()[k]] = y[static_cast<Eigen::Index>(k)];
    return z;
}
} // namespace

TEST(EqualityPartition, EveryChoiceOfTheFreeVariablesSatisfiesTheEqualitiesAndRedundantRowsAreLeftOut)
{
    std::mt19937 rng(7);
    // 7 rows of rank 4 on 10 variables: 3 rows are combinations of the others.
    const Eigen::MatrixXd B = randomMatrix(7, 4, rng) * randomMatrix(4, 10, rng);
    const Eigen::VectorXd c = B * randomMatrix(10, 1, rng);
    EqualityPartition partition;
    ASSERT_TRUE(partition.solve(B, c));
    EXPECT_EQ(partition.pivots().size(), 4u);
    EXPECT_EQ(partition.free().size(), 6u);
    for (int trial = 0; trial < 5; ++trial) {
        const Eigen::VectorXd z = fromFree(partition, randomMatrix(6, 1, rng));
        EXPECT_LT((B * z - c).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + c.cwiseAbs().maxCoeff()));
    }
    // A row that contradicts the others has no solution.
    Eigen::VectorXd contradictory = c;
    contradictory[6] += 1.0;
    EqualityPartition other;
    EXPECT_FALSE(other.solve(B, contradictory));
}

TEST(EqualityPartition, KeepsItsChoiceWhileBMovesLittleAndChoosesAgainWhenItMust)
{
    std::mt19937 rng(8);
    Eigen::MatrixXd B = randomMatrix(5, 12, rng);
    const Eigen::VectorXd c = randomMatrix(5, 1, rng);
    EqualityPartition partition;
    ASSERT_TRUE(partition.solve(B, c));
    const auto pivots = partition.pivots();
    B += 1e-3 * randomMatrix(5, 12, rng);
    ASSERT_TRUE(partition.solve(B, c));
    EXPECT_FALSE(partition.rechosen());
    EXPECT_EQ(partition.pivots(), pivots); // y keeps its meaning: a warm start stays warm
    EXPECT_LT((B * fromFree(partition, randomMatrix(7, 1, rng)) - c).cwiseAbs().maxCoeff(), 1e-9);
    // The pivot columns made (nearly) dependent: the block B1 is singular.
    for (const int j : pivots)
        B.col(j) = 1e-14 * B.col(j) + B.col(partition.free().front());
    ASSERT_TRUE(partition.solve(B, c));
    EXPECT_TRUE(partition.rechosen());
    EXPECT_LT((B * fromFree(partition, randomMatrix(7, 1, rng)) - c).cwiseAbs().maxCoeff(), 1e-8);
}
