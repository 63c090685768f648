#pragma once

#include <orca/optim/QPSolver.h>

#include <Eigen/Core>

#include <memory>

namespace orca::optim {

/// DAQP (dual active set on the least-distance form of the QP, recursive LDL'
/// updates of the working set) backend. DAQP takes lb <= x <= ub on its first
/// variables and blower <= A x <= bupper, an equality being a row whose two
/// bounds meet, so the Problem maps onto it directly: every variable gets its
/// simple bound (infinite ones clamped to DAQP's 1e30) and A, row-major, the
/// rows. The workspace is set up (allocated) when the sizes change; every
/// other solve updates its data in place and starts from the last working
/// set, which is the warm start. A solve that fails from the warm start is
/// tried once more from an empty working set. tolerance_ is DAQP's primal
/// tolerance; the iteration budget counts its working-set changes.
class DaqpSolver final : public QPSolver {
public:
    DaqpSolver();
    ~DaqpSolver() override;

    QPSolverImplType getImplType() const override { return QPSolverImplType::daqp; }

private:
    ReturnCode solveWithinBudget(const Problem& problem) override;

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace orca::optim
