#include "optim/EiquadprogSolver.h"

#include "optim/AbsentBound.h"
#include "optim/ActiveSetGuess.h"
#include "optim/ContradictoryEqualities.h"

#include <orca/optim/Problem.h>

#include <eiquadprog/eiquadprog-fast.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace orca::optim {

namespace {

// Written so that a NaN bound counts as present: it then poisons the result,
// which the finiteness check rejects, instead of being dropped silently.
bool isPresent(double bound)
{
    return !(std::abs(bound) >= kInfiniteBound);
}

// eiquadprog's test for linearly dependent constraints can miss exact
// duplicates: given two contradictory copies of an equality row it skips the
// second and reports the result optimal. So the rows are checked at the
// solution, each relative to the size of its own terms: round-off leaves
// about 1e-11 there on the controller's problems, a skipped row order one.
constexpr double kFeasibilityTolerance = 1e-6;
// Relative to the size of H x, g and the active rows' terms: round-off leaves
// about 1e-12 there, a failed factorisation of H order one.
constexpr double kOptimalityTolerance = 1e-6;

/// Whether lower <= values <= upper holds entry by entry, within the
/// tolerance relative to the size of the terms (|a| max|x| for a row a x,
/// max|x| for a variable) and of the bound. An absent side (infinite, or
/// beyond 1e20) holds by that arithmetic alone; a NaN bound fails.
template <class Values, class Terms>
bool sidesHold(const Values& values, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const Terms& terms)
{
    const auto tolerance = [&](const Eigen::VectorXd& bound) {
        return kFeasibilityTolerance * (1.0 + terms + bound.array().abs());
    };
    return (values.array() - lower.array() >= -tolerance(lower)).all() &&
           (upper.array() - values.array() >= -tolerance(upper)).all();
}

/// Whether every row of the problem (lbA <= A x <= ubA, lb <= x <= ub)
/// holds at x: checked on the problem's own rows rather than on eiquadprog's
/// CE and CI, which repeat each two-sided row.
bool holds(const Problem& problem, const Eigen::VectorXd& x, Eigen::VectorXd& Ax, Eigen::VectorXd& row_size)
{
    const auto& A = problem.getConstraintMatrix();
    const double x_max = x.size() > 0 ? x.cwiseAbs().maxCoeff() : 0.0;
    Ax.noalias() = A * x;
    // sum_j |A_ij|, column by column (A is column-major)
    row_size.setZero(A.rows());
    for (Eigen::Index j = 0; j < A.cols(); ++j)
        row_size += A.col(j).cwiseAbs();
    return sidesHold(Ax, problem.getLowerBound(), problem.getUpperBound(), x_max * row_size.array()) &&
           sidesHold(x, problem.getVariableLowerBound(), problem.getVariableUpperBound(),
                     Eigen::ArrayXd::Constant(x.size(), x_max));
}
/// Whether x, with eiquadprog's multipliers u on its active set (the
/// equalities, then the inequality rows it keeps active), meets the
/// optimality conditions of min 1/2 x'H x + g'x, CE x + ce0 = 0,
/// CI x + ci0 >= 0: H x + g = sum_k u_k n_k (n_k: the active rows), u_k >= 0
/// on the inequalities, and those rows hold with equality. H is positive
/// semidefinite by construction (weighted sums of squares), so such an x is
/// a minimiser. eiquadprog factorises H without checking the factorisation:
/// when that fails (H singular to round-off) its "optimum" is finite but
/// wrong, and this is where it shows.
bool isOptimal(const eiquadprog::solvers::EiquadprogFast& qp, const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
               const Eigen::MatrixXd& CE, const Eigen::VectorXd& ce0, const Eigen::MatrixXd& CI,
               const Eigen::VectorXd& ci0, const Eigen::VectorXd& x, Eigen::VectorXd& residual)
{
    const double x_max = x.size() > 0 ? x.cwiseAbs().maxCoeff() : 0.0;
    residual.noalias() = H * x;
    double scale = (residual.size() > 0 ? residual.cwiseAbs().maxCoeff() : 0.0) +
                   (g.size() > 0 ? g.cwiseAbs().maxCoeff() : 0.0);
    residual += g;
    const auto& active = qp.getActiveSet();
    const auto& u = qp.getLagrangeMultipliers();
    const auto n_eq = CE.rows();
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(qp.getActiveSetSize()); ++k) {
        const bool equality = k < n_eq;
        const Eigen::Index i = equality ? -active[k] - 1 : active[k];
        const auto row = equality ? CE.row(i) : CI.row(i);
        const double constant = equality ? ce0[i] : ci0[i];
        const double row_size = row.cwiseAbs().maxCoeff();
        if (!equality && !(u[k] >= -kFeasibilityTolerance * (1.0 + std::abs(u[k]))))
            return false;
        if (!(std::abs(row.dot(x) + constant) <=
              kFeasibilityTolerance * (1.0 + row_size * x_max * x.size() + std::abs(constant))))
            return false;
        residual.noalias() -= u[k] * row.transpose();
        scale += std::abs(u[k]) * row_size;
    }
    return residual.size() == 0 || residual.cwiseAbs().maxCoeff() <= kOptimalityTolerance * (1.0 + scale);
}

