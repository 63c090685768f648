#pragma once

#include <Eigen/Core>

namespace orca::math {

namespace detail {
/// H(j..j+h-1, i..i+3) += sum_k R_k(j..j+h-1)' R_k(i..i+3), h = 4 x Quads:
/// per row of R, Quads loads of four consecutive entries and 4 x Quads
/// multiply-adds of four, every sum kept in a register.
template <int Quads, class RowMajorMatrix>
void addGramBlock(const RowMajorMatrix& R, Eigen::Ref<Eigen::MatrixXd>& H, Eigen::Index i, Eigen::Index j,
                  double scale)
{
    constexpr int h = 4 * Quads;
    Eigen::Matrix<double, h, 4> sum = Eigen::Matrix<double, h, 4>::Zero();
    const Eigen::Index stride = R.outerStride();
    const double* a = &R(0, i);
    const double* b = &R(0, j);
    for (Eigen::Index k = 0; k < R.rows(); ++k, a += stride, b += stride) {
        const auto r = Eigen::Matrix<double, h, 1>::Map(b);
        for (int c = 0; c < 4; ++c)
            sum.col(c) += a[c] * r;
    }
    H.block<h, 4>(j, i) += scale * sum;
}
} // namespace detail

/// H += scale R' R, both triangles, for the stacked rows R of a cost
/// (row-major) and a symmetric H of which the upper triangle is read.
///
/// Entry (j, i) is the dot product of columns j and i of R. The upper
/// triangle is made in blocks of four columns of H and eight (or four) rows
/// (detail::addGramBlock), then the columns left past the last multiple of
/// four, then the lower triangle as the mirror. At the controller's sizes
/// (R of 10 to 70 rows, 9 to 40 columns) this is cheaper than Eigen's
/// blocked rank update, which spends much of its time packing R.
template <class RowMajorMatrix>
void addGram(const RowMajorMatrix& R, Eigen::Ref<Eigen::MatrixXd> H, double scale = 1.0)
{
    static_assert(RowMajorMatrix::IsRowMajor, "R's rows must be contiguous");
    const Eigen::Index n = H.rows(), rows = R.rows(), whole = n - n % 4;
    // A block across the diagonal makes entries of the lower triangle too:
    // the mirror overwrites them.
    for (Eigen::Index i = 0; i < whole; i += 4) {
        Eigen::Index j = 0;
        for (; j <= i && j + 8 <= n; j += 8)
            detail::addGramBlock<2>(R, H, i, j, scale);
        for (; j <= i; j += 4)
            detail::addGramBlock<1>(R, H, i, j, scale);
    }
    for (Eigen::Index i = whole; i < n; ++i) {
        for (Eigen::Index j = 0; j <= i; ++j) {
            double sum = 0.0;
            for (Eigen::Index k = 0; k < rows; ++k)
                sum += R(k, i) * R(k, j);
            H(j, i) += scale * sum;
        }
    }
    H.triangularView<Eigen::StrictlyLower>() = H.transpose();
}

} // namespace orca::math
