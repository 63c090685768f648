#pragma once

#include <orca/optim/ControlVariableMapping.h>
#include <orca/optim/Problem.h>
#include <orca/optim/ReturnCode.h>

#include <Eigen/Core>
#include <Eigen/QR>

#include <vector>

namespace orca::constraint {
class GenericConstraint;
}
namespace orca::task {
class GenericTask;
}

namespace orca::optim {

/// The problem the solver gets: the one on X with every equality eliminated.
///
/// 1. Explicit elimination. Some equality rows give variables outright: the
///    joint rows of the dynamics equation have the identity on tau_j, so
///    tau_j = (C + G)_j + M_j dnu - J_j' w; tau_fb = 0 likewise. With z the
///    remaining variables (accelerations and wrenches),  X = T z + t.
/// 2. Null space. The other equalities (the floating-base rows of the
///    dynamics, contacts holding frames still, ...) read B z = c on z. A QR
///    factorisation of B' (column pivoting, so a rank-deficient B is fine)
///    gives an orthonormal basis N of its null space and the minimum-norm
///    z0 with B z0 = c, so z = z0 + N y for every feasible z.
/// 3. The QP on y: X = P y + p, P = T N, p = T z0 + t. Each task's
///    ||E x + f||^2_W becomes ||(E P_i) y + (E p_i + f)||^2_W (P_i: the rows
///    of P its columns occupy), each inequality row and each variable bound
///    becomes a row on y. No equality is left, and the solver works on
///    dim(y) = dim(X) - (number of independent equalities) variables (32
///    instead of 88 for Talos on two contacts).
/// The solution of the reduced problem maps back to X exactly (recover), so
/// the user sees the full X; both problems have the same minimiser.
class ReducedProblem {
public:
    /// A block of equality rows of `constraint` (from `first_row`, one per
    /// column of `columns`) whose matrix is the identity on those columns of X
    /// and does not involve another determined column.
    struct Determining {
        const constraint::GenericConstraint* constraint;
        int first_row;
        Segment columns;
    };

    /// The blocks eliminated explicitly; their constraints must be active.
    void setDetermining(std::vector<Determining> determining) { determining_ = std::move(determining); }

    /// Builds the reduced problem from the active tasks and constraints.
    /// Returns PrimalInfeasible when the remaining equalities contradict each
    /// other. Allocates only when sizes change.
    ReturnCode build(int size, const std::vector<task::GenericTask*>& tasks,
                     const std::vector<constraint::GenericConstraint*>& constraints);
    const Problem& problem() const { return reduced_; }
    /// With no variable left (the equalities determine X): whether the
    /// inequalities hold at X = p.
    ReturnCode checkDeterminedSolution() const;
    /// X = P y + p.
    void recover(const Eigen::VectorXd& y, Eigen::VectorXd& x) const;

private:
    void classifyColumns(int size);
    void buildSubstitution();
    bool isDeterminingRow(const constraint::GenericConstraint* constraint, int row) const;
    /// out (rows x nz) = C T and constant = C t on the columns `segments` of
    /// X, C: rows x (their total size).
    template <class Matrix>
    void mapThroughT(const Matrix& C, const std::vector<Segment>& segments, Eigen::Ref<Eigen::MatrixXd> out,
                     Eigen::Ref<Eigen::VectorXd> constant) const;
    /// visit(constraint, first_row, rows) for each block of consecutive
    /// equality (or inequality) rows that are not determining.
    template <class Visit>
    void forEachRowBlock(const std::vector<constraint::GenericConstraint*>& constraints, bool equalities,
                         Visit visit) const;
    template <class Matrix>
    void mapThroughP(const Matrix& C, const std::vector<Segment>& segments, Eigen::Ref<Eigen::MatrixXd> out,
                     Eigen::Ref<Eigen::VectorXd> offset) const;

    std::vector<Determining> determining_;
    // Per column of X: its index in z (-1 if determined), or the row of T_D.
    std::vector<int> free_index_, determined_row_;
    std::vector<int> free_columns_;
    struct Run { // consecutive columns of X, all free or all determined
        int start, size;
        bool free;
        int index; ///< in z, or in the rows of T_D
    };
    std::vector<Run> runs_;
    int nz_ = 0;
    Eigen::MatrixXd T_D_; ///< X[determined] = T_D z + t_D
    Eigen::VectorXd t_D_;
    Eigen::VectorXd x_lb_, x_ub_; ///< the variable bounds on X, intersected
    Eigen::MatrixXd B_;
    Eigen::VectorXd c_;
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
    Eigen::MatrixXd N_; ///< orthonormal basis of the null space of B
    Eigen::MatrixXd z0_column_;
    Eigen::VectorXd z0_, u_, q_workspace_, z_workspace_, residual_;
    Eigen::MatrixXd P_; ///< X = P y + p, all N rows
    Eigen::VectorXd p_;
    Eigen::MatrixXd PD_; ///< T_D N
    Eigen::MatrixXd EP_, WEP_;
    Eigen::VectorXd Ep_;
    Problem reduced_;
};

} // namespace orca::optim