/// Rows [source, source + size) of A to rows [target, target + size).
struct RowRun {
    int source, size, target;
};

/// The sides of a row (or a variable) that are present, and its equality.
enum class Sides : signed char { None = 0, Lower = 1, Upper = 2, Both = 3, Equal = 4 };

Sides presentSides(double lower, double upper)
{
    return static_cast<Sides>((isPresent(lower) ? 1 : 0) + (isPresent(upper) ? 2 : 0));
}
bool hasLower(Sides sides) { return sides == Sides::Lower || sides == Sides::Both; }
bool hasUpper(Sides sides) { return sides == Sides::Upper || sides == Sides::Both; }
int countSides(Sides sides) { return (hasLower(sides) ? 1 : 0) + (hasUpper(sides) ? 1 : 0); }

void appendRow(std::vector<RowRun>& runs, int source, int target)
{
    if (!runs.empty() && runs.back().source + runs.back().size == source &&
        runs.back().target + runs.back().size == target) {
        ++runs.back().size;
        return;
    }
    runs.push_back({source, 1, target});
}

} // namespace

struct EiquadprogSolver::Impl {
    eiquadprog::solvers::EiquadprogFast qp;
    Eigen::MatrixXd CE, CI;
    Eigen::VectorXd ce0, ci0, x;
    Eigen::VectorXd Ax, row_size, residual; // for the checks of the result
    // Consecutive rows of A that go, in order, to consecutive rows of CE
    // (equalities) or of CI (lower sides, then upper sides): copied as blocks.
    std::vector<RowRun> ce_runs, lower_runs, upper_runs;
    std::vector<Sides> sides; ///< per row of A, then per variable
    int rows_of_A = -1;
    bool layout_changed = true;
    // The warm start eiquadprog lacks: the last solution's active set,
    // tried first on a problem of the same sizes.
    ActiveSetGuess guess;
};

EiquadprogSolver::EiquadprogSolver()
    : impl_(std::make_unique<Impl>())
{
}

EiquadprogSolver::~EiquadprogSolver() = default;

