// math::addGram (H += scale R'R by register blocks) against Eigen's product.
#include "math/AddGram.h"

#include <gtest/gtest.h>

#include <random>

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

TEST(AddGram, AddsRtRToBothTrianglesAtEverySize)
{
    std::mt19937 rng(3);
    std::normal_distribution<double> normal;
    // Sizes below, at and past the 4- and 8-wide blocks, and the controller's.
    for (const auto& [rows, cols] : {std::pair{1, 1}, {2, 3}, {4, 4}, {5, 8}, {9, 11}, {17, 13}, {38, 32}, {70, 40}}) {
        RowMajor R(rows, cols);
        for (Eigen::Index k = 0; k < R.size(); ++k)
            R.data()[k] = normal(rng);
        Eigen::MatrixXd S(cols, cols);
        for (Eigen::Index k = 0; k < S.size(); ++k)
            S.data()[k] = normal(rng);
        const Eigen::MatrixXd H0 = S + S.transpose();
        for (const double scale : {1.0, -0.7}) { // (a difference of Grams takes a negative one)
            const Eigen::MatrixXd expected = H0 + scale * R.transpose() * R;
            Eigen::MatrixXd H = H0;
            if (scale == 1.0)
                orca::math::addGram(R, H);
            else
                orca::math::addGram(R, H, scale);
            EXPECT_LT((H - expected).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()))
                << rows << " x " << cols << ", scale " << scale;
            EXPECT_EQ(H, H.transpose()) << "symmetric to the last bit";
        }
    }
}

TEST(AddGram, WorksOnTheTopRowsOfALargerBuffer)
{
    std::mt19937 rng(4);
    std::normal_distribution<double> normal;
    RowMajor buffer(30, 12);
    for (Eigen::Index k = 0; k < buffer.size(); ++k)
        buffer.data()[k] = normal(rng);
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(16, 16);
    orca::math::addGram(buffer.topRows(7), H.topLeftCorner(12, 12));
    const Eigen::MatrixXd expected = buffer.topRows(7).transpose() * buffer.topRows(7);
    EXPECT_LT((H.topLeftCorner(12, 12) - expected).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_TRUE(H.rightCols(4).isZero(0.0) && H.bottomRows(4).isZero(0.0));
}
