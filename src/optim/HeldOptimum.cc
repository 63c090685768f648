#include "optim/HeldOptimum.h"

#include "optim/ReducedProblem.h"

#include <orca/constraint/GenericConstraint.h>
#include <orca/task/GenericTask.h>

#include <cmath>

namespace orca::optim {

void HeldOptimum::clear(int variables)
{
    rows_ = 0;
    if (G_.cols() != variables)
        G_.resize(G_.rows(), variables);
}

Eigen::Block<Eigen::MatrixXd> HeldOptimum::appendRows(int rows)
{
    if (rows_ + rows > G_.rows()) {
        G_.conservativeResize(rows_ + rows, Eigen::NoChange);
        h_.conservativeResize(rows_ + rows);
    }
    if (offset_.size() < rows)
        offset_.resize(rows);
    auto block = G_.middleRows(rows_, rows);
    block.setZero();
    rows_ += rows;
    return block;
}

void HeldOptimum::holdTasks(const ReducedProblem& first, const std::vector<task::GenericTask*>& tasks,
                            const task::GenericTask* except)
{
    const auto ny = first.problem().getNumberOfVariables() - first.problem().getNumberOfSlackVariables();
    for (const auto* task : tasks) {
        if (task == except)
            continue;
        const auto& norm = task->getEuclidianNorm();
        auto rows = appendRows(norm.rows());
        first.mapToReduced(norm.E(), task->getSegments(), rows.leftCols(ny), offset_.head(norm.rows()));
        for (int i = 0; i < norm.rows(); ++i) // (an expression of W would be evaluated into a temporary)
            rows.row(i) *= std::sqrt(norm.getNormWeights()[i]);
    }
}

void HeldOptimum::holdSlacks(const ReducedProblem& first,
                             const std::vector<constraint::GenericConstraint*>& constraints)
{
    const auto ny = first.problem().getNumberOfVariables() - first.problem().getNumberOfSlackVariables();
    auto slack = ny;
    for (const auto* constraint : constraints) {
        if (!constraint->isSoft())
            continue;
        const auto& function = constraint->getConstraintFunction();
        auto rows = appendRows(function.rows());
        first.mapToReduced(function.C(), constraint->getSegments(), rows.leftCols(ny), offset_.head(function.rows()));
        for (int i = 0; i < function.rows(); ++i) {
            if (function.lowerBound()[i] == function.upperBound()[i])
                continue; // an equality row: C P v
            rows.row(i).setZero(); // an inequality row: its slack
            rows(i, slack++) = 1.0;
        }
    }
}

void HeldOptimum::holdAt(const Eigen::VectorXd& v)
{
    h_.head(rows_).noalias() = G_.topRows(rows_) * v;
}

} // namespace orca::optim
