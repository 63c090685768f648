#include "optim/ReducedProblem.h"

#include "math/AddGram.h"
#include "math/Gather.h"
#include "math/SubtractScaled.h"

#include <orca/constraint/GenericConstraint.h>
#include <orca/task/GenericTask.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace orca::optim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Up to this many rows, a matrix on X is mapped to y row by row, also when
// its rows go to a column-major block.
constexpr Eigen::Index kFewRows = 24;

bool isEquality(double lower, double upper)
{
    return lower == upper;
}

/// visit(run, first, size, index) for each piece of the columns `segments`
/// of X that falls in one run: `first` is where the piece starts among those
/// columns (a column of the task's or constraint's matrix), `index` where it
/// starts in the run's target.
template <class Runs, class Visit>
void forEachPiece(const Runs& runs, const std::vector<Segment>& segments, Visit visit)
{
    int offset = 0;
    for (const auto& segment : segments) {
        for (const auto& run : runs) {
            const int begin = std::max(run.start, segment.start);
            const int end = std::min(run.start + run.size, segment.start + segment.size);
            if (begin < end)
                visit(run, offset + begin - segment.start, end - begin, run.index + begin - run.start);
        }
        offset += segment.size;
    }
}
} // namespace

ReducedProblem::RowRange ReducedProblem::determiningRows(const constraint::GenericConstraint* constraint) const
{
    for (const auto& block : determining_)
        if (block.constraint == constraint)
            return {block.first_row, block.first_row + block.columns.size};
    return {0, 0};
}

void ReducedProblem::appendColumn(std::vector<Run>& runs, int column, bool copied, int index)
{
    if (!runs.empty()) {
        auto& last = runs.back();
        if (last.copied == copied && last.start + last.size == column && last.index + last.size == index) {
            ++last.size;
            return;
        }
    }
    runs.push_back({column, 1, copied, index});
}

void ReducedProblem::classifyColumns(int size)
{
    // The layout depends on the size and the determining blocks only: made
    // again when they change.
    if (size == classified_size_)
        return;
    classified_size_ = size;
    p_layout_stale_ = true;
    substitution_segments_.clear(); // T_D is zeroed below
    free_index_.assign(size, 0);
    determined_row_.assign(size, -1);
    int d = 0;
    for (const auto& block : determining_)
        for (int k = 0; k < block.columns.size; ++k)
            determined_row_[block.columns.start + k] = d++;
    nz_ = 0;
    t_runs_.clear();
    for (int col = 0; col < size; ++col) {
        const bool free = determined_row_[col] < 0;
        free_index_[col] = free ? nz_++ : -1;
        appendColumn(t_runs_, col, free, free ? free_index_[col] : determined_row_[col]);
    }
    T_D_.setZero(d, nz_);
    t_D_.setZero(d);
}

