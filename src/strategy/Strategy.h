#pragma once

#include <orca/formulation/Formulation.h>
#include <orca/optim/Problem.h>
#include <orca/optim/QPSolver.h>
#include <orca/optim/QPSolverImplType.h>
#include <orca/optim/ReturnCode.h>
#include <orca/strategy/ResolutionStrategy.h>

#include "optim/QPAssembler.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace orca::optim {

/// How a cycle's formulation becomes X: which QPs, of which rows, in which
/// order. Each strategy assembles its QPs with one QPAssembler and solves
/// them with its backends, which keep their warm starts from cycle to cycle.
class Strategy {
public:
    static std::unique_ptr<Strategy> create(ResolutionStrategy strategy, QPSolverImplType solver);
    virtual ~Strategy() = default;
    Strategy(const Strategy&) = delete;
    Strategy& operator=(const Strategy&) = delete;

    virtual ResolutionStrategy type() const = 0;
    /// The X the strategy's QPs give for `formulation`, into x. Never throws;
    /// allocates only when sizes change.
    virtual ReturnCode solve(const Formulation& formulation, Eigen::VectorXd& x) = 0;

    /// Whether the QPs are on the reduced variables (the default) or on X.
    void setProblemReduction(bool reduce) { assembler_.setReduction(reduce); }
    bool getProblemReduction() const { return assembler_.reduction(); }
    /// The first QP's backend; a strategy with several QPs gives its
    /// tolerance and budgets to the others.
    QPSolver& solver() { return *solver_; }
    const QPSolver& solver() const { return *solver_; }
    /// The last QP the last solve solved (the first one when it failed before).
    virtual const Problem& solvedProblem() const { return assembler_.problem(); }
    /// How many QPs the last solve solved.
    int solvedLevels() const { return solved_levels_; }
    /// Why the last solve gave InvalidInput, when the assembler refused rows.
    const std::string& error() const { return assembler_.error(); }

protected:
    explicit Strategy(QPSolverImplType solver) : solver_(QPSolver::create(solver)) {}

    /// The first (or only) QP: the cost of `cost` under every constraint of
    /// the formulation, assembled, solved by solver(), and its solution
    /// mapped back to X into x. When the equalities determine X there is
    /// nothing to solve, only to check: the QP then has no variable.
    ReturnCode solveFirstLevel(const std::vector<WeightedRows>& cost, const Formulation& formulation,
                               Eigen::VectorXd& x)
    {
        return solveFirstLevel(nullptr, cost, formulation, x);
    }
    /// The first level of a cascade: the cost of `shared` (which every level
    /// has, kept by the assembler for the levels below) and `cost`.
    ReturnCode solveFirstLevel(const std::vector<WeightedRows>* shared, const std::vector<WeightedRows>& cost,
                               const Formulation& formulation, Eigen::VectorXd& x);

    QPAssembler assembler_;
    std::unique_ptr<QPSolver> solver_;
    int solved_levels_ = 0;
};

} // namespace orca::optim
