#include <orca/constraint/GenericConstraint.h>
#include <orca/optim/Problem.h>
#include <orca/task/GenericTask.h>

#include <limits>

namespace orca::optim {

void Problem::build(int size, const std::vector<task::GenericTask*>& tasks,
                    const std::vector<constraint::GenericConstraint*>& constraints)
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    int rows = 0;
    for (const auto* constraint : constraints)
        if (!constraint->isBound())
            rows += constraint->getConstraintFunction().rows();

    H_.setZero(size, size);
    g_.setZero(size);
    A_.setZero(rows, size);
    lbA_.resize(rows);
    ubA_.resize(rows);
    lb_.setConstant(size, -inf);
    ub_.setConstant(size, inf);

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

    int row = 0;
    for (const auto* constraint : constraints) {
        const auto& function = constraint->getConstraintFunction();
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

double Problem::evaluateCost(const Eigen::VectorXd& x) const
{
    return 0.5 * x.dot(H_ * x) + x.dot(g_);
}

} // namespace orca::optim
