#pragma once

#include <orca/optim/ControlVariableMapping.h>
#include <orca/optim/Problem.h>
#include <orca/optim/ReturnCode.h>

#include "optim/EqualityPartition.h"

#include <Eigen/Core>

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
/// 2. Variable partition. The other equalities (the floating-base rows of the
///    dynamics, contacts holding frames still, ...) read B z = c on z.
///    EqualityPartition picks r pivot variables among z (r, the rank of B)
///    and gives them from the others, y:  z_pivot = z0_pivot - K y,
///    so z = z0 + N y with N = [-K; I] (rows in the order of z) and
///    z0 = [z0_pivot; 0]; y keeps its meaning from cycle to cycle.
/// 3. The QP on y: X = P y + p, P = T N, p = T z0 + t. A row of P is either
///    a unit row (a variable of y, with p = 0) or a dense row (a pivot or a
///    determined variable), so that a task's ||E x + f||^2_W becomes
///    ||(E P) y + (E p + f)||^2_W with E P a copy of E's columns on the
///    first kind and one product on the second; each inequality row and each
///    variable bound becomes a row on y. No equality is left, and the solver
///    works on dim(y) = dim(X) - (number of independent equalities)
///    variables (32 instead of 88 for Talos on two contacts).
///    A soft constraint's rows stay out of B: mapped to y like the
///    inequalities, they go to the cost or get their slacks (Problem).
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

    /// The blocks eliminated explicitly, at most one per constraint; their
    /// constraints must be active.
    void setDetermining(std::vector<Determining> determining)
    {
        determining_ = std::move(determining);
        classified_size_ = -1;
    }
    const std::vector<Determining>& getDetermining() const { return determining_; }

    /// Builds the reduced problem from the active tasks and constraints.
    /// Returns PrimalInfeasible when the remaining equalities contradict each
    /// other. Allocates only when sizes change.
    ReturnCode build(int size, const std::vector<task::GenericTask*>& tasks,
                     const std::vector<constraint::GenericConstraint*>& constraints);
    const Problem& problem() const { return reduced_; }
    /// With no variable left (the equalities determine X): whether the
    /// inequalities hold at X = p.
    ReturnCode checkDeterminedSolution() const;
    /// X = P y + p (y: the solution of problem(), its slacks left out).
    void recover(const Eigen::VectorXd& y, Eigen::VectorXd& x) const;

    /// The cost of `tasks` on problem()'s variables (y, then the slacks, at
    /// no cost): H = sum w (EP)' W EP, g = sum w (EP)' W (Ep + f). build()
    /// makes problem()'s with it; a lower priority level makes its own on the
    /// same variables (LevelReduction). Allocates only when sizes grow.
    void buildCost(const std::vector<task::GenericTask*>& tasks, Eigen::MatrixXd& H, Eigen::VectorXd& g);
    /// out = C P and offset = C p for a matrix C on the columns `segments` of
    /// X: its rows on problem()'s y.
    void mapToReduced(const Eigen::MatrixXd& C, const std::vector<Segment>& segments,
                      Eigen::Ref<Eigen::MatrixXd> out, Eigen::Ref<Eigen::VectorXd> offset) const;

private:
    /// Consecutive columns of X mapped alike, to consecutive indices: copied
    /// (to columns of z, or of y) or multiplied (by rows of T_D, or of P_dense_).
    struct Run {
        int start, size;
        bool copied;
        int index;
    };
    static void appendColumn(std::vector<Run>& runs, int column, bool copied, int index);

    void classifyColumns(int size);
    void buildSubstitution();
    /// Rows [first, end) of a constraint.
    struct RowRange {
        int first, end;
        bool contains(int row) const { return row >= first && row < end; }
    };
    /// The determining rows of `constraint` (none if it has no block).
    RowRange determiningRows(const constraint::GenericConstraint* constraint) const;
    /// out (rows x nz, zero on entry) += C T and constant = C t on the
    /// columns `segments` of X, C: rows x (their total size).
    template <class Matrix>
    void mapThroughT(const Matrix& C, const std::vector<Segment>& segments, Eigen::Ref<Eigen::MatrixXd> out,
                     Eigen::Ref<Eigen::VectorXd> constant) const;
    /// visit(constraint, first_row, rows) for each block of consecutive
    /// equality (or inequality) rows that are not determining.
    template <class Visit>
    void forEachRowBlock(const std::vector<constraint::GenericConstraint*>& constraints, bool equalities,
                         Visit visit) const;
    /// Step 3: the rows of P and p, and the runs of X's columns.
    void buildP(int size);
    /// out = C P and offset = C p on the columns `segments` of X (out: any
    /// dense block of the right size, written through).
    template <class Matrix, class Out>
    void mapThroughP(const Matrix& C, const std::vector<Segment>& segments, const Eigen::MatrixBase<Out>& out,
                     Eigen::Ref<Eigen::VectorXd> offset) const;
    /// H += w P_S' W P_S, g += w P_S' W (p_S + f), with S the columns of X
    /// of `segments` (a task whose E is the identity): directly on unit rows
    /// of P, through dense_weight_ and dense_target_ on dense ones.
    void addIdentityTask(double w, const Eigen::VectorXd& W, const Eigen::VectorXd& f,
                         const std::vector<Segment>& segments, Eigen::MatrixXd& H, Eigen::VectorXd& g);
    /// The identity tasks' part on dense rows: g, and their weighted rows in
    /// R from `first_row`; returns how many.
    int addDenseRows(int first_row, Eigen::VectorXd& g);

    std::vector<Determining> determining_;
    // Per column of X: its index in z (-1 if determined), or the row of T_D.
    std::vector<int> free_index_, determined_row_;
    std::vector<Run> t_runs_; ///< X = T z + t, run by run
    int nz_ = 0;
    Eigen::MatrixXd T_D_; ///< X[determined] = T_D z + t_D
    Eigen::VectorXd t_D_;
    std::vector<char> constant_row_; ///< per row of T_D: structurally zero (X there is t_D)
    std::vector<std::vector<Segment>> substitution_segments_; ///< the columns T_D was last written on
    Eigen::VectorXd x_lb_, x_ub_; ///< the variable bounds on X, intersected
    Eigen::MatrixXd B_;
    Eigen::VectorXd c_;

    EqualityPartition partition_; ///< of z: its pivots and y

    // X = P y + p: per column of X, its index in y (unit row) or its row of
    // the dense rows P_dense_, p_dense_: the pivots' (in the order of the
    // partition's pivots), then the determined columns' (those of T_D).
    std::vector<int> unit_index_, dense_row_;
    int classified_size_ = -1;    ///< the size of X classifyColumns last saw
    bool p_layout_stale_ = true;  ///< the partition or the classification changed
    std::vector<Run> runs_;
    Eigen::MatrixXd T_D_pivot_, T_D_pivot_left_;
    /// Row-major: tasks and constraints add its rows (mapThroughP).
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> P_dense_;
    Eigen::VectorXd p_dense_, p_;
    mutable Eigen::VectorXd x_dense_;

    /// The tasks' weighted rows on y, H = R' R: row-major, so that a task's
    /// rows are written contiguously (mapThroughP) and H is made from
    /// consecutive entries of each row (math::addGram).
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> R_;
    Eigen::MatrixXd SP_;
    Eigen::VectorXd Ep_, Sp_;
    Eigen::VectorXd dense_weight_, dense_target_; ///< per dense row of P: sum of w W, of w W f
    mutable Eigen::MatrixXd gather_; ///< mapThroughP's columns of C on dense rows of P
    mutable Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows_; ///< and its rows
    Problem reduced_;
};

} // namespace orca::optim
