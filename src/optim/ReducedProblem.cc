#include "optim/ReducedProblem.h"

#include <orca/constraint/GenericConstraint.h>
#include <orca/task/GenericTask.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace orca::optim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Equalities that disagree by more than this (relative) have no common solution.
constexpr double kInconsistency = 1e-9;

bool isEquality(double lower, double upper)
{
    return lower == upper;
}
} // namespace

bool ReducedProblem::isDeterminingRow(const constraint::GenericConstraint* constraint, int row) const
{
    for (const auto& block : determining_)
        if (block.constraint == constraint && row >= block.first_row && row < block.first_row + block.columns.size)
            return true;
    return false;
}

void ReducedProblem::classifyColumns(int size)
{
    free_index_.assign(size, 0);
    determined_row_.assign(size, -1);
    int d = 0;
    for (const auto& block : determining_)
        for (int k = 0; k < block.columns.size; ++k)
            determined_row_[block.columns.start + k] = d++;
    free_columns_.clear();
    nz_ = 0;
    for (int col = 0; col < size; ++col) {
        if (determined_row_[col] >= 0) {
            free_index_[col] = -1;
            continue;
        }
        free_index_[col] = nz_++;
        free_columns_.push_back(col);
    }
    T_D_.setZero(d, nz_);
    t_D_.setZero(d);
    // Runs of consecutive columns of one kind, each mapped by one block operation.
    runs_.clear();
    for (int col = 0; col < size; ++col) {
        const bool free = free_index_[col] >= 0;
        const int index = free ? free_index_[col] : determined_row_[col];
        if (!runs_.empty() && runs_.back().free == free && runs_.back().start + runs_.back().size == col &&
            runs_.back().index + runs_.back().size == index) {
            ++runs_.back().size;
            continue;
        }
        runs_.push_back({col, 1, free, index});
    }
}

void ReducedProblem::buildSubstitution()
{
    // Row k of a block: X[col_k] + sum_{free j} C(k, j) X[j] = b_k, so
    // X[col_k] = b_k - sum_j C(k, j) z_j.
    for (const auto& block : determining_) {
        const auto& function = block.constraint->getConstraintFunction();
        const int rows = block.columns.size;
        const int first = determined_row_[block.columns.start];
        int offset = 0;
        for (const auto& segment : block.constraint->getSegments()) {
            for (int j = 0; j < segment.size; ++j) {
                const int fi = free_index_[segment.start + j];
                if (fi >= 0)
                    T_D_.block(first, fi, rows, 1) = -function.C().block(block.first_row, offset + j, rows, 1);
            }
            offset += segment.size;
        }
        t_D_.segment(first, rows) = function.lowerBound().segment(block.first_row, rows);
    }
}

template <class Matrix>
void ReducedProblem::mapThroughT(const Matrix& C, const std::vector<Segment>& segments, Eigen::Ref<Eigen::MatrixXd> out,
                                 Eigen::Ref<Eigen::VectorXd> constant) const
{
    // X = T z + t: a free column of X is a column of z, a determined one the
    // row of T_D (and t_D) it is given by.
    out.setZero();
    constant.setZero();
    int offset = 0;
    for (const auto& segment : segments) {
        for (const auto& run : runs_) {
            const int begin = std::max(run.start, segment.start);
            const int end = std::min(run.start + run.size, segment.start + segment.size);
            if (begin >= end)
                continue;
            const auto columns = C.middleCols(offset + begin - segment.start, end - begin);
            const int index = run.index + begin - run.start;
            if (run.free) {
                out.middleCols(index, end - begin) += columns;
            } else {
                out.noalias() += columns * T_D_.middleRows(index, end - begin);
                constant.noalias() += columns * t_D_.segment(index, end - begin);
            }
        }
        offset += segment.size;
    }
}

template <class Matrix>
void ReducedProblem::mapThroughP(const Matrix& C, const std::vector<Segment>& segments,
                                 Eigen::Ref<Eigen::MatrixXd> out, Eigen::Ref<Eigen::VectorXd> offset_out) const
{
    // C times the rows of P (and p) that its columns occupy, segment by segment.
    out.setZero();
    offset_out.setZero();
    int offset = 0;
    for (const auto& segment : segments) {
        out.noalias() += C.middleCols(offset, segment.size) * P_.middleRows(segment.start, segment.size);
        offset_out.noalias() += C.middleCols(offset, segment.size) * p_.segment(segment.start, segment.size);
        offset += segment.size;
    }
}

template <class Visit>
void ReducedProblem::forEachRowBlock(const std::vector<constraint::GenericConstraint*>& constraints, bool equalities,
                                     Visit visit) const
{
    // Consecutive rows of one constraint that are all equalities (or all
    // inequalities), and not determining: one block each.
    for (const auto* c : constraints) {
        if (c->isBound())
            continue;
        const auto& function = c->getConstraintFunction();
        const auto wanted = [&](int i) {
            return !isDeterminingRow(c, i) &&
                   isEquality(function.lowerBound()[i], function.upperBound()[i]) == equalities;
        };
        for (int i = 0; i < function.rows();) {
            if (!wanted(i)) {
                ++i;
                continue;
            }
            int end = i + 1;
            while (end < function.rows() && wanted(end))
                ++end;
            visit(*c, i, end - i);
            i = end;
        }
    }
}

