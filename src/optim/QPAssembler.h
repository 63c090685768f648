#pragma once

#include <orca/formulation/BoundedRows.h>
#include <orca/formulation/WeightedRows.h>
#include <orca/optim/Problem.h>
#include <orca/optim/ReturnCode.h>

#include "optim/EqualityPartition.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace orca::optim {

class HeldLevels;

/// Turns rows into the QP a backend gets: the one class that assembles QPs.
///
/// With the reduction (the default) every equality is eliminated first:
/// 1. Substitution. Rows that determine columns of X outright
///    (BoundedRows::determined: the joint rows of the dynamics give tau_j,
///    tau_fb = 0 gives tau_fb) are solved for them: with z the other columns
///    (accelerations and wrenches),  X = T z + t.
/// 2. Variable partition. The other equalities (the floating-base rows of the
///    dynamics, contacts holding frames still, ...) read B z = c.
///    EqualityPartition picks r pivot variables among z (r, the rank of B)
///    and gives them from the others, y:  z_pivot = z0_pivot - K y; y keeps
///    its meaning from cycle to cycle.
/// 3. The QP on y: X = P y + p. A row of P is either a unit row (a variable
///    of y, where p = 0) or a dense row (a pivot or a determined column), so
///    a task's || E x + f ||^2_W becomes || (E P) y + (E p + f) ||^2_W with
///    E P a copy of E's columns on unit rows and one product on dense rows;
///    each inequality row and each bound on a dense row becomes a row on y.
///    No equality is left: dim(y) = dim(X) - (independent equalities), 32
///    instead of 88 for Talos on two contacts. A soft constraint's rows stay
///    out of B: mapped to y like the inequalities, they go to the cost or get
///    their slacks, after y.
/// Without it, P = I: the QP is on X (then the slacks) with its equalities
/// as rows; that is the reference the tests compare the reduced QP with.
/// Either way recover() maps the QP's solution back to the full X.
///
/// A lower level of a cascade keeps the first level's variables,
/// inequalities and bounds, takes its own cost on them
/// (buildLowerLevelCost), and holds the levels above at their optimum
/// (HeldLevels; eliminated by LowerLevelElimination for a backend).
class QPAssembler {
public:
    void setReduction(bool reduce) { reduce_ = reduce; }
    bool reduction() const { return reduce_; }

    /// The QP of the first (or only) level on X of `size` entries: the cost
    /// of `cost`, every constraint of `constraints`. PrimalInfeasible when
    /// bounds cross or the equalities contradict each other, InvalidInput
    /// when determined rows are not the identity on their columns (error()
    /// says which). Allocates only when sizes change.
    ReturnCode build(int size, const std::vector<WeightedRows>& cost, const std::vector<BoundedRows>& constraints)
    {
        return build(size, nullptr, cost, constraints);
    }
    /// The first level of a cascade: the cost of `shared` and `cost`, where
    /// `shared` is the part every level of the cascade has (the
    /// regularisation, whose weight reaches every dense row of P): its
    /// Hessian and gradient on y, made once, are kept for the lower levels.
    ReturnCode build(int size, const std::vector<WeightedRows>& shared, const std::vector<WeightedRows>& cost,
                     const std::vector<BoundedRows>& constraints)
    {
        return build(size, &shared, cost, constraints);
    }
    const Problem& problem() const { return qp_; }
    /// With no variable left (the equalities determine X): whether the
    /// inequalities hold at X = p.
    ReturnCode checkDeterminedSolution() const;
    /// X = P y + p (y: the solution of problem(), its slacks left out).
    void recover(const Eigen::VectorXd& y, Eigen::VectorXd& x) const;

    /// The cost of a level below the first of a cascade, on problem()'s
    /// variables v (y, then the slacks), after the first level's
    /// build(size, shared, cost, constraints): that of `cost` and the first
    /// level's `shared`. The slacks, which every lower level holds
    /// (HeldLevels::holdSlacks), get a unit cost that changes nothing there
    /// and keeps H positive definite. InvalidInput without a shared cost.
    ReturnCode buildLowerLevelCost(const std::vector<WeightedRows>& cost, Eigen::MatrixXd& H, Eigen::VectorXd& g);

    /// out = W^1/2 E P for `task` (on y) from the rows sqrt(w W) E P that
    /// the cost added last made for it, without mapping E again (the level
    /// below holds them); false, out untouched, if it made none (a task of
    /// weight 0, or whose E is the identity, has none of its own).
    bool weightedRowsOf(const WeightedRows& task, Eigen::Ref<Eigen::MatrixXd> out) const;

