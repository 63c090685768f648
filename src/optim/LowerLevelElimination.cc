#include "optim/LowerLevelElimination.h"

#include "math/Gather.h"

#include <algorithm>
#include <cmath>

namespace orca::optim {

using math::gatherColumns;
using math::gatherRows;

ReturnCode LowerLevelElimination::build(const Problem& first, const Eigen::Ref<const Eigen::MatrixXd>& G,
                                 const Eigen::Ref<const Eigen::VectorXd>& h, const Eigen::VectorXd& v_star)
{
    if (!partition_.solve(G, h))
        return ReturnCode::NumericalFailure;
    const auto& free = partition_.free();
    const auto& pivots = partition_.pivots();
    const auto& K = partition_.K();
    const auto& v0 = partition_.z0Pivot();
    const int nu = static_cast<int>(free.size());
    const int r = static_cast<int>(pivots.size());

    // H N = H_free - H_pivot K, then N' H N = (H N)_free - K' (H N)_pivot.
    gatherColumns(H_, pivots, pivot_columns_);
    gatherColumns(H_, free, HN_);
    HN_.noalias() -= pivot_columns_ * K;
    auto& H = reduced_.H_;
    gatherRows(HN_, free, H);
    gatherRows(HN_, pivots, pivot_rows_);
    H.noalias() -= K.transpose() * pivot_rows_;
    H.triangularView<Eigen::StrictlyUpper>() = H.transpose(); // symmetric to the last bit

    // N' (g + H v0), with v0 zero but on the pivots.
    shifted_gradient_ = g_;
    shifted_gradient_.noalias() += pivot_columns_ * v0;
    pivot_values_.resize(r);
    for (int i = 0; i < r; ++i)
        pivot_values_[i] = shifted_gradient_[pivots[i]];
    auto& g = reduced_.g_;
    g.resize(nu);
    for (int k = 0; k < nu; ++k)
        g[k] = shifted_gradient_[free[k]];
    g.noalias() -= K.transpose() * pivot_values_;

    // A N u between the bounds shifted by A v0; the bounds of the pivots
    // become rows (the slacks, held, have none).
    const auto& A = first.getConstraintMatrix();
    const auto& lb = first.getVariableLowerBound();
    const auto& ub = first.getVariableUpperBound();
    const int m = static_cast<int>(A.rows());
    bounded_pivots_.clear();
    for (int i = 0; i < r; ++i)
        if (std::isfinite(lb[pivots[i]]) || std::isfinite(ub[pivots[i]]))
            bounded_pivots_.push_back(i);
    const int rows = m + static_cast<int>(bounded_pivots_.size());
    auto& Au = reduced_.A_;
    Au.resize(rows, nu);
    gatherColumns(A, pivots, A_pivot_columns_);
    for (int k = 0; k < nu; ++k)
        Au.col(k).head(m) = A.col(free[k]);
    Au.topRows(m).noalias() -= A_pivot_columns_ * K;
    auto& lbA = reduced_.lbA_;
    auto& ubA = reduced_.ubA_;
    lbA.resize(rows);
    ubA.resize(rows);
    Av_star_.noalias() = A * v_star;
    lbA.head(m) = first.getLowerBound().cwiseMin(Av_star_);
    ubA.head(m) = first.getUpperBound().cwiseMax(Av_star_);
    lbA.head(m).noalias() -= A_pivot_columns_ * v0;
    ubA.head(m).noalias() -= A_pivot_columns_ * v0;
    for (std::size_t b = 0; b < bounded_pivots_.size(); ++b) {
        const int i = bounded_pivots_[b];
        const int row = m + static_cast<int>(b);
        Au.row(row) = -K.row(i);
        const double value = v_star[pivots[i]];
        lbA[row] = std::min(lb[pivots[i]], value) - v0[i];
        ubA[row] = std::max(ub[pivots[i]], value) - v0[i];
    }
    reduced_.lb_.resize(nu);
    reduced_.ub_.resize(nu);
    for (int k = 0; k < nu; ++k) {
        reduced_.lb_[k] = std::min(lb[free[k]], v_star[free[k]]);
        reduced_.ub_[k] = std::max(ub[free[k]], v_star[free[k]]);
    }
    reduced_.slacks_ = 0;
    return ReturnCode::Success;
}

void LowerLevelElimination::recover(const Eigen::VectorXd& u, Eigen::VectorXd& v) const
{
    const auto& free = partition_.free();
    const auto& pivots = partition_.pivots();
    v.resize(static_cast<Eigen::Index>(free.size() + pivots.size()));
    for (std::size_t k = 0; k < free.size(); ++k)
        v[free[k]] = u[static_cast<Eigen::Index>(k)];
    pivot_values_ = partition_.z0Pivot();
    if (!free.empty())
        pivot_values_.noalias() -= partition_.K() * u;
    for (std::size_t i = 0; i < pivots.size(); ++i)
        v[pivots[i]] = pivot_values_[static_cast<Eigen::Index>(i)];
}

} // namespace orca::optim
