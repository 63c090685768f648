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

/// The quadratic program of one level:
///   min_x 1/2 x' H x + x' g   s.t.  lb <= x <= ub,  lbA <= A x <= ubA
/// assembled from the active tasks (H = sum w E'WE, g = sum w E'Wf, each
/// embedded in the columns of its control variable) and the active
/// constraints (bounds from those that are isBound(), rows of A from the rest).
class Problem {
public:
    /// Fills H, g, A and the bounds for a vector X of `size` entries. Allocates
    /// only when the number of variables or constraint rows changes.
    void build(int size, const std::vector<task::GenericTask*>& tasks,
               const std::vector<constraint::GenericConstraint*>& constraints);

    int getNumberOfVariables() const { return static_cast<int>(g_.size()); }
    int getNumberOfConstraints() const { return static_cast<int>(A_.rows()); }

    const Eigen::MatrixXd& getHessian() const { return H_; }
    const Eigen::VectorXd& getGradient() const { return g_; }
    const Eigen::MatrixXd& getConstraintMatrix() const { return A_; }
    const Eigen::VectorXd& getLowerBound() const { return lbA_; }
    const Eigen::VectorXd& getUpperBound() const { return ubA_; }
    const Eigen::VectorXd& getVariableLowerBound() const { return lb_; }
    const Eigen::VectorXd& getVariableUpperBound() const { return ub_; }

    /// 1/2 x' H x + x' g.
    double evaluateCost(const Eigen::VectorXd& x) const;

private:
    friend class ReducedProblem; // fills a Problem on the reduced variables
    Eigen::MatrixXd H_;
    Eigen::VectorXd g_;
    Eigen::MatrixXd A_;
    Eigen::VectorXd lbA_, ubA_, lb_, ub_;
};

} // namespace orca::optim