    /// out = C P and offset = C p for a matrix C on the columns `columns` of
    /// X: its rows on problem()'s y.
    void mapToVariables(const Eigen::MatrixXd& C, const std::vector<Segment>& columns, Eigen::Ref<Eigen::MatrixXd> out,
                        Eigen::Ref<Eigen::VectorXd> offset) const;
    /// Why the last build returned InvalidInput.
    const std::string& error() const { return error_; }

private:
    /// build(), with or without a shared part of the cost.
    ReturnCode build(int size, const std::vector<WeightedRows>* shared, const std::vector<WeightedRows>& cost,
                     const std::vector<BoundedRows>& constraints);

    /// Consecutive columns of X mapped alike, to consecutive indices: copied
    /// (to columns of z, or of y) or multiplied (by rows of T, or of P).
    struct Run {
        int start, size;
        bool copied;
        int index;
    };
    static void appendColumn(std::vector<Run>& runs, int column, bool copied, int index);
    /// Rows [first, end) of a constraint.
    struct RowRange {
        int first, end;
        bool contains(int row) const { return row >= first && row < end; }
    };

    /// This cycle's determined blocks; true when they changed.
    bool gatherDetermined(const std::vector<BoundedRows>& constraints);
    void classifyColumns(int size);
    /// Step 1: the determined columns' rows of T and t. InvalidInput when a
    /// block is not the identity on its columns, or involves another
    /// determined column (checked when the blocks or their columns change).
    ReturnCode buildSubstitution();
    /// InvalidInput, and error() saying why: the block is not the identity
    /// on its columns, or involves a column another block gives.
    ReturnCode notDetermining(const BoundedRows& block);
    ReturnCode involvesDetermined(const BoundedRows& block, int column);
    RowRange determinedRows(const math::ConstraintFunction* function) const;
    /// out (rows x nz, zero on entry) += C T and constant = C t on the
    /// columns `columns` of X, C: rows x (their total size).
    template <class Matrix>
    void mapThroughT(const Matrix& C, const std::vector<Segment>& columns, Eigen::Ref<Eigen::MatrixXd> out,
                     Eigen::Ref<Eigen::VectorXd> constant) const;
    /// visit(rows, first_row, count) for each block of consecutive rows of
    /// one hard general constraint, none determined, that are all equalities
    /// (or all inequalities, or, with `all`, any).
    template <class Visit>
    void forEachRowBlock(const std::vector<BoundedRows>& constraints, bool equalities, bool all, Visit visit) const;
    /// Step 3: the rows of P and p, and the runs of X's columns.
    void buildP(int size);
    /// out = C P and offset = C p on the columns `columns` of X (out: any
    /// dense block of the right size, written through).
    template <class Matrix, class Out>
    void mapThroughP(const Matrix& C, const std::vector<Segment>& columns, const Eigen::MatrixBase<Out>& out,
                     Eigen::Ref<Eigen::VectorXd> offset) const;
    /// Adds the cost of `cost` on y (then the slacks, at no cost) to H and g
    /// (of those sizes already): H += sum w (EP)' W EP,
    /// g += sum w (EP)' W (Ep + f), a task's correction included
    /// (addCorrection). The rows of R it leaves in cost_rows_ are those of
    /// the last `cost` added. Allocates only when sizes grow.
    void addCost(const std::vector<WeightedRows>& cost, Eigen::MatrixXd& H, Eigen::VectorXd& g);
    /// H += w P_S' W P_S, g += w P_S' W (p_S + f), with S the columns of a
    /// task whose E is the identity: directly on unit rows of P, through
    /// dense_weight_ and dense_target_ on dense ones.
    void addIdentityTask(double w, const Eigen::VectorXd& W, const Eigen::VectorXd& f,
                         const std::vector<Segment>& columns, Eigen::MatrixXd& H, Eigen::VectorXd& g);
    /// The part of an identity task's low-rank correction (its weight w, its
    /// W and f on the columns `columns`): its terms on g, and on H as k rows
    /// of R from `first_row` less the Gram of k rows of subtracted_rows_
    /// from `first_subtracted`. Returns k.
    int addCorrection(double w, const Eigen::VectorXd& W, const Eigen::VectorXd& f,
                      const std::vector<Segment>& columns, const LowRankCorrection& correction, int first_row,
                      int first_subtracted, Eigen::VectorXd& g);
    /// InvalidInput, and error() saying which and why, for a correction that
    /// cannot be read (WeightedRows::correction) on X of `size` entries.
    ReturnCode checkCorrections(const std::vector<WeightedRows>& cost, int size);
    /// The identity tasks' part on dense rows: g, and their weighted rows in
    /// cost_rows_ from `first_row`; returns how many.
    int addDenseRows(int first_row, Eigen::VectorXd& g);
    /// One soft constraint of weight w whose C x reads M y + o: an equality
    /// row i adds 1/2 w (M_i y + o_i - b_i)^2 to the cost; an inequality row
    /// becomes row `row` of A,  lb_i - o_i <= M_i y - t / sqrt(w) <= ub_i - o_i,
    /// with t the variable `slack` costing 1/2 t^2: the slack s = t / sqrt(w)
    /// costs 1/2 w s^2, and H keeps a unit entry where w (up to 1e6 or more)
    /// would worsen its conditioning. Advances row and slack.
    void addSoftRows(double w, const Eigen::Ref<const Eigen::MatrixXd>& M, const Eigen::Ref<const Eigen::VectorXd>& o,
                     const math::ConstraintFunction& function, int& row, int& slack);

