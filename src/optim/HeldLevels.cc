#include "optim/HeldLevels.h"

#include "optim/QPAssembler.h"

#include <cmath>

namespace orca::optim {

void HeldLevels::clear(int variables)
{
    rows_ = 0;
    if (G_.cols() != variables)
        G_.resize(G_.rows(), variables);
}

Eigen::Block<Eigen::MatrixXd> HeldLevels::appendRows(int rows)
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

void HeldLevels::holdTasks(const QPAssembler& first, const std::vector<WeightedRows>& tasks)
{
    const auto ny = first.problem().getNumberOfVariables() - first.problem().getNumberOfSlackVariables();
    for (const auto& task : tasks) {
        const auto& norm = *task.function;
        auto rows = appendRows(norm.rows());
        if (first.weightedRowsOf(task, rows.leftCols(ny)))
            continue; // (the level above's cost made them)
        first.mapToVariables(norm.E(), *task.columns, rows.leftCols(ny), offset_.head(norm.rows()));
        for (int i = 0; i < norm.rows(); ++i) // (an expression of W would be evaluated into a temporary)
            rows.row(i) *= std::sqrt(norm.getNormWeights()[i]);
    }
}

void HeldLevels::holdSlacks(const QPAssembler& first, const std::vector<BoundedRows>& constraints)
{
    const auto ny = first.problem().getNumberOfVariables() - first.problem().getNumberOfSlackVariables();
    auto slack = ny;
    for (const auto& constraint : constraints) {
        if (!constraint.isSoft())
            continue;
        const auto& function = *constraint.function;
        auto rows = appendRows(function.rows());
        first.mapToVariables(function.C(), *constraint.columns, rows.leftCols(ny), offset_.head(function.rows()));
        for (int i = 0; i < function.rows(); ++i) {
            if (function.lowerBound()[i] == function.upperBound()[i])
                continue; // an equality row: C P v
            rows.row(i).setZero(); // an inequality row: its slack
            rows(i, slack++) = 1.0;
        }
    }
}

void HeldLevels::takeValuesAt(const Eigen::VectorXd& v)
{
    h_.head(rows_).noalias() = G_.topRows(rows_) * v;
}

} // namespace orca::optim
