#pragma once

#include <orca/formulation/BoundedRows.h>
#include <orca/math/ConstraintFunction.h>
#include <orca/task/TaskBase.h>

#include <Eigen/Core>

namespace orca::constraint {

/// A constraint is the double-bounded linear function  lb <= C x <= ub  on its
/// control variable x (an equality where lb == ub). The problem embeds C in
/// X's columns; a constraint whose C is the identity (isBound()) goes to the
/// QP's variable bounds instead of its general rows.
///
/// Soft constraints. makeSoft(w) lets the constraint be violated, at a price,
/// so that the QP stays feasible where the physics may not allow it (joint
/// limits the torque limits cannot hold, a contact that must slip):
///   - an inequality row becomes  lb_i <= C_i x - s_i <= ub_i  with a slack
///     variable s_i added to the QP (after X) and the cost 1/2 w s_i^2;
///   - an equality row becomes the cost 1/2 w (C_i x - b_i)^2, which is the
///     same with its slack eliminated.
/// w is a task weight on the violation: with tasks of weight about 1, a w of
/// 1e3 to 1e6 keeps the violation small where the constraint can hold and
/// lets it go where it cannot. The QP grows by one variable per soft
/// inequality row, and a soft bound turns into general rows: both cost
/// solver time. getViolation() says by how much the last solution violated it.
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
    /// The rows of C that give some columns of X outright (see
    /// optim::DeterminedColumns); none by default. The reduction substitutes
    /// them, after checking that C is the identity there.
    virtual optim::DeterminedColumns determinedColumns() const { return {}; }
    /// This cycle's rows for the problem: C and its bounds on the
    /// constraint's columns, and what they determine.
    optim::BoundedRows rows() const
    {
        return {&function_, &getSegments(), isBound(), soft_weight_, determinedColumns(), &getName()};
    }

    /// Makes the constraint soft with the weight w (finite, > 0), or hard
    /// again. Throws orca::Error for a bad weight or a constraint that must
    /// stay hard (the equation of motion).
    void makeSoft(double weight);
    void makeHard() { soft_weight_ = 0.0; }
    bool isSoft() const { return soft_weight_ > 0.0; }
    /// 0 for a hard constraint.
    double getSoftWeight() const { return soft_weight_; }
    /// False for the constraints that define the problem (the dynamics).
    virtual bool canBeSoft() const { return true; }

    /// How far C x of the last solution lies outside [lb, ub], row by row:
    /// C x - ub above, C x - lb below, 0 inside. Kept up to date by the
    /// controller for soft constraints (a hard one holds within the solver's
    /// tolerance); empty until then.
    const Eigen::VectorXd& getViolation() const { return violation_; }
    /// Computes getViolation() at the full vector X (no allocation once sized).
    void updateViolation(const Eigen::VectorXd& x);

protected:
    math::ConstraintFunction& constraintFunction() { return function_; }
    virtual void onUpdateConstraintFunction(double current_time, double dt) = 0;

private:
    void onUpdate(double current_time, double dt) final;

    math::ConstraintFunction function_;
    double soft_weight_ = 0.0;
    Eigen::VectorXd variable_value_, violation_;
};

} // namespace orca::constraint