    bool reduce_ = true;
    std::string error_;

    std::vector<BoundedRows> determined_; ///< the hard rows that declare determined columns
    // Per column of X: its index in z (-1 if determined), or its row of T.
    std::vector<int> z_index_, determined_row_;
    std::vector<Run> z_runs_; ///< X = T z + t, run by run
    int nz_ = 0;
    int classified_size_ = -1; ///< the size of X classifyColumns last saw
    Eigen::MatrixXd substitution_; ///< T on the determined columns: X[determined] = T z + t
    Eigen::VectorXd substitution_offset_; ///< t there
    std::vector<char> constant_row_; ///< per row of substitution_: structurally zero (X there is t)
    std::vector<std::vector<Segment>> substitution_columns_; ///< the columns it was last written on, per block
    bool determined_checked_ = false; ///< the blocks were found to determine their columns
    Eigen::VectorXd column_lower_, column_upper_; ///< the variable bounds on X, intersected
    Eigen::MatrixXd equalities_; ///< B: the remaining equalities B z = c
    Eigen::VectorXd equality_targets_; ///< c

    EqualityPartition partition_; ///< of z: its pivots and y

    // X = P y + p: per column of X, its index in y (a unit row of P), or its
    // dense row: the pivots' first (in the partition's order), then the
    // determined columns' (in T's).
    std::vector<int> unit_index_, dense_row_;
    bool p_layout_stale_ = true; ///< the partition or the classification changed
    std::vector<Run> y_runs_;
    Eigen::MatrixXd substitution_pivots_, substitution_pivots_left_; ///< T's pivot columns, times K's left factor
    /// P's dense rows, row-major: tasks and constraints add its rows (mapThroughP).
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> dense_rows_;
    Eigen::VectorXd dense_offset_; ///< p on the dense rows
    Eigen::VectorXd offset_;       ///< p on every column of X
    mutable Eigen::VectorXd x_dense_;

    /// R, the tasks' weighted rows on y (and the corrections' added rows),
    /// H = R' R less the corrections' subtracted Gram: row-major, so that a
    /// task's rows are written contiguously (mapThroughP) and H is made from
    /// consecutive entries of each row (math::addGram).
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cost_rows_;
    Eigen::VectorXd task_offsets_;  ///< E p + f of the tasks' rows, at their rows of R
    /// Per task that has rows in R, the last addCost's: which, and where.
    struct TaskRows {
        const math::WeightedEuclidianNormFunction* function;
        const std::vector<Segment>* columns;
        int first, rows;
    };
    std::vector<TaskRows> task_rows_;
    Eigen::MatrixXd soft_rows_;     ///< a soft constraint's C P
    Eigen::VectorXd soft_offset_;   ///< and its C p
    // An identity task's low-rank correction (addCorrection): U = B P and
    // V = K'W S P, their offsets, K'W, G = K'W K, and the rows whose Gram
    // H loses.
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> correction_rows_, subtracted_rows_;
    Eigen::VectorXd correction_offsets_;
    Eigen::MatrixXd weighted_correction_, correction_gram_;
    std::vector<Segment> correction_columns_;
    Eigen::VectorXd dense_weight_, dense_target_; ///< per dense row of P: sum of w W, of w W f
    bool dense_weighted_ = false;                 ///< whether any has a weight
    mutable Eigen::MatrixXd gathered_; ///< mapThroughP's columns of C on dense rows of P
    mutable Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_block_; ///< and its rows
    Problem qp_;

    Eigen::MatrixXd shared_hessian_; ///< the cascade's shared cost, this cycle's
    Eigen::VectorXd shared_gradient_;
    bool shared_cost_built_ = false; ///< by the last build()
};

} // namespace orca::optim