ReturnCode ReducedProblem::build(int size, const std::vector<task::GenericTask*>& tasks,
                                 const std::vector<constraint::GenericConstraint*>& constraints)
{
    classifyColumns(size);
    buildSubstitution();

    // The variable bounds on X, intersected (as Problem does).
    Eigen::VectorXd& lb = x_lb_;
    Eigen::VectorXd& ub = x_ub_;
    lb.setConstant(size, -kInf);
    ub.setConstant(size, kInf);
    for (const auto* c : constraints) {
        if (!c->isBound())
            continue;
        const auto& function = c->getConstraintFunction();
        int offset = 0;
        for (const auto& segment : c->getSegments()) {
            lb.segment(segment.start, segment.size) =
                lb.segment(segment.start, segment.size).cwiseMax(function.lowerBound().segment(offset, segment.size));
            ub.segment(segment.start, segment.size) =
                ub.segment(segment.start, segment.size).cwiseMin(function.upperBound().segment(offset, segment.size));
            offset += segment.size;
        }
    }

    // Crossed bounds have no solution: say so rather than let a solver search.
    if ((lb.array() > ub.array()).any())
        return ReturnCode::PrimalInfeasible;
    for (const auto* c : constraints)
        if ((c->getConstraintFunction().lowerBound().array() > c->getConstraintFunction().upperBound().array()).any())
            return ReturnCode::PrimalInfeasible;

    // 2. The remaining equalities on z: B z = c.
    int equalities = 0, inequalities = 0;
    for (const auto* c : constraints) {
        if (c->isBound())
            continue;
        const auto& function = c->getConstraintFunction();
        for (int i = 0; i < function.rows(); ++i) {
            if (isDeterminingRow(c, i))
                continue;
            (isEquality(function.lowerBound()[i], function.upperBound()[i]) ? equalities : inequalities) += 1;
        }
    }
    for (int col = 0; col < size; ++col) {
        if (isEquality(lb[col], ub[col]))
            ++equalities;
        else if (std::isfinite(lb[col]) || std::isfinite(ub[col]))
            ++inequalities;
    }
    B_.resize(equalities, nz_);
    c_.resize(equalities);
    int row = 0;
    forEachRowBlock(constraints, true, [&](const constraint::GenericConstraint& c, int first, int rows) {
        const auto& function = c.getConstraintFunction();
        auto constant = c_.segment(row, rows);
        mapThroughT(function.C().middleRows(first, rows), c.getSegments(), B_.middleRows(row, rows), constant);
        // The determined columns' constant part moves to the right-hand side.
        constant = function.lowerBound().segment(first, rows) - constant;
        row += rows;
    });
    for (int col = 0; col < size; ++col) {
        if (!isEquality(lb[col], ub[col]))
            continue;
        const int d = determined_row_[col];
        if (d >= 0) {
            B_.row(row) = T_D_.row(d);
            c_[row++] = lb[col] - t_D_[d];
        } else {
            B_.row(row).setZero();
            B_(row, free_index_[col]) = 1.0;
            c_[row++] = lb[col];
        }
    }

    // The null space of B and the minimum-norm z0 with B z0 = c, from the
    // Householder reflectors of the QR of B' (Q itself is never formed).
    int rank = 0;
    z0_.setZero(nz_);
    if (equalities > 0) {
        qr_.compute(B_.transpose());
        rank = static_cast<int>(qr_.rank());
        N_.setZero(nz_, nz_ - rank);
        N_.bottomRows(nz_ - rank).setIdentity();
        qr_.householderQ().applyThisOnTheLeft(N_, q_workspace_);
        u_.resize(equalities);
        u_.noalias() = qr_.colsPermutation().transpose() * c_;
        qr_.matrixQR().topLeftCorner(rank, rank).triangularView<Eigen::Upper>().transpose().solveInPlace(
            u_.head(rank));
        // (An nz x 1 matrix, not a vector: Eigen applies reflectors to a
        // vector through temporaries. A workspace per shape: each is resized
        // to the columns it is applied to.)
        z0_column_.setZero(nz_, 1);
        z0_column_.topRows(rank) = u_.head(rank);
        qr_.householderQ().applyThisOnTheLeft(z0_column_, z_workspace_);
        z0_ = z0_column_.col(0);
        // Rows beyond the rank must agree with the others.
        residual_.resize(equalities);
        residual_.noalias() = B_ * z0_;
        residual_ -= c_;
        if (!(residual_.cwiseAbs().maxCoeff() <= kInconsistency * (1.0 + c_.cwiseAbs().maxCoeff())))
            return ReturnCode::PrimalInfeasible;
    } else {
        N_.setIdentity(nz_, nz_);
    }
    const int ny = nz_ - rank;
    const auto& N = N_;

    // 3. X = P y + p.
    P_.resize(size, ny);
    p_.resize(size);
    PD_.resize(T_D_.rows(), ny);
    PD_.noalias() = T_D_ * N;
    for (int col = 0; col < size; ++col) {
        const int fi = free_index_[col];
        if (fi >= 0) {
            P_.row(col) = N.row(fi);
            p_[col] = z0_[fi];
        } else {
            const int d = determined_row_[col];
            P_.row(col) = PD_.row(d);
            p_[col] = T_D_.row(d).dot(z0_) + t_D_[d];
        }
    }

    // The cost on y, task by task, in buffers sized for the largest task.
    auto& H = reduced_.H_;
    auto& g = reduced_.g_;
    H.setZero(ny, ny);
    g.setZero(ny);
    int largest = 0;
    for (const auto* task : tasks)
        largest = std::max(largest, task->getEuclidianNorm().rows());
    EP_.resize(largest, ny);
    WEP_.resize(largest, ny);
    Ep_.resize(largest);
    for (const auto* task : tasks) {
        const double w = task->getEffectiveWeight();
        if (w == 0.0)
            continue;
        const auto& norm = task->getEuclidianNorm();
        const int rows = norm.rows();
        const auto& W = norm.getNormWeights();
        if (norm.isIdentity() && rows == size && (W.array() == W[0]).all()) {
            // A uniform regularisation of all of X (the controller's global
            // one): P'P = N'N + PD'PD = I + PD'PD, N having orthonormal columns.
            const double c = w * W[0];
            H.diagonal().array() += c;
            H.noalias() += c * PD_.transpose() * PD_;
            Ep_.head(size) = p_ + norm.f();
            g.noalias() += c * P_.transpose() * Ep_.head(size);
            continue;
        }
        auto EP = EP_.topRows(rows);
        auto WEP = WEP_.topRows(rows);
        auto Ep = Ep_.head(rows);
        if (norm.isIdentity()) { // E = I: the rows of P themselves, no product
            int r = 0;
            for (const auto& segment : task->getSegments()) {
                EP.middleRows(r, segment.size) = P_.middleRows(segment.start, segment.size);
                Ep.segment(r, segment.size) = p_.segment(segment.start, segment.size);
                r += segment.size;
            }
        } else {
            mapThroughP(norm.E(), task->getSegments(), EP, Ep);
        }
        Ep += norm.f();
        // H += w (EP)' W (EP), g += w (EP)' W (Ep + f)
        WEP.noalias() = norm.getNormWeights().asDiagonal() * EP;
        H.noalias() += w * EP.transpose() * WEP;
        g.noalias() += w * WEP.transpose() * Ep;
    }

    // Inequalities on y: every inequality row and every (non-fixed) bound of X.
    auto& A = reduced_.A_;
    auto& lbA = reduced_.lbA_;
    auto& ubA = reduced_.ubA_;
    A.resize(inequalities, ny);
    lbA.resize(inequalities);
    ubA.resize(inequalities);
    row = 0;
    forEachRowBlock(constraints, false, [&](const constraint::GenericConstraint& c, int first, int rows) {
        const auto& function = c.getConstraintFunction();
        auto offset = lbA.segment(row, rows); // C p, then the shifted bounds
        mapThroughP(function.C().middleRows(first, rows), c.getSegments(), A.middleRows(row, rows), offset);
        ubA.segment(row, rows) = function.upperBound().segment(first, rows) - offset;
        lbA.segment(row, rows) = function.lowerBound().segment(first, rows) - offset;
        row += rows;
    });
    for (int col = 0; col < size; ++col) {
        if (isEquality(lb[col], ub[col]) || !(std::isfinite(lb[col]) || std::isfinite(ub[col])))
            continue;
        A.row(row) = P_.row(col);
        lbA[row] = lb[col] - p_[col];
        ubA[row] = ub[col] - p_[col];
        ++row;
    }
    reduced_.lb_.setConstant(ny, -kInf); // every bound is a row now
    reduced_.ub_.setConstant(ny, kInf);
    return ReturnCode::Success;
}

ReturnCode ReducedProblem::checkDeterminedSolution() const
{
    // Each row reads lbA <= 0 <= ubA here.
    const double tolerance = 1e-9 * (1.0 + p_.cwiseAbs().maxCoeff());
    const bool holds = (reduced_.lbA_.array() <= tolerance).all() && (reduced_.ubA_.array() >= -tolerance).all();
    return holds ? ReturnCode::Success : ReturnCode::PrimalInfeasible;
}

void ReducedProblem::recover(const Eigen::VectorXd& y, Eigen::VectorXd& x) const
{
    x = p_;
    x.noalias() += P_ * y;
}

} // namespace orca::optim
