#pragma once

#include <orca/constraint/GenericConstraint.h>

#include <Eigen/Core>

#include <memory>

namespace orca::task {
class GenericTask;
}

namespace orca::optim {

/// What a solved priority level leaves to the levels below it
/// (MultiLevelWeighted on the full problem; on the reduced one, HeldOptimum
/// holds the same rows on the reduced variables): a constraint holding one
/// of its objects at the value it has at the last level's solution x*, on
/// the object's columns.
/// - a task:  W^1/2 E x = W^1/2 E x*  (its residual stays what it was; rows
///   of weight 0, outside a selection, hold nothing);
/// - a soft constraint, its slack fixed:  lb + s* <= C x <= ub + s*, with
///   s* its violation at x* (0 where it held).
/// Every level's equalities are taken at the same x*, which satisfies them
/// all: a level's problem is feasible by construction, whatever the solver's
/// tolerance left in the levels above.
class LevelOptimum : public constraint::GenericConstraint {
public:
    explicit LevelOptimum(const task::GenericTask& task);
    explicit LevelOptimum(const constraint::GenericConstraint& soft_constraint);

    /// Takes the object's columns in X (after the layout of X changed).
    void follow(std::shared_ptr<const ControlVariableMapping> mapping);
    /// The constraint at x* (the full X). No allocation.
    void holdAt(const Eigen::VectorXd& x);
    const common::TaskBase& held() const { return held_; }

protected:
    void onResize() override;
    void onUpdateConstraintFunction(double, double) override {}

private:
    const common::TaskBase& held_;
    const task::GenericTask* task_ = nullptr;
    const constraint::GenericConstraint* constraint_ = nullptr;
    Eigen::VectorXd value_;
};

} // namespace orca::optim
