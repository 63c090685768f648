#pragma once

#include "math/SubtractScaled.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace orca::math {

/// y -= sum_t a_t x_t over `count` vectors of n entries, x_t = x + t stride
/// and a_t = a[t a_stride]: four at a time, so that y is read and written
/// once per four of them (the small factorisations below are otherwise
/// bound by their stores).
inline void subtractCombination(double* __restrict y, const double* __restrict x, Eigen::Index stride,
                                const double* a, Eigen::Index a_stride, Eigen::Index count, Eigen::Index n)
{
    Eigen::Index t = 0;
    for (; t + 4 <= count; t += 4) {
        const double* x0 = x + t * stride;
        const double* x1 = x0 + stride;
        const double* x2 = x1 + stride;
        const double* x3 = x2 + stride;
        const double a0 = a[t * a_stride], a1 = a[(t + 1) * a_stride];
        const double a2 = a[(t + 2) * a_stride], a3 = a[(t + 3) * a_stride];
        for (Eigen::Index i = 0; i < n; ++i)
            y[i] -= a0 * x0[i] + a1 * x1[i] + a2 * x2[i] + a3 * x3[i];
    }
    for (; t < count; ++t)
        subtractScaled(y, x + t * stride, a[t * a_stride], n);
}

/// A = L L' in place for a symmetric positive definite A (its lower
/// triangle read, L written there; the strict upper triangle is left
/// unspecified): false at the first pivot that is not positive (or not
/// finite).
///
/// Four columns at a time (left-looking): the block J = j..j+3 first takes
/// the product of the columns before it, L(j:n, J) -= L(j:n, 0:j) L(J, 0:j)',
/// four rows by four columns in registers per step, then is factorised on
/// its own. At the controller's sizes (10 to 60 variables) this is a few
/// times cheaper than Eigen's blocked LLT, which spends most of its time
/// packing blocks for its products.
inline bool choleskyInPlace(Eigen::Ref<Eigen::MatrixXd> A)
{
    const Eigen::Index n = A.rows();
    using Column4 = Eigen::Map<const Eigen::Vector4d>;
    for (Eigen::Index j = 0; j < n; j += 4) {
        const Eigen::Index width = std::min<Eigen::Index>(4, n - j);
        if (j > 0) {
            Eigen::Index i = j;
            if (width == 4) {
                for (; i + 4 <= n; i += 4) {
                    Eigen::Matrix4d sum = Eigen::Matrix4d::Zero();
                    for (Eigen::Index k = 0; k < j; ++k)
                        sum.noalias() += Column4(&A(i, k)) * Column4(&A(j, k)).transpose();
                    A.block<4, 4>(i, j) -= sum;
                }
            }
            for (; i < n; ++i) // the rows (or columns) past the last whole four
                for (Eigen::Index c = 0; c < width; ++c) {
                    double sum = 0.0;
                    for (Eigen::Index k = 0; k < j; ++k)
                        sum += A(i, k) * A(j + c, k);
                    A(i, j + c) -= sum;
                }
        }
        // The block's own columns, one after the other.
        for (Eigen::Index c = 0; c < width; ++c) {
            const Eigen::Index col = j + c, length = n - col;
            double* column = &A(col, col);
            for (Eigen::Index p = j; p < col; ++p)
                subtractScaled(column, &A(col, p), A(col, p), length);
            const double pivot = column[0];
            if (!(pivot > 0.0) || !std::isfinite(pivot))
                return false;
            const double root = std::sqrt(pivot);
            column[0] = root;
            const double inverse = 1.0 / root;
            for (Eigen::Index i = 1; i < length; ++i)
                column[i] *= inverse;
        }
    }
    return true;
}

/// B = L^-1 B in place (L lower triangular, from choleskyInPlace): forward
/// substitution four rows at a time, every column of B at each step: the
/// four entries solved on their small triangle, then taken out of the rows
/// below together (subtractCombination). The pivots' reciprocals are taken
/// apart from B, off the chain of dependent operations.
inline void solveLowerInPlace(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Ref<Eigen::MatrixXd> B)
{
    const Eigen::Index n = L.rows(), stride = L.outerStride();
    const double* l = L.data();
    for (Eigen::Index i = 0; i < n; i += 4) {
        const Eigen::Index block = std::min<Eigen::Index>(4, n - i);
        double inverse[4];
        for (Eigen::Index p = 0; p < block; ++p)
            inverse[p] = 1.0 / l[(i + p) * stride + i + p];
        for (Eigen::Index c = 0; c < B.cols(); ++c) {
            double* b = &B(0, c);
            for (Eigen::Index p = 0; p < block; ++p) {
                b[i + p] *= inverse[p];
                for (Eigen::Index q = p + 1; q < block; ++q)
                    b[i + q] -= l[(i + p) * stride + i + q] * b[i + p];
            }
            subtractCombination(b + i + block, l + i * stride + i + block, stride, b + i, 1, block, n - i - block);
        }
    }
}

/// b = L^-T b in place (backward substitution, along L's columns as rows of L').
inline void solveLowerTransposedInPlace(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Ref<Eigen::VectorXd> b)
{
    const Eigen::Index n = L.rows();
    for (Eigen::Index i = n - 1; i >= 0; --i) {
        double sum = b[i];
        const double* column = L.data() + i * L.outerStride();
        for (Eigen::Index k = i + 1; k < n; ++k)
            sum -= column[k] * b[k];
        b[i] = sum * (1.0 / column[i]);
    }
}

} // namespace orca::math
