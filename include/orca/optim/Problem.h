#pragma once

#include <Eigen/Core>

#include <vector>

namespace orca::task {
class GenericTask;
}
namespace orca::constraint {
class GenericConstraint;
}
namespace orca::math {
class ConstraintFunction;
}

namespace orca::optim {

/// The quadratic program of one level:
///   min_x 1/2 x' H x + x' g   s.t.  lb <= x <= ub,  lbA <= A x <= ubA
/// assembled from the active tasks (H = sum w E'WE, g = sum w E'Wf, each
/// embedded in the columns of its control variable) and the active
/// constraints (bounds from those that are isBound(), rows of A from the rest).
/// The soft constraints (GenericConstraint::makeSoft) add their equality rows
/// to the cost and one slack variable per inequality row: x = [X ; s].
class Problem {
public:
    /// Fills H, g, A and the bounds for a vector X of `size` entries. Allocates
    /// only when the number of variables or constraint rows changes.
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
    friend class ReducedProblem; // fills a Problem on the reduced variables
    friend class LevelReduction; // and one on a lower level's

    /// The inequality rows of the soft constraints: one slack variable each.
    static int countSlackVariables(const std::vector<constraint::GenericConstraint*>& constraints);
    /// One soft constraint of weight w whose C x reads M v + o on the first
    /// M.cols() variables v: an equality row i adds 1/2 w (M_i v + o_i - b_i)^2
    /// to the cost; an inequality row becomes row `row` of A,
    ///   lb_i - o_i <= M_i v - t / sqrt(w) <= ub_i - o_i,
    /// with t the variable `slack` costing 1/2 t^2: the slack s = t / sqrt(w)
    /// costs 1/2 w s^2, and H keeps a unit entry where w (up to 1e6 or more)
    /// would worsen its conditioning for the solver. Advances row and slack.
    void addSoftRows(double w, const Eigen::Ref<const Eigen::MatrixXd>& M, const Eigen::Ref<const Eigen::VectorXd>& o,
                     const math::ConstraintFunction& function, int& row, int& slack);

    Eigen::MatrixXd H_;
    Eigen::VectorXd g_;
    Eigen::MatrixXd A_;
    Eigen::VectorXd lbA_, ubA_, lb_, ub_;
    int slacks_ = 0;
    Eigen::MatrixXd soft_rows_; ///< a soft constraint's C embedded in X's columns
    Eigen::VectorXd soft_offset_; ///< zero: X's columns are the variables
};

} // namespace orca::optim
