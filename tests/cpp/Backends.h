#pragma once

#include <orca/optim/QPSolverImplType.h>

#include <gtest/gtest.h>

namespace orca::test {

/// Every QP backend, for the suites instantiated once per backend.
inline auto everyBackend()
{
    return ::testing::Values(optim::QPSolverImplType::proxqp, optim::QPSolverImplType::eiquadprog,
                             optim::QPSolverImplType::qpOASES, optim::QPSolverImplType::daqp);
}

} // namespace orca::test
