#pragma once

#include <Eigen/Core>

#include <vector>

namespace orca::math {

/// out = the columns `columns` of M, in that order. (An Eigen indexed view
/// would allocate a copy of the indices in every call.)
inline void gatherColumns(const Eigen::MatrixXd& M, const std::vector<int>& columns, Eigen::MatrixXd& out)
{
    out.resize(M.rows(), static_cast<Eigen::Index>(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k)
        out.col(static_cast<Eigen::Index>(k)) = M.col(columns[k]);
}

/// out = the rows `rows` of M, in that order.
inline void gatherRows(const Eigen::MatrixXd& M, const std::vector<int>& rows, Eigen::MatrixXd& out)
{
    out.resize(static_cast<Eigen::Index>(rows.size()), M.cols());
    for (std::size_t k = 0; k < rows.size(); ++k)
        out.row(static_cast<Eigen::Index>(k)) = M.row(rows[k]);
}

} // namespace orca::math
