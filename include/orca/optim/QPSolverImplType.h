#pragma once

namespace orca::optim {

/// QP solver backends, all behind optim::QPSolver.
enum class QPSolverImplType { proxqp, eiquadprog, qpOASES, daqp };

const char* toString(QPSolverImplType type);

} // namespace orca::optim
