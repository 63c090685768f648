#pragma once

#include <orca/optim/Problem.h>
#include <orca/optim/ReturnCode.h>

#include "optim/EqualityPartition.h"

#include <Eigen/Core>

#include <vector>

namespace orca::optim {

/// A level below the first of a cascade (QPAssembler::buildLowerLevel). The
/// first level's QP has already eliminated what every level shares (with the
/// reduction: the dynamics, the contacts, every equality constraint): its
/// variables v (y, then the soft constraints' slacks), its inequalities and
/// its bounds are the same at every level. A lower level only adds its cost
/// on v and the optimum of the levels above,
///     G v = h  (HeldLevels),
/// which EqualityPartition solves for pivots of v: v_pivot = v0_pivot - K u,
/// v = N u + v0. The solver gets, on u,
///     min 1/2 u' N'HN u + u' N'(g + H v0)
///     s.t. lbA - A v0 <= A N u <= ubA - A v0,  the bounds of u's variables,
///          and those of the pivots as rows of -K.
/// So the factorisations of the shared equalities are made once per cycle,
/// not once per level, and each level eliminates only its new rows.
class LowerLevelElimination {
public:
    /// The level's cost on v, for the assembler to fill.
    Eigen::MatrixXd& hessian() { return H_; }
    Eigen::VectorXd& gradient() { return g_; }
    const Eigen::MatrixXd& hessian() const { return H_; }
    const Eigen::VectorXd& gradient() const { return g_; }

    /// The problem on u from the first level's problem (its constraints) and
    /// G v = h, with h = G v* at the last level's solution v*. Where v* is
    /// outside an inequality (by the last solver's tolerance), the bound
    /// moves to v*: v* is feasible, so the level is, whatever the levels
    /// above left. NumericalFailure if the held rows contradict each other
    /// (they hold at v*: only round-off can). Allocates only when sizes change.
    ReturnCode build(const Problem& first, const Eigen::Ref<const Eigen::MatrixXd>& G,
                     const Eigen::Ref<const Eigen::VectorXd>& h, const Eigen::VectorXd& v_star);
    const Problem& problem() const { return reduced_; }
    /// v = N u + v0.
    void recover(const Eigen::VectorXd& u, Eigen::VectorXd& v) const;

private:
    Eigen::MatrixXd H_;
    Eigen::VectorXd g_;
    EqualityPartition partition_;
    Eigen::MatrixXd pivot_columns_, pivot_rows_, HN_; ///< H's pivot columns, H N and its pivot rows
    Eigen::MatrixXd A_pivot_columns_;
    Eigen::VectorXd shifted_gradient_; ///< g + H v0
    Eigen::VectorXd Av_star_;
    mutable Eigen::VectorXd pivot_values_;
    std::vector<int> bounded_pivots_; ///< the pivots with a finite bound: rows of A
    Problem reduced_;
};

} // namespace orca::optim
