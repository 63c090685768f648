#include "optim/DaqpSolver.h"
#include "optim/EiquadprogSolver.h"
#include "optim/ProxQPSolver.h"
#include "optim/QPOASESSolver.h"

#include <orca/common/Error.h>
#include <orca/optim/QPSolver.h>

#include <cmath>

namespace orca::optim {

std::unique_ptr<QPSolver> QPSolver::create(QPSolverImplType type)
{
    switch (type) {
    case QPSolverImplType::proxqp: return std::make_unique<ProxQPSolver>();
    case QPSolverImplType::eiquadprog: return std::make_unique<EiquadprogSolver>();
    case QPSolverImplType::qpOASES: return std::make_unique<QPOASESSolver>();
    case QPSolverImplType::daqp: return std::make_unique<DaqpSolver>();
    }
    throw Error(std::string("QPSolver: unknown backend '") + toString(type) +
                "'; available: proxqp, eiquadprog, qpOASES, daqp");
}

ReturnCode QPSolver::solve(const Problem& problem)
{
    start_ = std::chrono::steady_clock::now();
    ReturnCode code = solveWithinBudget(problem);
    solve_time_ = elapsed();
    if (code == ReturnCode::Success && time_budget_ > 0.0 && solve_time_ > time_budget_)
        code = ReturnCode::TimeBudgetExceeded;
    return code;
}

double QPSolver::elapsed() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void QPSolver::setIterationBudget(int iterations)
{
    if (iterations <= 0)
        throw Error("QPSolver: iteration budget " + std::to_string(iterations) + ": expected a positive number");
    iteration_budget_ = iterations;
}

void QPSolver::setTimeBudget(double seconds)
{
    if (!(std::isfinite(seconds) && seconds >= 0.0))
        throw Error("QPSolver: time budget " + std::to_string(seconds) +
                    " s: expected a finite, non-negative number of seconds (0 for none)");
    time_budget_ = seconds;
}

} // namespace orca::optim
