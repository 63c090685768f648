#include "optim/ActiveSetGuess.h"

#include "math/Cholesky.h"
#include "optim/AbsentBound.h"

#include <orca/optim/Problem.h>

#include <algorithm>
#include <cmath>

namespace orca::optim {

namespace {
// A row is taken as active where the point is this close to its bound,
// relative to the bound's size: the point comes from a solve at the
// backends' tolerances (1e-9).
constexpr double kActiveTolerance = 1e-7;
// The result's rows must hold, and its multipliers have their sign, to
// this tolerance relative to the size of their terms: the guess's solve is
// direct, its errors are round-off.
constexpr double kOptimalityTolerance = 1e-10;
// How many times a refused guess is repaired (a row let go or added) before
// the backend is asked: a guess from the last cycle or the level above is
// most often a row or two off the optimum's.
constexpr int kRepairs = 3;

/// +1 (at its lower side), -1 (at its upper side), 0 (an equality) or 2
/// (inactive) for a value between two bounds.
int sideAt(double value, double lower, double upper)
{
    if (lower == upper)
        return 0;
    if (lower > -kInfiniteBound && value - lower <= kActiveTolerance * (1.0 + std::abs(lower)))
        return 1;
    if (upper < kInfiniteBound && upper - value <= kActiveTolerance * (1.0 + std::abs(upper)))
        return -1;
    return 2;
}

/// How far value is outside [lower, upper], in tolerances relative to the
/// size of the terms that make the value (up to 1 is round-off, forgiven);
/// negative inside.
double violation(double value, double lower, double upper, double size)
{
    return std::max(lower - value, value - upper) / (kOptimalityTolerance * (1.0 + size));
}

/// lower <= value <= upper, to the tolerance.
bool holds(double value, double lower, double upper, double size)
{
    return violation(value, lower, upper, size) <= 1.0;
}
} // namespace

void ActiveSetGuess::reserve(Eigen::Index n, Eigen::Index m)
{
    // At most n rows can be active in a non-degenerate guess, so the
    // matrices are sized by n only, and used through blocks.
    if (C_.cols() != n) {
        C_.resize(n, n);
        Y_.resize(n, n);
        S_.resize(n, n);
        L_.resize(n, n);
        d_.resize(n);
        lambda_.resize(n);
        w_.resize(n);
    }
    at_.reserve(static_cast<std::size_t>(n));
    remembered_.reserve(static_cast<std::size_t>(n));
    if (Au_.size() < m)
        Au_.resize(m);
    if (Gu_.size() < n)
        Gu_.resize(n);
}

bool ActiveSetGuess::gather(const Problem& problem, const Eigen::VectorXd& point, Eigen::Index capacity,
                            std::vector<Active>& active)
{
    const auto& A = problem.getConstraintMatrix();
    const auto& lb = problem.getVariableLowerBound();
    const auto& ub = problem.getVariableUpperBound();
    const Eigen::Index n = problem.getNumberOfVariables();
    const Eigen::Index m = problem.getNumberOfConstraints();
    active.clear();
    const auto add = [&](Eigen::Index index, int side) {
        if (side == 2)
            return true;
        if (static_cast<Eigen::Index>(active.size()) == capacity)
            return false;
        active.push_back({static_cast<int>(index), side}); // (within the reserved capacity)
        return true;
    };
    auto Ap = Au_.head(m);
    Ap.noalias() = A * point;
    for (Eigen::Index i = 0; i < m; ++i)
        if (!add(i, sideAt(Ap[i], problem.getLowerBound()[i], problem.getUpperBound()[i])))
            return false;
    for (Eigen::Index j = 0; j < n; ++j)
        if (!add(m + j, sideAt(point[j], lb[j], ub[j])))
            return false;
    return true;
}

bool ActiveSetGuess::solve(const Problem& problem, const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                           const Eigen::Ref<const Eigen::MatrixXd>& G, const Eigen::Ref<const Eigen::VectorXd>& h,
                           const Eigen::VectorXd& at, Eigen::VectorXd& u)
{
    const Eigen::Index n = problem.getNumberOfVariables();
    const Eigen::Index m = problem.getNumberOfConstraints();
    const Eigen::Index held = G.rows();
    if (at.size() != n || u.size() != n || n == 0 || C_.cols() != n || Au_.size() < m || H.rows() != n ||
        g.size() != n || held > n || (held > 0 && G.cols() != n) || h.size() != held)
        return false;
    // What every guess shares: H = L L', w = L^-1 g.
    auto L = L_.topLeftCorner(n, n);
    L = H;
    if (!math::choleskyInPlace(L))
        return false;
    auto w = w_.head(n);
    w = g;
    math::solveLowerInPlace(L, w);

    // First the active set remembered, this QP's (or this level's) last
    // one: from cycle to cycle it changes by a row or two, where the point
    // given may have many more at their bound (a level above's optimum
    // holds rows that the level below lets go). Then the set at `at`.
    const Eigen::Index capacity = n - held;
    if (remembered_n_ == n && remembered_m_ == m && static_cast<Eigen::Index>(remembered_.size()) <= capacity) {
        at_ = remembered_; // (within the reserved capacity)
        if (solveRepairing(problem, G, h, at_, u)) {
            remembered_ = at_;
            return true;
        }
    }
    if (!gather(problem, at, capacity, at_) || !solveRepairing(problem, G, h, at_, u))
        return false;
    remembered_ = at_;
    remembered_n_ = n;
    remembered_m_ = m;
    return true;
}

void ActiveSetGuess::remember(const Problem& problem, const Eigen::VectorXd& solution, Eigen::Index held)
{
    const Eigen::Index n = problem.getNumberOfVariables();
    const Eigen::Index m = problem.getNumberOfConstraints();
    const bool gathered =
        solution.size() == C_.cols() && Au_.size() >= m && gather(problem, solution, n - held, remembered_);
    // (an empty set is an active set too: nothing remembered is marked by the sizes)
    remembered_n_ = gathered ? n : -1;
    remembered_m_ = gathered ? m : -1;
}

bool ActiveSetGuess::solveRepairing(const Problem& problem, const Eigen::Ref<const Eigen::MatrixXd>& G,
                                    const Eigen::Ref<const Eigen::VectorXd>& h, std::vector<Active>& active,
                                    Eigen::VectorXd& u)
{
    Repair repair;
    for (int attempt = 0;; ++attempt) {
        if (solveWith(problem, G, h, active, u, repair))
            return true;
        if (attempt == kRepairs || repair.kind == Repair::Kind::None)
            return false;
        if (repair.kind == Repair::Kind::Drop) {
            active.erase(active.begin() + static_cast<std::ptrdiff_t>(repair.position));
        } else {
            if (static_cast<Eigen::Index>(active.size()) + G.rows() == problem.getNumberOfVariables())
                return false;
            active.push_back(repair.added); // (within the reserved capacity)
        }
    }
}

bool ActiveSetGuess::solveWith(const Problem& problem, const Eigen::Ref<const Eigen::MatrixXd>& G,
                               const Eigen::Ref<const Eigen::VectorXd>& h, const std::vector<Active>& active,
                               Eigen::VectorXd& u, Repair& repair)
{
    repair.kind = Repair::Kind::None;
    const auto& A = problem.getConstraintMatrix();
    const auto& lbA = problem.getLowerBound();
    const auto& ubA = problem.getUpperBound();
    const auto& lb = problem.getVariableLowerBound();
    const auto& ub = problem.getVariableUpperBound();
    const Eigen::Index n = problem.getNumberOfVariables();
    const Eigen::Index m = problem.getNumberOfConstraints();
    const Eigen::Index held = G.rows();
    const auto k = held + static_cast<Eigen::Index>(active.size());
    // G's rows, then the guessed ones, each at the bound of its side; a
    // guess whose side no longer matches the bounds (an equality that has
    // opened, a side that has gone) is refused: its multiplier's sign would
    // be unchecked.
    if (held > 0) {
        C_.topRows(held) = G;
        d_.head(held) = h;
    }
    for (Eigen::Index a = held; a < k; ++a) {
        const auto [index, side] = active[static_cast<std::size_t>(a - held)];
        const bool row = index < m;
        const double lower = row ? lbA[index] : lb[index - m];
        const double upper = row ? ubA[index] : ub[index - m];
        if ((side == 0) != (lower == upper) || (side > 0 && !(lower > -kInfiniteBound)) ||
            (side < 0 && !(upper < kInfiniteBound)))
            return false;
        if (row) {
            C_.row(a) = A.row(index);
        } else {
            C_.row(a).setZero();
            C_(a, index - m) = 1.0;
        }
        d_[a] = side >= 0 ? lower : upper;
    }

    const auto L = L_.topLeftCorner(n, n);
    const auto w = w_.head(n);
    u = -w;
    if (k > 0) {
        // Y = L^-1 C', S = Y'Y, S lambda = d + Y'w, u = L^-T (Y lambda - w).
        auto Y = Y_.leftCols(k);
        Y = C_.topRows(k).transpose();
        math::solveLowerInPlace(L, Y);
        auto S = S_.topLeftCorner(k, k);
        S.noalias() = Y.transpose() * Y;
        auto lambda = lambda_.head(k);
        lambda = d_.head(k);
        lambda.noalias() += Y.transpose() * w;
        if (!math::choleskyInPlace(S))
            return false;
        math::solveLowerInPlace(S, lambda);
        math::solveLowerTransposedInPlace(S, lambda);
        u.noalias() += Y * lambda;
        // Each guessed row's multiplier with the sign of its side, relative
        // to the size of the stationarity terms (H u + g = C' lambda); the
        // most wrong one's row is the one to let go.
        const double scale = 1.0 + lambda.cwiseAbs().maxCoeff();
        double most_wrong = -kOptimalityTolerance * scale;
        for (Eigen::Index a = held; a < k; ++a) {
            const auto& guessed = active[static_cast<std::size_t>(a - held)];
            if (guessed.side != 0 && guessed.side * lambda[a] < most_wrong) {
                most_wrong = guessed.side * lambda[a];
                repair.kind = Repair::Kind::Drop;
                repair.position = static_cast<std::size_t>(a - held);
            }
        }
        if (repair.kind == Repair::Kind::Drop)
            return false;
    }
    math::solveLowerTransposedInPlace(L, u);
    if (!u.allFinite())
        return false;

    // Every row and bound holds at u, the held ones at their value (which a
    // singular C'H^-1C that still factorised would not ensure); the most
    // violated one, relative to its tolerance, is the one to hold. A row's
    // tolerance scales with the size of its terms, |u| sum_j |A_ij|, taken
    // only for the rows that need it: those outside their bounds, and the
    // held ones (the others hold whatever their size).
    const double u_size = u.cwiseAbs().maxCoeff();
    auto Au = Au_.head(m);
    Au.noalias() = A * u;
    const auto row_size = [&](Eigen::Index i) { return u_size * A.row(i).cwiseAbs().sum(); };
    double most_violated = 1.0;
    const auto check = [&](int index, double value, double lower, double upper, auto size) {
        if (value >= lower && value <= upper)
            return;
        const double by = violation(value, lower, upper, size());
        if (by > most_violated) {
            most_violated = by;
            repair.kind = Repair::Kind::Add;
            repair.added = {index, lower == upper ? 0 : value < lower ? 1 : -1};
        }
    };
    for (Eigen::Index i = 0; i < m; ++i)
        check(static_cast<int>(i), Au[i], lbA[i], ubA[i], [&] { return row_size(i); });
    for (Eigen::Index j = 0; j < n; ++j)
        check(static_cast<int>(m + j), u[j], lb[j], ub[j], [&] { return u_size; });
    if (repair.kind == Repair::Kind::Add)
        return false;
    if (held > 0) {
        auto Gu = Gu_.head(held);
        Gu.noalias() = G * u;
        for (Eigen::Index i = 0; i < held; ++i)
            if (!holds(Gu[i], h[i], h[i], u_size * G.row(i).cwiseAbs().sum()))
                return false;
    }
    for (Eigen::Index a = held; a < k; ++a) {
        const int index = active[static_cast<std::size_t>(a - held)].index;
        const double value = index < m ? Au[index] : u[index - m];
        const double size = index < m ? row_size(index) : u_size;
        if (!holds(value, d_[a], d_[a], size))
            return false;
    }
    return true;
}

} // namespace orca::optim
