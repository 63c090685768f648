#include <orca/constraint/GenericConstraint.h>
#include <orca/optim/Problem.h>
#include <orca/task/GenericTask.h>

#include "optim/QPAssembler.h"

namespace orca::optim {

void Problem::build(int size, const std::vector<task::GenericTask*>& tasks,
                    const std::vector<constraint::GenericConstraint*>& constraints)
{
    std::vector<WeightedRows> cost;
    for (const auto* task : tasks)
        cost.push_back(task->rows());
    std::vector<BoundedRows> rows;
    for (const auto* constraint : constraints)
        rows.push_back(constraint->rows());
    QPAssembler assembler;
    assembler.setReduction(false);
    assembler.build(size, cost, rows);
    *this = assembler.problem();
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
