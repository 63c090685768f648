// math::choleskyInPlace and its triangular solves against Eigen's LLT.
#include "math/Cholesky.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace {
Eigen::MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, std::mt19937& rng)
{
    std::normal_distribution<double> normal;
    Eigen::MatrixXd M(rows, cols);
    for (Eigen::Index k = 0; k < M.size(); ++k)
        M.data()[k] = normal(rng);
    return M;
}
} // namespace

TEST(Cholesky, FactorsAndSolvesAsEigensLLTAtEverySize)
{
    std::mt19937 rng(7);
    // Sizes below, at and past the four-column blocks, and the controller's.
    for (const int n : {1, 2, 3, 4, 5, 7, 8, 9, 13, 26, 31, 32, 33, 45}) {
        const Eigen::MatrixXd J = randomMatrix(n + 3, n, rng);
        const Eigen::MatrixXd H = J.transpose() * J + 1e-3 * Eigen::MatrixXd::Identity(n, n);
        Eigen::MatrixXd L = H;
        L.triangularView<Eigen::StrictlyUpper>().setConstant(std::numeric_limits<double>::quiet_NaN());
        ASSERT_TRUE(orca::math::choleskyInPlace(L)) << n; // (only the lower triangle is read)
        const Eigen::LLT<Eigen::MatrixXd> reference(H);
        const Eigen::MatrixXd expected = reference.matrixL();
        const Eigen::MatrixXd lower = L.triangularView<Eigen::Lower>();
        EXPECT_LT((lower - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff()) << n;

        // L^-1 B for a few right-hand sides, L^-T b for one.
        const Eigen::MatrixXd B = randomMatrix(n, 5, rng);
        Eigen::MatrixXd X = B;
        orca::math::solveLowerInPlace(L, X);
        const Eigen::MatrixXd X_expected = expected.triangularView<Eigen::Lower>().solve(B);
        EXPECT_LT((X - X_expected).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + X_expected.cwiseAbs().maxCoeff())) << n;
        Eigen::VectorXd x = B.col(0);
        orca::math::solveLowerTransposedInPlace(L, x);
        const Eigen::VectorXd x_expected = expected.transpose().triangularView<Eigen::Upper>().solve(B.col(0));
        EXPECT_LT((x - x_expected).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + x_expected.cwiseAbs().maxCoeff())) << n;
    }
}

TEST(Cholesky, RefusesAMatrixThatIsNotPositiveDefinite)
{
    std::mt19937 rng(8);
    for (const int n : {1, 4, 6, 32}) {
        // One negative eigenvalue, met at some pivot.
        const Eigen::MatrixXd Q = randomMatrix(n, n, rng).householderQr().householderQ();
        Eigen::VectorXd eigenvalues = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
        eigenvalues[n / 2] = -0.5;
        Eigen::MatrixXd A = Q * eigenvalues.asDiagonal() * Q.transpose();
        EXPECT_FALSE(orca::math::choleskyInPlace(A)) << n;
        // And a singular one, and a non-finite entry.
        Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(n, n);
        EXPECT_FALSE(orca::math::choleskyInPlace(zero)) << n;
        Eigen::MatrixXd nan = Eigen::MatrixXd::Identity(n, n);
        nan(n - 1, n - 1) = std::numeric_limits<double>::quiet_NaN();
        EXPECT_FALSE(orca::math::choleskyInPlace(nan)) << n;
    }
}
