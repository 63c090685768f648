#pragma once

#include <orca/common/TaskBase.h>
#include <orca/math/ConstraintFunction.h>

#include <Eigen/Core>

namespace orca::constraint {

/// A constraint is the double-bounded linear function  lb <= C x <= ub  on its
/// control variable x (an equality where lb == ub). The problem embeds C in
/// X's columns; a constraint whose C is the identity (isBound()) goes to the
/// QP's variable bounds instead of its general rows.
///
/// To write a constraint, derive from it, size C and the bounds in onResize()
/// through constraintFunction().resize(rows, getVariableSize()) and fill them
/// in onUpdateConstraintFunction().
class GenericConstraint : public common::TaskBase {
public:
    GenericConstraint(std::string name, optim::ControlVariable variable);

    const Eigen::MatrixXd& getConstraintMatrix() const { return function_.C(); }
    const Eigen::VectorXd& getLowerBound() const { return function_.lowerBound(); }
    const Eigen::VectorXd& getUpperBound() const { return function_.upperBound(); }
    const math::ConstraintFunction& getConstraintFunction() const { return function_; }

    /// True when C is the identity on the control variable.
    virtual bool isBound() const { return false; }

protected:
    math::ConstraintFunction& constraintFunction() { return function_; }
    virtual void onUpdateConstraintFunction(double current_time, double dt) = 0;

private:
    void onUpdate(double current_time, double dt) final;

    math::ConstraintFunction function_;
};

} // namespace orca::constraint
