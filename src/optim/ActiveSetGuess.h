#pragma once

#include <orca/optim/Problem.h>

#include <Eigen/Core>

#include <vector>

namespace orca::optim {

/// A QP solved by guessing its active set, for when good guesses are at
/// hand: the active set of the last solution remembered (the last cycle's
/// of this QP, or of this level of a cascade), else the constraints at a
/// bound at a given point (for a level of a cascade, the level above's
/// solution; for a controller's QP, the last cycle's). The
/// guessed rows are held as equalities,
///     min 1/2 u'H u + g'u  s.t.  C u = d,
/// solved through the Cholesky factor of H (H = L L', Y = L^-1 C',
/// Y'Y lambda = d + Y' L^-1 g, u = L^-T (Y lambda - L^-1 g)), and the result
/// kept only if it meets the optimality conditions of the whole QP: every
/// row and bound holds, the guessed ones at their bound, and every
/// multiplier has the sign of its side (lambda >= 0 on a lower bound, <= 0
/// on an upper one, either on an equality). H being positive definite, such
/// a u is the minimiser. Otherwise (a constraint the guess missed or one it
/// should have let go, a guess that no longer matches the bounds, H or
/// C'H^-1C not positive definite) the guess is repaired a few times, as an
/// active-set method would: the row whose multiplier has the most wrong sign
/// let go, or else the most violated row or bound added; failing that,
/// solve() says no and the caller asks a backend.
///
/// A level of a cascade also holds the levels above, G u = h: those rows are
/// held in every guess, as equalities (a null-space elimination of them,
/// LowerLevelElimination, is then left to the rare level the guess misses).
/// Allocates only in reserve().
class ActiveSetGuess {
public:
    /// The minimiser into u (of the problem's size already) when the active
    /// set remembered for a problem of these sizes, or the one at `at`, is
    /// the optimum's (either repaired a few times).
    bool solve(const Problem& problem, const Eigen::VectorXd& at, Eigen::VectorXd& u)
    {
        return solve(problem, problem.getHessian(), problem.getGradient(), Eigen::MatrixXd(), Eigen::VectorXd(), at, u);
    }
    /// The same with the cost 1/2 u'H u + g'u in place of the problem's (of
    /// which only the rows and bounds are read), and G u = h held too.
    bool solve(const Problem& problem, const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
               const Eigen::Ref<const Eigen::MatrixXd>& G, const Eigen::Ref<const Eigen::VectorXd>& h,
               const Eigen::VectorXd& at, Eigen::VectorXd& u);
    /// Keeps the active set at `solution` (a backend's) for the next solve,
    /// with `held` rows held besides.
    void remember(const Problem& problem, const Eigen::VectorXd& solution, Eigen::Index held = 0);
    /// Makes the buffers for problems of n variables and up to m rows now.
    void reserve(Eigen::Index n, Eigen::Index m);

private:
    /// A constraint at a bound: a row of A (index < m) or a variable (m + j),
    /// and its side: +1 lower, -1 upper, 0 both (an equality).
    struct Active {
        int index;
        int side;
    };
    /// The constraints at a bound at `point` into `active`; false if more
    /// than `capacity` (n less the held rows; more is degenerate: the
    /// backend's to sort out).
    bool gather(const Problem& problem, const Eigen::VectorXd& point, Eigen::Index capacity,
                std::vector<Active>& active);
    /// What would change a refused guess: let a guessed row go (its
    /// multiplier has the wrong sign), hold one more (violated), or nothing.
    struct Repair {
        enum class Kind { None, Drop, Add } kind = Kind::None;
        std::size_t position = 0; ///< Drop: in the guess
        Active added{0, 0};       ///< Add
    };
    /// The QP with G's rows and `active` held, into u, if it is the optimum
    /// (H's factor and w already made by solve()); otherwise the repair.
    bool solveWith(const Problem& problem, const Eigen::Ref<const Eigen::MatrixXd>& G,
                   const Eigen::Ref<const Eigen::VectorXd>& h, const std::vector<Active>& active, Eigen::VectorXd& u,
                   Repair& repair);
    /// solveWith, the guess repaired up to kRepairs times.
    bool solveRepairing(const Problem& problem, const Eigen::Ref<const Eigen::MatrixXd>& G,
                        const Eigen::Ref<const Eigen::VectorXd>& h, std::vector<Active>& active, Eigen::VectorXd& u);

    std::vector<Active> at_, remembered_;
    Eigen::Index remembered_n_ = -1, remembered_m_ = -1; ///< the sizes of the problem remembered_ is of (-1: none)
    // n x n, n: the variables (k <= n rows held: G's, then the active ones;
    // their first k rows or columns).
    Eigen::MatrixXd L_;              ///< H's Cholesky factor
    Eigen::MatrixXd C_, Y_, S_;      ///< the held rows, L^-1 C', Y'Y
    Eigen::VectorXd d_, w_, lambda_; ///< their values, L^-1 g, the multipliers
    Eigen::VectorXd Au_;             ///< A at a point (its first m entries)
    Eigen::VectorXd Gu_;             ///< G at a point (its first rows)
};

} // namespace orca::optim