void ReducedProblem::buildSubstitution()
{
    // Each cycle writes the determining constraints' columns of T_D; the
    // others stay 0 unless those columns change (X keeping its size).
    bool same_columns = substitution_segments_.size() == determining_.size();
    for (std::size_t b = 0; same_columns && b < determining_.size(); ++b) {
        const auto& now = determining_[b].constraint->getSegments();
        const auto& before = substitution_segments_[b];
        same_columns = now.size() == before.size() &&
                       std::equal(now.begin(), now.end(), before.begin(), [](const Segment& x, const Segment& y) {
                           return x.start == y.start && x.size == y.size;
                       });
    }
    if (!same_columns) {
        T_D_.setZero();
        substitution_segments_.clear();
        // A block whose constraint has no free column (tau_fb = 0) leaves
        // its rows of T_D zero: X there is the constant t_D.
        constant_row_.assign(T_D_.rows(), 0);
        for (const auto& block : determining_) {
            substitution_segments_.push_back(block.constraint->getSegments());
            bool constant = true;
            for (const auto& segment : block.constraint->getSegments())
                for (int j = 0; j < segment.size; ++j)
                    constant = constant && free_index_[segment.start + j] < 0;
            const int first = determined_row_[block.columns.start];
            std::fill_n(constant_row_.begin() + first, block.columns.size, constant ? 1 : 0);
        }
    }
    // Row k of a block: X[col_k] + sum_{free j} C(k, j) X[j] = b_k, so
    // X[col_k] = b_k - sum_j C(k, j) z_j.
    for (const auto& block : determining_) {
        const auto& function = block.constraint->getConstraintFunction();
        const int rows = block.columns.size;
        const int first = determined_row_[block.columns.start];
        int offset = 0;
        for (const auto& segment : block.constraint->getSegments()) {
            // Consecutive free columns go to consecutive columns of T_D: one
            // block each.
            for (int j = 0; j < segment.size;) {
                const int fi = free_index_[segment.start + j];
                if (fi < 0) {
                    ++j;
                    continue;
                }
                int count = 1;
                while (j + count < segment.size && free_index_[segment.start + j + count] == fi + count)
                    ++count;
                T_D_.middleCols(fi, count).middleRows(first, rows) =
                    -function.C().block(block.first_row, offset + j, rows, count);
                j += count;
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
    // row of T_D (and t_D) it is given by. (out is zeroed by the caller, as
    // part of a larger block: zeroing it here would take a call per column.)
    constant.setZero();
    forEachPiece(t_runs_, segments, [&](const Run& run, int first, int size, int index) {
        const auto columns = C.middleCols(first, size);
        if (run.copied) {
            out.middleCols(index, size) += columns;
            return;
        }
        // Only the nonzero columns of C on nonzero rows of T_D count in the
        // product (the floating-base rows of the dynamics touch tau_fb alone
        // among the torques, and tau_fb = t_D): the others add C t_D alone.
        const auto multiplied = [&](int k) { return !constant_row_[index + k] && !columns.col(k).isZero(0.0); };
        for (int k = 0; k < size; ++k)
            if (constant_row_[index + k])
                constant.noalias() += columns.col(k) * t_D_[index + k];
        for (int k = 0; k < size;) {
            if (!multiplied(k)) {
                ++k;
                continue;
            }
            int last = k + 1;
            while (last < size && multiplied(last))
                ++last;
            out.noalias() += columns.middleCols(k, last - k) * T_D_.middleRows(index + k, last - k);
            constant.noalias() += columns.middleCols(k, last - k) * t_D_.segment(index + k, last - k);
            k = last;
        }
    });
}

template <class Matrix, class Out>
void ReducedProblem::mapThroughP(const Matrix& C, const std::vector<Segment>& segments,
                                 const Eigen::MatrixBase<Out>& out_, Eigen::Ref<Eigen::VectorXd> offset_out) const
{
    auto& out = const_cast<Eigen::MatrixBase<Out>&>(out_).derived();
    // C's columns on unit rows of P are copied to their column of y (p is 0
    // there); those on dense rows are multiplied by those rows of P, either
    // row by row (a task's or a constraint's few rows) or as one product.
    if constexpr (!Out::IsRowMajor) {
        if (C.rows() <= kFewRows) { // made row by row as below, then copied
            if (rows_.rows() < C.rows() || rows_.cols() != P_dense_.cols())
                rows_.resize(std::max<Eigen::Index>(rows_.rows(), C.rows()), P_dense_.cols());
            auto rows = rows_.topRows(C.rows());
            mapThroughP(C, segments, rows, offset_out);
            out = rows;
            return;
        }
    }
    out.setZero();
    offset_out.setZero();
    if constexpr (Out::IsRowMajor) {
        // Into rows (a task's rows of R): each nonzero C_ik on a dense row
        // adds C_ik P_k to out's row i, contiguous in both, with no gather
        // and none of a matrix product's packing, which dominate at a
        // task's few rows.
        forEachPiece(runs_, segments, [&](const Run& run, int first, int size, int index) {
            if (run.copied) {
                out.middleCols(index, size) += C.middleCols(first, size);
                return;
            }
            const auto ny = P_dense_.cols();
            for (int k = 0; k < size; ++k) {
                const double* P_k = &P_dense_(index + k, 0);
                for (Eigen::Index i = 0; i < C.rows(); ++i) {
                    const double c = C(i, first + k);
                    if (c == 0.0)
                        continue;
                    math::subtractScaled(&out(i, 0), P_k, -c, ny); // += C_ik P_k
                    offset_out[i] += c * p_dense_[index + k];
                }
            }
        });
        return;
    }
    // Many rows: the columns of C on dense rows are gathered as long as their
    // rows of P follow each other (the pivots' in the order of z, then the
    // determined columns' in the order of T_D, so a segment's mostly do),
    // then multiplied by those rows in one product.
    if (gather_.rows() < C.rows() || gather_.cols() < P_dense_.rows())
        gather_.resize(std::max(gather_.rows(), C.rows()), std::max(gather_.cols(), P_dense_.rows()));
    int gathered = 0, first_dense = 0;
    const auto multiply = [&]() {
        if (gathered == 0)
            return;
        const auto G = gather_.topLeftCorner(C.rows(), gathered);
        out.noalias() += G * P_dense_.middleRows(first_dense, gathered);
        offset_out.noalias() += G * p_dense_.segment(first_dense, gathered);
        gathered = 0;
    };
    forEachPiece(runs_, segments, [&](const Run& run, int first, int size, int index) {
        const auto columns = C.middleCols(first, size);
        if (run.copied) {
            out.middleCols(index, size) += columns;
            return;
        }
        if (gathered > 0 && index != first_dense + gathered)
            multiply();
        if (gathered == 0)
            first_dense = index;
        gather_.block(0, gathered, C.rows(), size) = columns;
        gathered += size;
    });
    multiply();
}

void ReducedProblem::addIdentityTask(double w, const Eigen::VectorXd& W, const Eigen::VectorXd& f,
                                     const std::vector<Segment>& segments, Eigen::MatrixXd& H, Eigen::VectorXd& g)
{
    // A unit row e_j adds w W_r to H_jj and w W_r f_r to g_j. A dense row k
    // of P adds w W_r (P_k' P_k, P_k' (p_k + f_r)): its weight and target are
    // summed over the tasks here, the products made once (addDenseRows).
    forEachPiece(runs_, segments, [&](const Run& run, int row, int rows, int index) {
        if (run.copied) {
            for (int k = 0; k < rows; ++k) {
                H(index + k, index + k) += w * W[row + k];
                g[index + k] += w * W[row + k] * f[row + k];
            }
        } else {
            dense_weight_.segment(index, rows) += w * W.segment(row, rows);
            dense_target_.segment(index, rows) += w * W.segment(row, rows).cwiseProduct(f.segment(row, rows));
        }
    });
}

int ReducedProblem::addDenseRows(int first_row, Eigen::VectorXd& g)
{
    // sum_k omega_k (P_k' P_k, P_k' p_k) + P_k' phi_k, with omega the summed
    // weights and phi the summed w W f of the dense rows: g here, and the
    // rows sqrt(omega_k) P_k into R, copied by runs of consecutive weighted
    // rows (a zero row of P, tau_fb = 0, adds nothing: left out).
    const auto ny = P_dense_.cols();
    const auto dense_rows = P_dense_.rows();
    dense_target_ += dense_weight_.cwiseProduct(p_dense_);
    g.head(ny).noalias() += P_dense_.transpose() * dense_target_;
    const auto r = dense_rows - T_D_.rows(); // the pivots' rows, then T_D's
    const auto weighted = [&](Eigen::Index k) { return dense_weight_[k] != 0.0 && (k < r || !constant_row_[k - r]); };
    int rows = 0;
    for (Eigen::Index k = 0; k < dense_rows;) {
        if (!weighted(k)) {
            ++k;
            continue;
        }
        Eigen::Index end = k + 1;
        while (end < dense_rows && weighted(end))
            ++end;
        const auto run = end - k;
        R_.block(first_row + rows, 0, run, ny).noalias() =
            dense_weight_.segment(k, run).cwiseSqrt().asDiagonal() * P_dense_.middleRows(k, run);
        rows += static_cast<int>(run);
        k = end;
    }
    return rows;
}

template <class Visit>
void ReducedProblem::forEachRowBlock(const std::vector<constraint::GenericConstraint*>& constraints, bool equalities,
                                     Visit visit) const
{
    // Consecutive rows of one constraint that are all equalities (or all
    // inequalities), and not determining: one block each.
    for (const auto* c : constraints) {
        if (c->isBound() || c->isSoft())
            continue;
        const auto& function = c->getConstraintFunction();
        const RowRange determining = determiningRows(c);
        const auto wanted = [&](int i) {
            return !determining.contains(i) &&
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
        if (!c->isBound() || c->isSoft())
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
        if (c->isBound() || c->isSoft())
            continue;
        const auto& function = c->getConstraintFunction();
        const RowRange determining = determiningRows(c);
        for (int i = 0; i < function.rows(); ++i) {
            if (determining.contains(i))
                continue;
            (isEquality(function.lowerBound()[i], function.upperBound()[i]) ? equalities : inequalities) += 1;
        }
    }
    // A column with two different bounds, at least one finite.
    const auto bounded = [&](int col) {
        return !isEquality(lb[col], ub[col]) && (std::isfinite(lb[col]) || std::isfinite(ub[col]));
    };
    // A bounded column on a dense row of P (once buildP has made it): that
    // row, with the bounds less p, becomes an inequality.
    const auto boundedOnDenseRow = [&](int col) { return dense_row_[col] >= 0 && bounded(col); };
    for (int col = 0; col < size; ++col)
        if (isEquality(lb[col], ub[col]))
            ++equalities;
    B_.setZero(equalities, nz_);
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
            B_(row, free_index_[col]) = 1.0;
            c_[row++] = lb[col];
        }
    }

    if (!partition_.solve(B_, c_))
        return ReturnCode::PrimalInfeasible;
    if (partition_.rechosen())
        p_layout_stale_ = true;
    buildP(size);
    const int ny = static_cast<int>(partition_.free().size());
    const int slacks = Problem::countSlackVariables(constraints);
    reduced_.slacks_ = slacks;

    buildCost(tasks, reduced_.H_, reduced_.g_);

    // Inequalities on y: every inequality row, and the bounds of X's columns
    // on dense rows of P. The bounds of the others are bounds of y.
    for (int col = 0; col < size; ++col)
        if (boundedOnDenseRow(col))
            ++inequalities;
    inequalities += slacks;
    auto& A = reduced_.A_;
    auto& lbA = reduced_.lbA_;
    auto& ubA = reduced_.ubA_;
    A.resize(inequalities, ny + slacks);
    A.rightCols(slacks).setZero();
    lbA.resize(inequalities);
    ubA.resize(inequalities);
    row = 0;
    forEachRowBlock(constraints, false, [&](const constraint::GenericConstraint& c, int first, int rows) {
        const auto& function = c.getConstraintFunction();
        auto offset = lbA.segment(row, rows); // C p, then the shifted bounds
        mapThroughP(function.C().middleRows(first, rows), c.getSegments(), A.block(row, 0, rows, ny), offset);
        ubA.segment(row, rows) = function.upperBound().segment(first, rows) - offset;
        lbA.segment(row, rows) = function.lowerBound().segment(first, rows) - offset;
        row += rows;
    });
    reduced_.lb_.setConstant(ny + slacks, -kInf);
    reduced_.ub_.setConstant(ny + slacks, kInf);
    // The bounds of unit rows are y's; those of dense rows become rows of A,
    // consecutive ones (the joint torques) copied as one block.
    for (int col = 0; col < size;) {
        if (!bounded(col)) {
            ++col;
            continue;
        }
        if (unit_index_[col] >= 0) {
            reduced_.lb_[unit_index_[col]] = lb[col];
            reduced_.ub_[unit_index_[col]] = ub[col];
            ++col;
            continue;
        }
        const int d = dense_row_[col];
        int run = 1;
        while (col + run < size && boundedOnDenseRow(col + run) && dense_row_[col + run] == d + run)
            ++run;
        A.block(row, 0, run, ny) = P_dense_.middleRows(d, run);
        lbA.segment(row, run) = lb.segment(col, run) - p_dense_.segment(d, run);
        ubA.segment(row, run) = ub.segment(col, run) - p_dense_.segment(d, run);
        row += run;
        col += run;
    }

    // The soft constraints, on y through X = P y + p, with their slacks after y.
    int largest_soft = 0, slack = ny;
    for (const auto* c : constraints)
        if (c->isSoft())
            largest_soft = std::max(largest_soft, c->getConstraintFunction().rows());
    SP_.resize(largest_soft, ny);
    Sp_.resize(largest_soft);
    for (const auto* c : constraints) {
        if (!c->isSoft())
            continue;
        const auto& function = c->getConstraintFunction();
        auto SP = SP_.topRows(function.rows());
        auto Sp = Sp_.head(function.rows());
        mapThroughP(function.C(), c->getSegments(), SP, Sp);
        reduced_.addSoftRows(c->getSoftWeight(), SP, Sp, function, row, slack);
    }
    return ReturnCode::Success;
}

void ReducedProblem::buildCost(const std::vector<task::GenericTask*>& tasks, Eigen::MatrixXd& H, Eigen::VectorXd& g)
{
    // g task by task, H = R' R with R the rows sqrt(w W) E P of every task
    // stacked, made once at the end. The slacks of the soft constraints get
    // no cost here.
    const auto ny = P_dense_.cols();
    const auto dense_rows = P_dense_.rows();
    const int slacks = reduced_.slacks_;
    H.setZero(ny + slacks, ny + slacks);
    g.setZero(ny + slacks);
    int general_rows = 0;
    for (const auto* task : tasks)
        if (!task->getEuclidianNorm().isIdentity())
            general_rows += task->getEuclidianNorm().rows();
    // The levels of a cascade have different tasks on the same y: the
    // buffers only grow, so that alternating levels do not reallocate them.
    if (R_.rows() < general_rows + dense_rows || R_.cols() != ny)
        R_.resize(std::max<Eigen::Index>(R_.rows(), general_rows + dense_rows), ny);
    if (Ep_.size() < general_rows)
        Ep_.resize(general_rows);
    dense_weight_.setZero(dense_rows);
    dense_target_.setZero(dense_rows);
    int r_rows = 0;
    for (const auto* task : tasks) {
        const double w = task->getEffectiveWeight();
        if (w == 0.0 || ny == 0) // with no y left, the cost is a constant
            continue;
        const auto& norm = task->getEuclidianNorm();
        if (norm.isIdentity()) {
            addIdentityTask(w, norm.getNormWeights(), norm.f(), task->getSegments(), H, g);
            continue;
        }
        const int rows = norm.rows();
        auto EP = R_.middleRows(r_rows, rows);
        auto Ep = Ep_.segment(r_rows, rows);
        mapThroughP(norm.E(), task->getSegments(), EP, Ep);
        Ep += norm.f();
        // g += w (EP)' W (Ep + f), then R's rows (w W)^1/2 EP
        Ep.array() *= norm.getNormWeights().array();
        g.head(ny).noalias() += w * EP.transpose() * Ep;
        EP = (w * norm.getNormWeights()).cwiseSqrt().asDiagonal() * EP;
        r_rows += rows;
    }
    if (ny > 0)
        r_rows += addDenseRows(r_rows, g);
    if (r_rows == 0)
        return;
    math::addGram(R_.topRows(r_rows), H.topLeftCorner(ny, ny));
}

void ReducedProblem::mapToReduced(const Eigen::MatrixXd& C, const std::vector<Segment>& segments,
                                  Eigen::Ref<Eigen::MatrixXd> out, Eigen::Ref<Eigen::VectorXd> offset) const
{
    mapThroughP(C, segments, out, offset);
}

void ReducedProblem::buildP(int size)
{
    // z = z0 + N y: z_y = y, z_pivot = z0_pivot - K y; the determined
    // columns X_D = T_D z + t_D = PD y + pD with PD = T_D,y - T_D,pivot K.
    // The dense rows of P are the pivots' (-K, z0_pivot), then the determined
    // columns' (PD, pD): two blocks, written in place.
    const auto& pivots = partition_.pivots();
    const auto& y_columns = partition_.free();
    const auto& K = partition_.K();
    const auto& z0_pivot = partition_.z0Pivot();
    const int ny = static_cast<int>(y_columns.size());
    const int r = static_cast<int>(pivots.size());
    const auto determined = T_D_.rows();
    P_dense_.resize(r + determined, ny);
    p_dense_.resize(r + determined);
    P_dense_.topRows(r) = -K;
    p_dense_.head(r) = z0_pivot;
    auto PD = P_dense_.bottomRows(determined);
    auto pD = p_dense_.tail(determined);
    for (int k = 0; k < ny; ++k)
        PD.col(k) = T_D_.col(y_columns[k]);
    pD = t_D_;
    if (r > 0) {
        math::gatherColumns(T_D_, pivots, T_D_pivot_);
        if (partition_.hasFactors()) { // T_D,pivot K = (T_D,pivot Kl) Kr, two thin products
            T_D_pivot_left_.noalias() = T_D_pivot_ * partition_.leftFactor();
            PD.noalias() -= T_D_pivot_left_ * partition_.rightFactor();
        } else {
            PD.noalias() -= T_D_pivot_ * K;
        }
        pD.noalias() += T_D_pivot_ * z0_pivot;
    }

    if (p_layout_stale_) {
        // Which rows of P are unit rows (their index in y), and which dense
        // row each other column of X has.
        unit_index_.assign(size, -1);
        dense_row_.assign(size, -1);
        runs_.clear();
        for (int col = 0; col < size; ++col) {
            const int fi = free_index_[col];
            if (fi >= 0 && partition_.freeIndex()[fi] >= 0) {
                unit_index_[col] = partition_.freeIndex()[fi];
                appendColumn(runs_, col, true, unit_index_[col]);
                continue;
            }
            dense_row_[col] = fi >= 0 ? partition_.pivotIndex()[fi] : r + determined_row_[col];
            appendColumn(runs_, col, false, dense_row_[col]);
        }
        p_layout_stale_ = false;
    }
    p_.setZero(size);
    for (int col = 0; col < size; ++col)
        if (dense_row_[col] >= 0)
            p_[col] = p_dense_[dense_row_[col]];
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
    x.resize(static_cast<Eigen::Index>(unit_index_.size()));
    x_dense_.resize(p_dense_.size());
    x_dense_ = p_dense_;
    if (P_dense_.cols() > 0) // y, then the slacks of the soft constraints
        x_dense_.noalias() += P_dense_ * y.head(P_dense_.cols());
    for (const auto& run : runs_) {
        if (run.copied)
            x.segment(run.start, run.size) = y.segment(run.index, run.size);
        else
            x.segment(run.start, run.size) = x_dense_.segment(run.index, run.size);
    }
}

} // namespace orca::optim