ReturnCode EiquadprogSolver::solveWithinBudget(const Problem& problem)
{
    using namespace eiquadprog::solvers;
    auto& d = *impl_;
    const auto& H = problem.getHessian();
    const auto& A = problem.getConstraintMatrix();
    const auto& lbA = problem.getLowerBound();
    const auto& ubA = problem.getUpperBound();
    const auto& lb = problem.getVariableLowerBound();
    const auto& ub = problem.getVariableUpperBound();
    const int n = problem.getNumberOfVariables();
    const int m = problem.getNumberOfConstraints();
    iterations_ = 0;
    if (solution_.size() != n)
        solution_.setZero(n);
    if (d.guess.solve(problem, solution_, d.x)) {
        solution_ = d.x;
        return ReturnCode::Success; // (no working-set change: 0 iterations)
    }

    // Which sides of each row and each variable are present: CE and CI's
    // layout, the same from cycle to cycle unless a bound turns infinite or
    // finite (a contact's ramp ending), so it is made again only then.
    if (d.sides.size() != static_cast<std::size_t>(m + n) || d.rows_of_A != m) {
        d.sides.assign(m + n, Sides::None);
        d.rows_of_A = m;
        d.layout_changed = true;
    }
    int n_eq = 0, n_in = 0, bound_sides = 0;
    for (int i = 0; i < m; ++i) {
        const Sides sides = lbA[i] == ubA[i] ? Sides::Equal : presentSides(lbA[i], ubA[i]);
        n_eq += sides == Sides::Equal ? 1 : 0;
        n_in += sides == Sides::Equal ? 0 : countSides(sides);
        d.layout_changed = d.layout_changed || d.sides[i] != sides;
        d.sides[i] = sides;
    }
    for (int i = 0; i < n; ++i) {
        const Sides sides = presentSides(lb[i], ub[i]);
        bound_sides += countSides(sides);
        d.layout_changed = d.layout_changed || d.sides[m + i] != sides;
        d.sides[m + i] = sides;
    }
    n_in += bound_sides;

    // Eigen's resize() allocates only when the size changes, so in steady
    // state (same sizes, same finite sides) nothing is allocated here. The
    // inequality rows keep the largest count seen, the unused ones padded
    // with 0 x + 1 >= 0, which always holds and never enters the active set.
    if (d.CE.rows() != n_eq || d.CE.cols() != n) {
        d.CE.resize(n_eq, n);
        d.ce0.resize(n_eq);
        d.layout_changed = true;
    }
    if (d.CI.rows() < n_in || d.CI.cols() != n) {
        d.CI.resize(std::max<Eigen::Index>(n_in, d.CI.cols() == n ? d.CI.rows() : 0), n);
        d.ci0.resize(d.CI.rows());
        d.layout_changed = true;
    }
    d.x.resize(n);

    // CI: the finite lower sides of the inequality rows (a x - lb >= 0), then
    // their finite upper sides (-a x + ub >= 0), then the variable bounds
    // (unit rows, written with the layout). Rows of A are copied in runs, as
    // column-major blocks.
    if (d.layout_changed) {
        d.ce_runs.clear();
        d.lower_runs.clear();
        d.upper_runs.clear();
        for (auto* runs : {&d.ce_runs, &d.lower_runs, &d.upper_runs})
            runs->reserve(m); // at most one run per row: allocates with a new layout only
        int ie = 0, ii = 0;
        for (int i = 0; i < m; ++i) {
            if (d.sides[i] == Sides::Equal)
                appendRow(d.ce_runs, i, ie++);
            else if (hasLower(d.sides[i]))
                appendRow(d.lower_runs, i, ii++);
        }
        for (int i = 0; i < m; ++i)
            if (d.sides[i] != Sides::Equal && hasUpper(d.sides[i]))
                appendRow(d.upper_runs, i, ii++);
        d.CI.bottomRows(d.CI.rows() - ii).setZero();
        for (int i = 0; i < n; ++i) {
            if (hasLower(d.sides[m + i]))
                d.CI(ii++, i) = 1.0;
            if (hasUpper(d.sides[m + i]))
                d.CI(ii++, i) = -1.0;
        }
        d.ci0.tail(d.ci0.size() - ii).setOnes();
        d.layout_changed = false;
    }
    for (const auto& run : d.ce_runs) {
        d.CE.middleRows(run.target, run.size) = A.middleRows(run.source, run.size);
        d.ce0.segment(run.target, run.size) = -lbA.segment(run.source, run.size);
    }
    for (const auto& run : d.lower_runs) {
        d.CI.middleRows(run.target, run.size) = A.middleRows(run.source, run.size);
        d.ci0.segment(run.target, run.size) = -lbA.segment(run.source, run.size);
    }
    for (const auto& run : d.upper_runs) {
        d.CI.middleRows(run.target, run.size) = -A.middleRows(run.source, run.size);
        d.ci0.segment(run.target, run.size) = ubA.segment(run.source, run.size);
    }
    int ii = n_in - bound_sides;
    for (int i = 0; i < n; ++i) {
        if (hasLower(d.sides[m + i]))
            d.ci0[ii++] = -lb[i];
        if (hasUpper(d.sides[m + i]))
            d.ci0[ii++] = ub[i];
    }

    EiquadprogFast_status status;
    try {
        // (Handing eiquadprog the inverse factor of H, is_inverse_provided_,
        // would spare its factorisation but allocates a temporary in every
        // solve, and eiquadprog 1.3 then starts from +H^-1 g.)
        d.qp.setMaxIter(iteration_budget_);
        status = d.qp.solve_quadprog(H, problem.getGradient(), d.CE, d.ce0, d.CI, d.ci0, d.x);
    } catch (const std::exception&) {
        return ReturnCode::NumericalFailure;
    }

    iterations_ = d.qp.getIteratios();
    switch (status) {
    case EIQUADPROG_FAST_OPTIMAL:
        if (!d.x.allFinite() || !holds(problem, d.x, d.Ax, d.row_size) ||
            !isOptimal(d.qp, H, problem.getGradient(), d.CE, d.ce0, d.CI, d.ci0, d.x, d.residual))
            return ReturnCode::NumericalFailure;
        solution_ = d.x;
        d.guess.reserve(n, m);
        d.guess.remember(problem, d.x);
        return ReturnCode::Success;
    // With a positive definite H the cost is bounded below: eiquadprog says
    // UNBOUNDED when no primal or dual step can satisfy a violated
    // constraint, i.e. when the constraints are infeasible.
    case EIQUADPROG_FAST_INFEASIBLE:
    case EIQUADPROG_FAST_UNBOUNDED: return ReturnCode::PrimalInfeasible;
    case EIQUADPROG_FAST_MAX_ITER_REACHED: return ReturnCode::MaxIterationsReached;
    // Linearly dependent equalities: eiquadprog stops without telling
    // whether they contradict each other; contradictory ones (ce0 not in the
    // span of CE's rows, the rank grows with it) have no solution.
    case EIQUADPROG_FAST_REDUNDANT_EQUALITIES:
        // (CE x + ce0 = 0 is CE x = -ce0.)
        return equalitiesContradict(d.CE, -d.ce0) ? ReturnCode::PrimalInfeasible : ReturnCode::NumericalFailure;
    default: return ReturnCode::NumericalFailure;
    }
}

} // namespace orca::optim
