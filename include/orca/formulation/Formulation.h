#pragma once

#include <orca/formulation/BoundedRows.h>
#include <orca/formulation/WeightedRows.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace orca::optim {

/// One cycle's problem as the resolution strategies see it: the rows the
/// active tasks and constraints wrote, and nothing of the objects.
///     min  sum_i w_i || E_i x + f_i ||^2_W   (by priority level)
///     s.t. lb_j <= C_j x <= ub_j              (hard; soft ones priced)
/// on X of `size` entries, whose first `accelerations` columns are dnu.
struct Formulation {
    int size = 0;
    int accelerations = 0;
    std::vector<WeightedRows> tasks;
    /// On all of X at every level, never held by a level: it only makes the
    /// QP strictly convex.
    WeightedRows regularisation;
    std::vector<BoundedRows> constraints;
    /// Generalized: priorities(i, j) in [0, 1], how strictly tasks[j] is
    /// above tasks[i], its ramp included (0 on the diagonal).
    Eigen::MatrixXd priorities;

    /// Forgets the rows, keeping the capacity (no allocation next cycle).
    void clear();
    /// Appends the tasks of priority level `level` to `rows`, or every task
    /// for a negative level (no allocation once `rows` has the capacity).
    void appendTasks(std::vector<WeightedRows>& rows, int level = -1) const;
    /// Whether some rows have a NaN or an infinity in E or f, in C, or a
    /// NaN bound; `message` then names the first task or constraint.
    bool findNonFinite(std::string& message) const;
};

} // namespace orca::optim
