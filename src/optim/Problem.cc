#include <orca/constraint/GenericConstraint.h>
#include <orca/math/ConstraintFunction.h>
#include <orca/optim/Problem.h>
#include <orca/task/GenericTask.h>

#include <cmath>
#include <limits>

namespace orca::optim {

void Problem::build(int size, const std::vector<task::GenericTask*>& tasks,
                    const std::vector<constraint::GenericConstraint*>& constraints)
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    slacks_ = countSlackVariables(constraints);
    int rows = slacks_;
    for (const auto* constraint : constraints)
        if (!constraint->isBound() && !constraint->isSoft())
            rows += constraint->getConstraintFunction().rows();

    const int variables = size + slacks_;
    H_.setZero(variables, variables);
    g_.setZero(variables);
    A_.setZero(rows, variables);
    lbA_.resize(rows);
    ubA_.resize(rows);
    lb_.setConstant(variables, -inf);
    ub_.setConstant(variables, inf);

    for (const auto* task : tasks) {
        const double w = task->getEffectiveWeight();
        if (w == 0.0)
            continue;
        const auto& Q = task->getEuclidianNorm().getHessian();
        const auto& q = task->getEuclidianNorm().getGradient();
        const auto& segments = task->getSegments();
        int row_offset = 0;
        for (const auto& row_segment : segments) {
            g_.segment(row_segment.start, row_segment.size) += w * q.segment(row_offset, row_segment.size);
            int col_offset = 0;
            for (const auto& col_segment : segments) {
                H_.block(row_segment.start, col_segment.start, row_segment.size, col_segment.size) +=
                    w * Q.block(row_offset, col_offset, row_segment.size, col_segment.size);
                col_offset += col_segment.size;
            }
            row_offset += row_segment.size;
        }
    }

    int row = 0, slack = size;
    for (const auto* constraint : constraints) {
        const auto& function = constraint->getConstraintFunction();
        if (constraint->isSoft()) {
            soft_rows_.setZero(function.rows(), size);
            soft_offset_.setZero(function.rows());
            int offset = 0;
            for (const auto& segment : constraint->getSegments()) {
                soft_rows_.middleCols(segment.start, segment.size) = function.C().middleCols(offset, segment.size);
                offset += segment.size;
            }
            addSoftRows(constraint->getSoftWeight(), soft_rows_, soft_offset_, function, row, slack);
            continue;
        }
        int offset = 0;
        for (const auto& segment : constraint->getSegments()) {
            if (constraint->isBound()) {
                // C is the identity: the bounds of several constraints on the
                // same variable intersect.
                lb_.segment(segment.start, segment.size) =
                    lb_.segment(segment.start, segment.size).cwiseMax(function.lowerBound().segment(offset, segment.size));
                ub_.segment(segment.start, segment.size) =
                    ub_.segment(segment.start, segment.size).cwiseMin(function.upperBound().segment(offset, segment.size));
            } else {
                A_.block(row, segment.start, function.rows(), segment.size) = function.C().middleCols(offset, segment.size);
            }
            offset += segment.size;
        }
        if (!constraint->isBound()) {
            lbA_.segment(row, function.rows()) = function.lowerBound();
            ubA_.segment(row, function.rows()) = function.upperBound();
            row += function.rows();
        }
    }
}

int Problem::countSlackVariables(const std::vector<constraint::GenericConstraint*>& constraints)
{
    int slacks = 0;
    for (const auto* constraint : constraints) {
        if (!constraint->isSoft())
            continue;
        const auto& function = constraint->getConstraintFunction();
        slacks += static_cast<int>((function.lowerBound().array() != function.upperBound().array()).count());
    }
    return slacks;
}

void Problem::addSoftRows(double w, const Eigen::Ref<const Eigen::MatrixXd>& M,
                          const Eigen::Ref<const Eigen::VectorXd>& o, const math::ConstraintFunction& function,
                          int& row, int& slack)
{
    const int n = static_cast<int>(M.cols());
    for (int i = 0; i < function.rows(); ++i) {
        const double lower = function.lowerBound()[i], upper = function.upperBound()[i];
        if (lower == upper) {
            // 1/2 w (m' v + o - b)^2: H += w m m', g += w m (o - b).
            H_.topLeftCorner(n, n).noalias() += w * M.row(i).transpose() * M.row(i);
            g_.head(n) += w * (o[i] - lower) * M.row(i).transpose();
            continue;
        }
        A_.row(row).head(n) = M.row(i);
        A_.row(row).tail(A_.cols() - n).setZero();
        A_(row, slack) = -1.0 / std::sqrt(w);
        lbA_[row] = lower - o[i];
        ubA_[row] = upper - o[i];
        H_(slack, slack) = 1.0;
        ++row;
        ++slack;
    }
}

namespace {
/// Whether every entry is finite: x * 0 is 0 for a finite x and NaN for an
/// infinite or NaN one, and a sum is a vectorised reduction (Eigen's
/// allFinite() tests entry by entry).
template <class Derived>
bool allFinite(const Eigen::DenseBase<Derived>& m)
{
    return (m.derived().array() * 0.0).sum() == 0.0;
}
} // namespace

bool Problem::isFinite() const
{
    // Bounds may be infinite (absent), never NaN.
    return allFinite(H_) && allFinite(g_) && allFinite(A_) && !lbA_.hasNaN() && !ubA_.hasNaN() && !lb_.hasNaN() &&
           !ub_.hasNaN();
}

double Problem::evaluateCost(const Eigen::VectorXd& x) const
{
    return 0.5 * x.dot(H_ * x) + x.dot(g_);
}

} // namespace orca::optim
