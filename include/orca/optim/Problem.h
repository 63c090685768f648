#pragma once

#include <Eigen/Core>

#include <vector>

namespace orca::task {
class GenericTask;
}
namespace orca::constraint {
class GenericConstraint;
}

namespace orca::optim {

/// A quadratic program as a backend gets it:
///   min_x 1/2 x' H x + x' g   s.t.  lb <= x <= ub,  lbA <= A x <= ubA
/// (an equality where lbA == ubA). The controller's QPs are made by its
/// assembler (src/optim/QPAssembler.h): on X = [X ; s], with one slack
/// variable s per inequality row of a soft constraint, or on the reduced
/// variables.
class Problem {
public:
    /// The QP on X of `size` entries from tasks and constraints already
    /// updated (the controller's getProblem()): H = sum w E'WE, g = sum w E'Wf,
    /// each embedded in the columns of its control variable; bounds from the
    /// constraints that are isBound(), intersected, rows of A from the rest.
    /// Allocates.
    void build(int size, const std::vector<task::GenericTask*>& tasks,
               const std::vector<constraint::GenericConstraint*>& constraints);

    int getNumberOfVariables() const { return static_cast<int>(g_.size()); }
    int getNumberOfConstraints() const { return static_cast<int>(A_.rows()); }
    /// The slack variables of the soft constraints, the last entries of x.
    int getNumberOfSlackVariables() const { return slacks_; }

    const Eigen::MatrixXd& getHessian() const { return H_; }
    const Eigen::VectorXd& getGradient() const { return g_; }
    const Eigen::MatrixXd& getConstraintMatrix() const { return A_; }
    const Eigen::VectorXd& getLowerBound() const { return lbA_; }
    const Eigen::VectorXd& getUpperBound() const { return ubA_; }
    const Eigen::VectorXd& getVariableLowerBound() const { return lb_; }
    const Eigen::VectorXd& getVariableUpperBound() const { return ub_; }

    /// H, g and A finite, and no bound NaN (bounds may be infinite).
    bool isFinite() const;

    /// 1/2 x' H x + x' g.
    double evaluateCost(const Eigen::VectorXd& x) const;

private:
    friend class QPAssembler;           // fills the QP of a level
    friend class LowerLevelElimination; // and, through it, a lower level's

    Eigen::MatrixXd H_;
    Eigen::VectorXd g_;
    Eigen::MatrixXd A_;
    Eigen::VectorXd lbA_, ubA_, lb_, ub_;
    int slacks_ = 0;
};

} // namespace orca::optim
