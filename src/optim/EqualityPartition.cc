#include "optim/EqualityPartition.h"

#include "math/SubtractScaled.h"

#include <cmath>
#include <limits>

namespace orca::optim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Equalities that disagree by more than this (relative) have no common solution.
constexpr double kInconsistency = 1e-9;
// Relative to the largest pivot: smaller pivots of the LU are zero.
constexpr double kRankThreshold = 1e-10;
} // namespace

bool EqualityPartition::solve(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::VectorXd>& c)
{
    const auto m = static_cast<std::size_t>(B.rows());
    const bool same_size = rows_.size() + other_rows_.size() == m &&
                           pivot_index_.size() == static_cast<std::size_t>(B.cols()) && pivots_.size() <= m;
    rechosen_ = false;
    if (!same_size || !factorise(B, c)) {
        choose(B);
        if (!factorise(B, c) && chosen_conditioning_ < 0.0)
            return false; // B1 singular even so
    }
    // Every row of B z0 = c must hold, the rows left out included.
    residual_.resize(B.rows());
    residual_ = -c;
    for (std::size_t k = 0; k < pivots_.size(); ++k)
        residual_ += B.col(pivots_[k]) * z0_pivot_[k];
    return B.rows() == 0 || residual_.cwiseAbs().maxCoeff() <= kInconsistency * (1.0 + c.cwiseAbs().maxCoeff());
}

void EqualityPartition::choose(const Eigen::Ref<const Eigen::MatrixXd>& B)
{
    const int n = static_cast<int>(B.cols());
    rows_.clear();
    other_rows_.clear();
    pivots_.clear();
    free_.clear();
    pivot_index_.assign(n, -1);
    free_index_.assign(n, -1);
    const int m = static_cast<int>(B.rows());
    int rank = 0;
    if (m > 0) {
        // Pivots below 1e-10 of the largest are round-off: rows that are
        // combinations of others up to rounding (a held task's rows outside
        // its selection, say) must not count, or the rank would flicker.
        choice_lu_.setThreshold(kRankThreshold);
        choice_lu_.compute(B); // P B Q = L U
        rank = static_cast<int>(choice_lu_.rank());
        // Row i of B is row P(i) of P B; column j of B Q is column Q(j) of B.
        const auto& row_order = choice_lu_.permutationP().indices();
        for (int i = 0; i < m; ++i)
            (row_order[i] < rank ? rows_ : other_rows_).push_back(i);
        const auto& column_order = choice_lu_.permutationQ().indices();
        for (int j = 0; j < rank; ++j)
            pivot_index_[column_order[j]] = 0;
    }
    for (int k = 0; k < n; ++k) {
        if (pivot_index_[k] >= 0) {
            pivot_index_[k] = static_cast<int>(pivots_.size());
            pivots_.push_back(k);
        } else {
            free_index_[k] = static_cast<int>(free_.size());
            free_.push_back(k);
        }
    }
    chosen_conditioning_ = -1.0; // recorded by the next factorisation
    rechosen_ = true;
}

bool EqualityPartition::factorise(const Eigen::Ref<const Eigen::MatrixXd>& B,
                                  const Eigen::Ref<const Eigen::VectorXd>& c)
{
    const int r = static_cast<int>(pivots_.size());
    const int ny = static_cast<int>(free_.size());
    // [B1 | B2 c1] by Gaussian elimination with row pivoting, then back
    // substitution: [I | K z0_pivot]. Row operations on a row-major copy,
    // in plain loops: at these sizes (r of about 18) Eigen's blocked LU and
    // triangular solves cost several times the arithmetic.
    auto& M = elimination_;
    const int columns = r + ny + 1;
    M.resize(r, columns);
    for (int i = 0; i < r; ++i) {
        for (int k = 0; k < r; ++k)
            M(i, k) = B(rows_[i], pivots_[k]);
        for (int k = 0; k < ny; ++k)
            M(i, r + k) = B(rows_[i], free_[k]);
        M(i, r + ny) = c[rows_[i]];
    }
    K_.resize(r, ny);
    z0_pivot_.resize(r);
    if (r == 0)
        return true;
    double smallest = kInf, largest = 0.0;
    for (int k = 0; k < r; ++k) {
        int p = k;
        for (int i = k + 1; i < r; ++i)
            if (std::abs(M(i, k)) > std::abs(M(p, k)))
                p = i;
        if (p != k)
            M.row(k).swap(M.row(p));
        const double pivot = M(k, k);
        smallest = std::min(smallest, std::abs(pivot));
        largest = std::max(largest, std::abs(pivot));
        if (!(smallest > 0.0))
            return false;
        for (int i = k + 1; i < r; ++i) {
            const double factor = M(i, k) / pivot;
            if (factor != 0.0)
                math::subtractScaled(&M(i, k + 1), &M(k, k + 1), factor, columns - k - 1);
        }
    }
    for (int k = r - 1; k >= 0; --k) {
        double* row = &M(k, r);
        const double pivot = M(k, k);
        for (int j = 0; j < ny + 1; ++j)
            row[j] /= pivot;
        for (int i = 0; i < k; ++i)
            if (M(i, k) != 0.0)
                math::subtractScaled(&M(i, r), row, M(i, k), ny + 1);
    }
    const auto solution = M.rightCols(ny + 1);
    // A partition kept from earlier solves must stay about as well
    // conditioned as when it was chosen.
    const double conditioning = smallest / largest;
    if (chosen_conditioning_ < 0.0)
        chosen_conditioning_ = conditioning;
    else if (!(conditioning >= 0.1 * chosen_conditioning_))
        return false;
    K_ = solution.leftCols(ny);
    z0_pivot_ = solution.col(ny);
    // The rows left out must stay combinations of the others: B_o N = 0.
    if (other_rows_.empty())
        return true;
    const double tolerance = kInconsistency * (1.0 + B.cwiseAbs().maxCoeff());
    for (const int i : other_rows_) {
        for (int k = 0; k < ny; ++k) {
            double value = B(i, free_[k]);
            for (int j = 0; j < r; ++j)
                value -= B(i, pivots_[j]) * K_(j, k);
            if (!(std::abs(value) <= tolerance))
                return false;
        }
    }
    return true;
}

} // namespace orca::optim
