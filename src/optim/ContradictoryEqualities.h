#pragma once

#include <Eigen/Core>

namespace orca::optim {

class Problem;

/// Whether C x = d has no solution: rank [C d] > rank C (ranks to a
/// threshold of 1e-9 relative to the largest pivot). For a backend that
/// stops at dependent equalities without telling whether they contradict
/// each other; on the failure path only: it allocates.
bool equalitiesContradict(const Eigen::MatrixXd& C, const Eigen::VectorXd& d);

/// The same for the equalities of a problem: its rows with lbA == ubA and
/// its variables with lb == ub.
bool equalitiesContradict(const Problem& problem);

} // namespace orca::optim
