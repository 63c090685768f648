#include "optim/ProxQPSolver.h"

#include "optim/AbsentBound.h"

#include <orca/optim/Problem.h>

#include <proxsuite/proxqp/dense/dense.hpp>

namespace orca::optim {

namespace {
// Outer iterations between two looks at the clock when there is a time budget.
constexpr int kOuterIterationsPerRound = 5;

void clampBounds(Eigen::VectorXd& v)
{
    v = v.cwiseMax(-kInfiniteBound).cwiseMin(kInfiniteBound);
}
} // namespace

struct ProxQPSolver::Impl {
    std::unique_ptr<proxsuite::proxqp::dense::QP<double>> qp;
    int n = -1, n_eq = -1, n_in = -1;
    // Row-major, as ProxQP's matrix arguments: a column-major one would be
    // copied into a temporary on every call.
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> A_eq, C_in;
    Eigen::VectorXd b, l, u, l_box, u_box;
};

ProxQPSolver::ProxQPSolver()
    : impl_(std::make_unique<Impl>())
{
}

ProxQPSolver::~ProxQPSolver() = default;

ReturnCode ProxQPSolver::solveWithinBudget(const Problem& problem)
{
    using namespace proxsuite::proxqp;
    auto& d = *impl_;
    const auto& A = problem.getConstraintMatrix();
    const auto& lbA = problem.getLowerBound();
    const auto& ubA = problem.getUpperBound();
    const int n = problem.getNumberOfVariables();
    const int m = problem.getNumberOfConstraints();
    int n_eq = 0;
    for (int i = 0; i < m; ++i)
        n_eq += lbA[i] == ubA[i] ? 1 : 0;
    const int n_in = m - n_eq;
    iterations_ = 0;
    // Always with variable bounds (infinite ones are harmless): on the
    // reduced contact problems, ProxQP built without them reported primal
    // infeasibility where it otherwise finds the solution.
    const bool new_structure = !d.qp || n != d.n || n_eq != d.n_eq || n_in != d.n_in;
    if (new_structure) {
        // The primal-dual LDLT backend refactorises in ProxQP's preallocated
        // stack; the primal one (chosen automatically for few equalities)
        // evaluates a product into a temporary at every refactorisation.
        d.qp = std::make_unique<dense::QP<double>>(n, n_eq, n_in, true, DenseBackend::PrimalDualLDLT);
        d.n = n;
        d.n_eq = n_eq;
        d.n_in = n_in;
        d.A_eq.resize(n_eq, n);
        d.b.resize(n_eq);
        d.C_in.resize(n_in, n);
        d.l.resize(n_in);
        d.u.resize(n_in);
        solution_.setZero(n);
    }
    // Absolute and relative to the problem's scale: ProxQP stops when the
    // residuals are below eps_abs + eps_rel * (the largest of the terms that
    // make them). With task weights of 1e8 (a priority emulated by weights)
    // the terms are ~1e8 and an absolute 1e-9 is below the round-off: every
    // solve ran out of iterations.
    d.qp->settings.eps_abs = tolerance_;
    d.qp->settings.eps_rel = 1e-3 * tolerance_;
    d.qp->settings.verbose = false;
    // Its infeasibility certificates are tested at 1e-4 by default, which
    // on the contact problems flagged feasible instances as infeasible.
    d.qp->settings.eps_primal_inf = 1e-12;
    d.qp->settings.eps_dual_inf = 1e-12;
    // Warm start from the previous primal solution and equality multipliers,
    // but not the inequality ones: ProxQP stops on primal and dual residuals,
    // and a multiplier left on a bound that has since moved away keeps the
    // dual residual at zero, so the previous point would be returned as
    // optimal after 0 iterations (seen with contact forces ramping).
    d.qp->settings.initial_guess = InitialGuessStatus::WARM_START_WITH_PREVIOUS_RESULT;

    for (int i = 0, ie = 0, ii = 0; i < m; ++i) {
        if (lbA[i] == ubA[i]) {
            d.A_eq.row(ie) = A.row(i);
            d.b[ie++] = lbA[i];
        } else {
            d.C_in.row(ii) = A.row(i);
            d.l[ii] = lbA[i];
            d.u[ii++] = ubA[i];
        }
    }
    clampBounds(d.l);
    clampBounds(d.u);
    d.l_box = problem.getVariableLowerBound();
    d.u_box = problem.getVariableUpperBound();
    clampBounds(d.l_box);
    clampBounds(d.u_box);

    try {
        // H is symmetric: its column-major storage is its row-major one.
        const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> H(
            problem.getHessian().data(), n, n);
        if (new_structure) {
            d.qp->init(H, problem.getGradient(), d.A_eq, d.b, d.C_in, d.l, d.u, d.l_box, d.u_box);
        } else {
            // The vectors straight into ProxQP's model: passed to update() they
            // would be copied through temporaries (allocations every cycle).
            auto& model = d.qp->model;
            model.g = problem.getGradient();
            model.b = d.b;
            model.l = d.l;
            model.u = d.u;
            model.l_box = d.l_box;
            model.u_box = d.u_box;
            // The equilibration (Ruiz scaling) computed by init() is kept,
            // as ProxQP does by default: any fixed scaling leaves the
            // solution unchanged, and the problem moves little from one
            // cycle to the next, while computing it again costs about a
            // quarter of a Talos cycle. A new structure calls init() again.
            const proxsuite::optional<dense::VecRef<double>> unchanged = proxsuite::nullopt;
            const bool update_preconditioner = false;
            d.qp->update(H, unchanged, d.A_eq, unchanged, d.C_in, unchanged, unchanged, unchanged, unchanged,
                         update_preconditioner);
        }
        d.qp->results.z.setZero();
        // Its outer iterations are bounded by the iteration budget. ProxQP
        // has no clock: with a time budget it runs in rounds of a few outer
        // iterations, each continuing from the last one's result (the warm
        // start), and stops between two rounds once the time is up.
        const int round = time_budget_ > 0.0 ? std::min(kOuterIterationsPerRound, iteration_budget_)
                                             : iteration_budget_;
        int used = 0;
        const auto solve = [&]() {
            for (;;) {
                d.qp->settings.max_iter = std::min(round, iteration_budget_ - used);
                d.qp->solve();
                used += static_cast<int>(d.qp->results.info.iter_ext);
                iterations_ += static_cast<int>(d.qp->results.info.iter);
                if (d.qp->results.info.status != QPSolverOutput::PROXQP_MAX_ITER_REACHED || used >= iteration_budget_)
                    return true;
                if (time_budget_ > 0.0 && elapsed() >= time_budget_)
                    return false;
            }
        };
        if (!solve())
            return ReturnCode::TimeBudgetExceeded;
        // A warm start from the last cycle can mislead ProxQP's
        // infeasibility test (seen on a lower level of a cascade, whose
        // problem is feasible by construction): before reporting it, one
        // more solve from no initial guess, within what is left of the budgets.
        if (d.qp->results.info.status == QPSolverOutput::PROXQP_PRIMAL_INFEASIBLE && used < iteration_budget_) {
            d.qp->settings.initial_guess = InitialGuessStatus::NO_INITIAL_GUESS;
            const bool in_time = solve();
            d.qp->settings.initial_guess = InitialGuessStatus::WARM_START_WITH_PREVIOUS_RESULT;
            if (!in_time)
                return ReturnCode::TimeBudgetExceeded;
        }
    } catch (const std::exception&) {
        d.qp.reset();
        return ReturnCode::NumericalFailure;
    }

    switch (d.qp->results.info.status) {
    case QPSolverOutput::PROXQP_SOLVED:
        if (!d.qp->results.x.allFinite())
            return ReturnCode::NumericalFailure;
        solution_ = d.qp->results.x;
        return ReturnCode::Success;
    case QPSolverOutput::PROXQP_MAX_ITER_REACHED: return ReturnCode::MaxIterationsReached;
    case QPSolverOutput::PROXQP_PRIMAL_INFEASIBLE:
    case QPSolverOutput::PROXQP_SOLVED_CLOSEST_PRIMAL_FEASIBLE: return ReturnCode::PrimalInfeasible;
    case QPSolverOutput::PROXQP_DUAL_INFEASIBLE: return ReturnCode::DualInfeasible;
    default: return ReturnCode::NumericalFailure;
    }
}

} // namespace orca::optim
