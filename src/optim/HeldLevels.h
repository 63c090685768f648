#pragma once

#include <orca/formulation/BoundedRows.h>
#include <orca/formulation/WeightedRows.h>

#include <Eigen/Core>

#include <vector>

namespace orca::optim {

class QPAssembler;

/// What the levels of a cascade solved so far leave to the ones below: the
/// equalities  G v = h  on the first level's QP variables v (y, then the
/// slacks), taken at the last level's solution v*, so that h = G v*:
/// - a task, its residual  W^1/2 E P v  (rows of weight 0 hold nothing);
/// - a soft constraint, its slack: the slack variable of an inequality row,
///   and C P v for an equality row (which has no slack, only a cost).
/// Every level's rows are taken at the same v*, which satisfies them all: a
/// level's problem is feasible by construction, whatever the solver's
/// tolerance left in the levels above.
class HeldLevels {
public:
    /// Nothing held, on v of `variables` entries (a new cycle).
    void clear(int variables);
    /// Holds the residuals of `tasks` (their rows on v, through `first`:
    /// those its last cost made, when it made them, else mapped again).
    void holdTasks(const QPAssembler& first, const std::vector<WeightedRows>& tasks);
    /// Holds the slacks of the soft ones among `constraints`, in the order
    /// the assembler gave them their variables (after y).
    void holdSlacks(const QPAssembler& first, const std::vector<BoundedRows>& constraints);
    /// h = G v: everything held takes its value at v.
    void takeValuesAt(const Eigen::VectorXd& v);

    Eigen::Block<const Eigen::MatrixXd> G() const { return G_.topRows(rows_); }
    Eigen::VectorBlock<const Eigen::VectorXd> h() const { return h_.head(rows_); }

private:
    /// `rows` more rows of G, zero. Grows G's capacity only when needed, so
    /// that a cycle like the last one does not allocate.
    Eigen::Block<Eigen::MatrixXd> appendRows(int rows);

    Eigen::MatrixXd G_;
    Eigen::VectorXd h_, offset_;
    int rows_ = 0;
};

} // namespace orca::optim
