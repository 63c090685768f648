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
    open_rows_.reserve(rows_.size()); // at most one per row: no allocation in the factorisations
    chosen_conditioning_ = -1.0; // recorded by the next factorisation
    rechosen_ = true;
}

bool EqualityPartition::factorise(const Eigen::Ref<const Eigen::MatrixXd>& B,
                                  const Eigen::Ref<const Eigen::VectorXd>& c)
{
    const int r = static_cast<int>(pivots_.size());
    const int ny = static_cast<int>(free_.size());
    // K = B1^-1 B2, and B2 is often zero on most of B1's rows (a contact
    // holding a foot still involves only the base and that leg, all of them
    // pivots): with O the o rows where it is not, K = (B1^-1 E_O) B2_O, E_O
    // the columns of the identity on O. Eliminating [B1 | E_O c1] and then
    // one product costs less than eliminating [B1 | B2 c1] when
    // o (r + ny) < r ny (the saved row operations against the product).
    open_rows_.clear();
    for (int i = 0; i < r; ++i)
        for (int k = 0; k < ny; ++k)
            if (B(rows_[i], free_[k]) != 0.0) {
                open_rows_.push_back(i);
                break;
            }
    const int o = static_cast<int>(open_rows_.size());
    const bool through_open_rows = o * (r + ny) < r * ny;
    through_open_rows_ = false; // until K is made
    // [B1 | R c1], R = E_O or B2, by Gaussian elimination with row pivoting,
    // then back substitution: [I | B1^-1 R  z0_pivot]. Row operations on a
    // row-major copy, in plain loops: at these sizes (r of about 18) Eigen's
    // blocked LU and triangular solves cost several times the arithmetic.
    // (M keeps room for the wider form, so that switching allocates nothing.)
    auto& M = elimination_;
    const int right = through_open_rows ? o : ny; // columns of R
    const int columns = r + right + 1;
    M.resize(r, r + ny + 1);
    for (int i = 0; i < r; ++i) {
        for (int k = 0; k < r; ++k)
            M(i, k) = B(rows_[i], pivots_[k]);
        if (!through_open_rows)
            for (int k = 0; k < ny; ++k)
                M(i, r + k) = B(rows_[i], free_[k]);
        M(i, r + right) = c[rows_[i]];
    }
    if (through_open_rows) {
        M.middleCols(r, o).setZero();
        for (int t = 0; t < o; ++t)
            M(open_rows_[t], r + t) = 1.0;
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
            M.row(k).head(columns).swap(M.row(p).head(columns));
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
        for (int j = 0; j < right + 1; ++j)
            row[j] /= pivot;
        for (int i = 0; i < k; ++i)
            if (M(i, k) != 0.0)
                math::subtractScaled(&M(i, r), row, M(i, k), right + 1);
    }
    // A partition kept from earlier solves must stay about as well
    // conditioned as when it was chosen.
    const double conditioning = smallest / largest;
    if (chosen_conditioning_ < 0.0)
        chosen_conditioning_ = conditioning;
    else if (!(conditioning >= 0.1 * chosen_conditioning_))
        return false;
    if (through_open_rows) {
        // K_i = sum_t (B1^-1 E_O)_it B2_O,t: rows added, as in the elimination.
        open_B2_.resize(r, ny); // its first o rows used
        for (int t = 0; t < o; ++t)
            for (int k = 0; k < ny; ++k)
                open_B2_(t, k) = B(rows_[open_rows_[t]], free_[k]);
        K_left_.resize(r, r); // its first o columns used
        K_left_.leftCols(o) = M.block(0, r, r, o);
        K_.setZero();
        for (int i = 0; i < r; ++i)
            for (int t = 0; t < o; ++t)
                if (K_left_(i, t) != 0.0)
                    math::subtractScaled(&K_(i, 0), &open_B2_(t, 0), -K_left_(i, t), ny); // += Kl_it Kr_t
        through_open_rows_ = true;
    } else {
        K_ = M.block(0, r, r, ny);
    }
    z0_pivot_ = M.col(r + right);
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
