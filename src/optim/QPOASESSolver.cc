#include "optim/QPOASESSolver.h"

#include <orca/optim/Problem.h>

#include <qpOASES.hpp>

namespace orca::optim {

namespace {
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// qpOASES reads bounds beyond +-INFTY (1e20) as absent; an actual infinity
// would turn its ratio tests into NaN.
void clampBounds(const Eigen::VectorXd& from, Eigen::VectorXd& to)
{
    to = from.cwiseMax(-qpOASES::INFTY).cwiseMin(qpOASES::INFTY);
}

ReturnCode toReturnCode(qpOASES::returnValue value)
{
    using namespace qpOASES;
    switch (value) {
    case SUCCESSFUL_RETURN: return ReturnCode::Success;
    case RET_MAX_NWSR_REACHED: return ReturnCode::MaxIterationsReached;
    case RET_INIT_FAILED_INFEASIBILITY:
    case RET_HOTSTART_STOPPED_INFEASIBILITY: return ReturnCode::PrimalInfeasible;
    case RET_INIT_FAILED_UNBOUNDEDNESS:
    case RET_HOTSTART_STOPPED_UNBOUNDEDNESS: return ReturnCode::DualInfeasible;
    default: return ReturnCode::NumericalFailure;
    }
}
} // namespace

struct QPOASESSolver::Impl {
    std::unique_ptr<qpOASES::SQProblem> qp;
    qpOASES::Options options;
    /// qpOASES's "reliable" settings (full linear-independence tests,
    /// Cholesky refactorisation, refinement steps), for one more init when
    /// the default ones fail numerically.
    qpOASES::Options reliable_options;
    // hotstart needs a problem that init or the last hotstart solved.
    bool initialised = false;
    int n = -1, m = -1;
    // qpOASES keeps pointers to H and A (shallow copies) between solves, so
    // these buffers must outlive every call that received them.
    RowMajorMatrix H, A;
    // Matrix objects over those buffers, given to init and hotstart: passed
    // raw pointers, qpOASES wraps them in matrix objects of its own on each
    // call, and one of them (SQProblem::setupNewAuxiliaryQP) is never freed.
    std::unique_ptr<qpOASES::SymDenseMat> H_matrix;
    std::unique_ptr<qpOASES::DenseMatrix> A_matrix;
    Eigen::VectorXd lb, ub, lbA, ubA, x;
    // hotstart rejects a null A even when there is no constraint row, and an
    // empty Eigen matrix has a null data(): point it here instead.
    double no_constraint_rows = 0.0;
};

QPOASESSolver::QPOASESSolver()
    : impl_(std::make_unique<Impl>())
{
    // qpOASES prints its errors and warnings by default; a controller
    // reports them through its return code instead.
    impl_->options.printLevel = qpOASES::PL_NONE;
    // Without ramping (the spread qpOASES gives the starting point's bounds
    // and multipliers), its initial homotopy gets through the degenerate
    // working sets a contact leaves as it is released (Go1 losing a foot
    // failed every cycle with RET_INIT_FAILED_HOTSTART); the solver tests
    // also run faster (1.4 s against 2.2 s for the qpOASES cases).
    impl_->options.enableRamping = qpOASES::BT_FALSE;
    impl_->reliable_options = impl_->options;
    impl_->reliable_options.setToReliable();
    impl_->reliable_options.printLevel = qpOASES::PL_NONE;
    impl_->reliable_options.enableRamping = qpOASES::BT_FALSE;
}

QPOASESSolver::~QPOASESSolver() = default;

ReturnCode QPOASESSolver::solveWithinBudget(const Problem& problem)
{
    using namespace qpOASES;
    auto& d = *impl_;
    const int n = problem.getNumberOfVariables();
    const int m = problem.getNumberOfConstraints();
    iterations_ = 0;

    try {
        if (!d.qp || n != d.n || m != d.m) {
            d.qp = std::make_unique<SQProblem>(n, m);
            d.initialised = false;
            d.n = n;
            d.m = m;
            d.H.resize(n, n);
            d.A.resize(m, n);
            d.lb.resize(n);
            d.ub.resize(n);
            d.lbA.resize(m);
            d.ubA.resize(m);
            d.x.resize(n);
            solution_.setZero(n);
            d.H_matrix = std::make_unique<SymDenseMat>(n, n, n, d.H.data());
            d.A_matrix = std::make_unique<DenseMatrix>(m, n, n, m > 0 ? d.A.data() : &d.no_constraint_rows);
        }
        d.options.terminationTolerance = tolerance_;
        d.qp->setOptions(d.options);

        d.H = problem.getHessian();
        d.A = problem.getConstraintMatrix();
        clampBounds(problem.getVariableLowerBound(), d.lb);
        clampBounds(problem.getVariableUpperBound(), d.ub);
        clampBounds(problem.getLowerBound(), d.lbA);
        clampBounds(problem.getUpperBound(), d.ubA);
        const double* g = problem.getGradient().data();

        // The budgets are shared by the hotstart and, when it fails, the
        // init after it: qpOASES stops at either (working-set changes, and
        // the time given as cputime).
        returnValue status = RET_HOTSTART_FAILED;
        int_t budget = iteration_budget_;
        const auto run = [&](auto&& step) {
            int_t nWSR = budget;
            real_t seconds = time_budget_ > 0.0 ? time_budget_ - elapsed() : 0.0;
            status = step(nWSR, time_budget_ > 0.0 ? &seconds : nullptr);
            iterations_ += static_cast<int>(nWSR);
            budget -= nWSR;
        };
        if (d.initialised)
            run([&](int_t& nWSR, real_t* seconds) {
                return d.qp->hotstart(d.H_matrix.get(), g, d.A_matrix.get(), d.lb.data(), d.ub.data(), d.lbA.data(),
                                      d.ubA.data(), nWSR, seconds);
            });
        // A failed hotstart leaves a working set that may not be worth
        // continuing from (infeasible homotopy, degenerate factorisation):
        // start again from scratch once, if the budgets leave room.
        const auto init = [&](int_t& nWSR, real_t* seconds) {
            return d.qp->init(d.H_matrix.get(), g, d.A_matrix.get(), d.lb.data(), d.ub.data(), d.lbA.data(),
                              d.ubA.data(), nWSR, seconds);
        };
        const auto room = [&] { return budget > 0 && (time_budget_ == 0.0 || elapsed() < time_budget_); };
        if (status != SUCCESSFUL_RETURN && room())
            run(init);
        // An init that fails numerically (RET_INIT_FAILED_CHOLESKY on a
        // Panda's well-conditioned reduced QP, eigenvalues 1e-4 to 3.4) is
        // tried once more with the reliable settings, if the budgets allow.
        if (toReturnCode(status) == ReturnCode::NumericalFailure && room()) {
            d.reliable_options.terminationTolerance = tolerance_;
            d.qp->setOptions(d.reliable_options);
            run(init);
        }
        d.initialised = status == SUCCESSFUL_RETURN;
        if (status != SUCCESSFUL_RETURN) {
            const bool late = time_budget_ > 0.0 && elapsed() >= time_budget_;
            return status == RET_MAX_NWSR_REACHED && late ? ReturnCode::TimeBudgetExceeded : toReturnCode(status);
        }

        if (d.qp->getPrimalSolution(d.x.data()) != SUCCESSFUL_RETURN || !d.x.allFinite()) {
            d.initialised = false;
            return ReturnCode::NumericalFailure;
        }
    } catch (const std::exception&) {
        d.qp.reset();
        return ReturnCode::NumericalFailure;
    }
    solution_ = d.x;
    return ReturnCode::Success;
}

} // namespace orca::optim
