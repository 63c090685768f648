#include "optim/DaqpSolver.h"

#include "optim/AbsentBound.h"
#include "optim/ContradictoryEqualities.h"

#include <orca/optim/Problem.h>

extern "C" {
#include <api.h>
#include <utils.h> // daqp_update_ldp
}

#include <vector>

namespace orca::optim {

namespace {
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A bound beyond kInfiniteBound becomes DAQP's absent one, 1e30: an actual
// infinity would turn its bound checks into NaN.
template <class From, class To>
void clampBounds(const From& from, To&& to)
{
    to = from;
    for (Eigen::Index i = 0; i < to.size(); ++i) {
        if (to[i] >= kInfiniteBound)
            to[i] = DAQP_INF;
        else if (to[i] <= -kInfiniteBound)
            to[i] = -DAQP_INF;
    }
}

ReturnCode toReturnCode(int exitflag, const Problem& problem)
{
    switch (exitflag) {
    case DAQP_EXIT_OPTIMAL:
    case DAQP_EXIT_SOFT_OPTIMAL: return ReturnCode::Success;
    case DAQP_EXIT_INFEASIBLE: return ReturnCode::PrimalInfeasible;
    case DAQP_EXIT_UNBOUNDED: return ReturnCode::DualInfeasible;
    case DAQP_EXIT_ITERLIMIT: return ReturnCode::MaxIterationsReached;
    case DAQP_EXIT_TIMELIMIT: return ReturnCode::TimeBudgetExceeded;
    // More equalities than they leave independent: infeasible if they
    // contradict each other, else DAQP could not go on.
    case DAQP_EXIT_OVERDETERMINED_INITIAL:
        return equalitiesContradict(problem) ? ReturnCode::PrimalInfeasible : ReturnCode::NumericalFailure;
    // (OPTIMAL_INEXACT: a constraint violated beyond the tolerance after
    // cycling; CYCLE, NONCONVEX: no usable result.)
    default: return ReturnCode::NumericalFailure;
    }
}
} // namespace

struct DaqpSolver::Impl {
    // DAQP keeps pointers to these between solves (the problem's data, its
    // settings): they live as long as the workspace.
    DAQPWorkspace work{};
    DAQPSettings settings{};
    DAQPProblem qp{};
    bool set_up = false;
    int n = -1, m = -1;
    RowMajorMatrix H, A;
    Eigen::VectorXd upper, lower; ///< the variables' bounds, then the rows'
    Eigen::VectorXd x;
    std::vector<int> empty_working_set; ///< every constraint inactive (DAQP's sense 0)

    ~Impl() { release(); }

    void release()
    {
        if (!set_up)
            return;
        work.settings = nullptr; // (owned here, not by the workspace)
        free_daqp_workspace(&work);
        free_daqp_ldp(&work);
        work = DAQPWorkspace{};
        set_up = false;
    }

    /// Solves from the working set the workspace holds.
    int solve(int& iterations)
    {
        DAQPResult result{};
        result.x = x.data();
        daqp_solve(&result, &work);
        iterations += result.iter;
        return result.exitflag;
    }
};

DaqpSolver::DaqpSolver()
    : impl_(std::make_unique<Impl>())
{
    auto& s = impl_->settings;
    daqp_default_settings(&s);
    // The equalities eliminated (the dynamics, the contacts): without it,
    // the least-distance form of a full problem (a regularisation of 1e-8
    // beside soft weights of 1e4) was reported infeasible where it is not.
    // On a problem with equality rows (no reduction: setProblemReduction(
    // false)) DAQP forms the elimination again at every update, allocating;
    // the reduced problems have none, and nothing is allocated per cycle.
    s.eq_reduction = DAQP_EQ_REDUCTION_ON;
    s.presolve = 0; // (for mixed-integer problems only)
}

DaqpSolver::~DaqpSolver() = default;

ReturnCode DaqpSolver::solveWithinBudget(const Problem& problem)
{
    auto& d = *impl_;
    const int n = problem.getNumberOfVariables();
    const int m = problem.getNumberOfConstraints();
    iterations_ = 0;

    const bool new_structure = !d.set_up || n != d.n || m != d.m;
    if (new_structure) {
        d.release();
        d.n = n;
        d.m = m;
        d.H.resize(n, n);
        d.A.resize(m, n);
        d.upper.resize(n + m);
        d.lower.resize(n + m);
        d.x.resize(n);
        d.empty_working_set.assign(n + m, 0);
        solution_.setZero(n);
    }
    const auto budgets_left = [&] {
        d.settings.primal_tol = tolerance_;
        d.settings.iter_limit = iteration_budget_ - iterations_;
        d.settings.time_limit = time_budget_ > 0.0 ? time_budget_ - elapsed() : 0.0;
        return d.settings.iter_limit > 0 && (time_budget_ == 0.0 || d.settings.time_limit > 0.0);
    };
    if (!budgets_left())
        return ReturnCode::TimeBudgetExceeded;

    // H is symmetric: its column-major storage is its row-major one.
    d.H = problem.getHessian();
    d.A = problem.getConstraintMatrix();
    clampBounds(problem.getVariableUpperBound(), d.upper.head(n));
    clampBounds(problem.getUpperBound(), d.upper.tail(m));
    clampBounds(problem.getVariableLowerBound(), d.lower.head(n));
    clampBounds(problem.getLowerBound(), d.lower.tail(m));
    // (g is read, never written, through DAQP's non-const pointer.)
    d.qp.f = const_cast<double*>(problem.getGradient().data());

    if (new_structure) {
        d.qp.n = n;
        d.qp.m = n + m;
        d.qp.ms = n;
        d.qp.H = d.H.data();
        d.qp.A = m > 0 ? d.A.data() : nullptr;
        d.qp.bupper = d.upper.data();
        d.qp.blower = d.lower.data();
        d.qp.sense = d.empty_working_set.data();
        d.work.settings = &d.settings;
        // A failed set-up frees what it allocated (and forgets the settings).
        const int flag = setup_daqp(&d.qp, &d.work, nullptr);
        if (flag < 0) {
            d.work = DAQPWorkspace{};
            return toReturnCode(flag, problem);
        }
        d.set_up = true;
    } else {
        // The new data, starting from the constraint states of the last
        // solve (the workspace's): the warm start.
        d.qp.sense = d.work.sense;
        const int everything = DAQP_UPDATE_Rinv | DAQP_UPDATE_M | DAQP_UPDATE_v | DAQP_UPDATE_d | DAQP_UPDATE_sense;
        const int flag = daqp_update_ldp(everything, &d.work, &d.qp);
        if (flag < 0)
            return toReturnCode(flag, problem);
    }

    ReturnCode code = toReturnCode(d.solve(iterations_), problem);
    // A warm start can leave a working set the solver does not get out of
    // (cycling, a singular set): once more from an empty one, within what
    // is left of the budgets.
    if (!new_structure && code != ReturnCode::Success && code != ReturnCode::TimeBudgetExceeded && budgets_left()) {
        d.qp.sense = d.empty_working_set.data();
        const int flag = daqp_update_ldp(DAQP_UPDATE_sense, &d.work, &d.qp);
        if (flag < 0)
            return toReturnCode(flag, problem);
        code = toReturnCode(d.solve(iterations_), problem);
    }
    if (code != ReturnCode::Success)
        return code;
    if (!d.x.allFinite())
        return ReturnCode::NumericalFailure;
    solution_ = d.x;
    return ReturnCode::Success;
}

} // namespace orca::optim
