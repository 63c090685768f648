#pragma once

#include <Eigen/Core>

namespace orca::math {

/// y -= a x on n entries: the row (or column) operation of the small dense
/// factorisations in the control loop, written so that the compiler
/// vectorises it and inlines it into their loops.
inline void subtractScaled(double* __restrict y, const double* __restrict x, double a, Eigen::Index n)
{
    for (Eigen::Index i = 0; i < n; ++i)
        y[i] -= a * x[i];
}

} // namespace orca::math
