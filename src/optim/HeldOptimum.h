#pragma once

#include <Eigen/Core>

#include <vector>

namespace orca::constraint {
class GenericConstraint;
}
namespace orca::task {
class GenericTask;
}

namespace orca::optim {

class ReducedProblem;

/// What the levels solved so far leave to the ones below, on the first
/// level's reduced variables v (MultiLevelWeighted on the reduced problem):
/// - a task, its residual:  W^1/2 E P v  held (rows of weight 0 hold nothing);
/// - a soft constraint, its slack: the slack variable of an inequality row,
///   and C P v for an equality row (which has no slack, only a cost);
/// all at the last level's solution v*:  G v = G v* = h. The same as the
/// LevelOptimum constraints of the full problem, mapped once through the
/// first level's X = P v + p (the constant p cancels on both sides).
class HeldOptimum {
public:
    /// No rows held, on v of `variables` entries (a new cycle).
    void clear(int variables);
    /// Holds the residuals of `tasks` (their rows in G).
    void holdTasks(const ReducedProblem& first, const std::vector<task::GenericTask*>& tasks,
                   const task::GenericTask* except);
    /// Holds the slacks of the soft ones among `constraints`, in the order
    /// ReducedProblem gave them their variables (after y).
    void holdSlacks(const ReducedProblem& first, const std::vector<constraint::GenericConstraint*>& constraints);
    /// h = G v: everything held takes its value at v.
    void holdAt(const Eigen::VectorXd& v);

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
