#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <vector>

namespace orca::optim {

/// The variables that equalities B z = c give, and the ones left free.
///
/// An LU factorisation with complete pivoting picks r independent rows of B
/// and r pivot variables such that the r x r block B1 of those rows and
/// columns is well conditioned (r, the rank of B: redundant equalities are
/// fine). With y the other variables of z and B2 their columns,
///     z_pivot = z0_pivot - K y,   K = B1^-1 B2,   z0_pivot = B1^-1 c1.
/// The choice is kept from one solve to the next, so that y keeps its
/// meaning (a solver's warm start stays warm), and made again when the size
/// of B changes, when B1 becomes ten times worse conditioned than when it
/// was chosen, or when the rows left out stop following the others.
class EqualityPartition {
public:
    using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

    /// K and z0_pivot for B z = c. False when the equalities contradict each
    /// other. Allocates only when the size of B changes.
    bool solve(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::VectorXd>& c);
    /// Whether the last solve chose the partition again (y changed meaning).
    bool rechosen() const { return rechosen_; }

    /// The pivot variables and the free ones (y), as indices of z.
    const std::vector<int>& pivots() const { return pivots_; }
    const std::vector<int>& free() const { return free_; }
    /// Per variable of z: its index in pivots() (else -1), in free() (else -1).
    const std::vector<int>& pivotIndex() const { return pivot_index_; }
    const std::vector<int>& freeIndex() const { return free_index_; }
    const RowMajorMatrix& K() const { return K_; }
    /// Whether the last solve made K = Kl Kr through the few rows of B1
    /// where B2 is not zero (o of them): Kl = B1^-1 E_O (r x o), Kr = B2 on
    /// those rows (o x ny). A product by K then costs less through them.
    bool hasFactors() const { return through_open_rows_; }
    Eigen::Block<const RowMajorMatrix> leftFactor() const { return K_left_.topLeftCorner(pivots_.size(), open_rows_.size()); }
    Eigen::Block<const RowMajorMatrix> rightFactor() const { return open_B2_.topLeftCorner(open_rows_.size(), free_.size()); }
    const Eigen::VectorXd& z0Pivot() const { return z0_pivot_; }

private:
    void choose(const Eigen::Ref<const Eigen::MatrixXd>& B);
    bool factorise(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::VectorXd>& c);

    // B1 = B(rows_, pivots_), B2 = B(rows_, free_).
    std::vector<int> rows_, other_rows_, pivots_, free_;
    std::vector<int> pivot_index_, free_index_;
    double chosen_conditioning_ = 0.0; ///< min/max |U_ii| of B1 when chosen
    bool rechosen_ = false;
    Eigen::FullPivLU<Eigen::MatrixXd> choice_lu_;
    RowMajorMatrix elimination_; ///< [B1 | B2 c1], or [B1 | E_O c1]
    std::vector<int> open_rows_; ///< O: the rows of B1 (indices in rows_) where B2 is not zero
    RowMajorMatrix open_B2_;     ///< B2 on those rows (Kr)
    RowMajorMatrix K_left_;      ///< B1^-1 E_O (Kl), in r x r
    bool through_open_rows_ = false;
    RowMajorMatrix K_;
    Eigen::VectorXd z0_pivot_, residual_;
};

} // namespace orca::optim
