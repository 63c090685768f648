#include "optim/QPAssembler.h"

#include "math/AddGram.h"
#include "math/Gather.h"
#include "math/SubtractScaled.h"
#include "optim/HeldLevels.h"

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

/// visit(run, first, size, index) for each piece of the columns `columns`
/// of X that falls in one run: `first` is where the piece starts among those
/// columns (a column of the task's or constraint's matrix), `index` where it
/// starts in the run's target.
template <class Runs, class Visit>
void forEachPiece(const Runs& runs, const std::vector<Segment>& columns, Visit visit)
{
    int offset = 0;
    for (const auto& segment : columns) {
        for (const auto& run : runs) {
            const int begin = std::max(run.start, segment.start);
            const int end = std::min(run.start + run.size, segment.start + segment.size);
            if (begin < end)
                visit(run, offset + begin - segment.start, end - begin, run.index + begin - run.start);
        }
        offset += segment.size;
    }
}

/// Why a task's low-rank correction cannot be read, or empty: it is for an
/// identity task, with K on its rows, B within X, and room for its rank.
std::string correctionError(const WeightedRows& task, int size)
{
    const auto& c = *task.correction;
    const bool identity = task.function->isIdentity();
    const bool fits = c.rank >= 0 && c.K.rows() == task.rows() && c.K.cols() >= c.rank && c.B.rows() >= c.rank &&
                      c.b.size() >= c.rank && c.B.cols() <= size;
    if (identity && fits)
        return {};
    const auto name = "task '" + (task.name ? *task.name : std::string("?")) + "': ";
    if (!identity)
        return name + "a low-rank correction is for an identity task's rows, and this task's E is not the identity";
    return name + "its low-rank correction of rank " + std::to_string(c.rank) + " has K " + std::to_string(c.K.rows()) +
           "x" + std::to_string(c.K.cols()) + ", B " + std::to_string(c.B.rows()) + "x" + std::to_string(c.B.cols()) +
           " and b of " + std::to_string(c.b.size()) + " entries; expected K of " + std::to_string(task.rows()) +
           " rows and at least the rank's columns, B of at least the rank's rows and at most " + std::to_string(size) +
           " columns, b of at least the rank's entries";
}
} // namespace

ReturnCode QPAssembler::checkCorrections(const std::vector<WeightedRows>& cost, int size)
{
    for (const auto& task : cost)
        if (task.correction)
            if (auto error = correctionError(task, size); !error.empty()) {
                error_ = std::move(error);
                return ReturnCode::InvalidInput;
            }
    return ReturnCode::Success;
}

QPAssembler::RowRange QPAssembler::determinedRows(const math::ConstraintFunction* function) const
{
    for (const auto& block : determined_)
        if (block.function == function)
            return {block.determined.first_row, block.determined.first_row + block.determined.columns.size};
    return {0, 0};
}

void QPAssembler::appendColumn(std::vector<Run>& runs, int column, bool copied, int index)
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

bool QPAssembler::gatherDetermined(const std::vector<BoundedRows>& constraints)
{
    // The hard general constraints that declare determined columns (without
    // the reduction, none: every equality stays a row).
    std::size_t count = 0;
    bool changed = false;
    for (const auto& rows : constraints) {
        if (!reduce_ || rows.bound || rows.isSoft() || rows.determined.columns.size == 0)
            continue;
        if (count == determined_.size()) {
            determined_.push_back(rows);
            changed = true;
        } else {
            auto& before = determined_[count];
            changed = changed || before.function != rows.function ||
                      before.determined.first_row != rows.determined.first_row ||
                      before.determined.columns != rows.determined.columns;
            before = rows;
        }
        ++count;
    }
    if (count != determined_.size()) {
        determined_.resize(count);
        changed = true;
    }
    return changed;
}

void QPAssembler::classifyColumns(int size)
{
    // The layout depends on the size and the determined blocks only: made
    // again when they change.
    if (size == classified_size_)
        return;
    classified_size_ = size;
    p_layout_stale_ = true;
    substitution_columns_.clear(); // the substitution is zeroed below
    z_index_.assign(size, 0);
    determined_row_.assign(size, -1);
    int d = 0;
    for (const auto& block : determined_)
        for (int k = 0; k < block.determined.columns.size; ++k)
            determined_row_[block.determined.columns.start + k] = d++;
    nz_ = 0;
    z_runs_.clear();
    for (int col = 0; col < size; ++col) {
        const bool free = determined_row_[col] < 0;
        z_index_[col] = free ? nz_++ : -1;
        appendColumn(z_runs_, col, free, free ? z_index_[col] : determined_row_[col]);
    }
    substitution_.setZero(d, nz_);
    substitution_offset_.setZero(d);
}

ReturnCode QPAssembler::notDetermining(const BoundedRows& block)
{
    error_ = "constraint '" + *block.name + "': rows " + std::to_string(block.determined.first_row) + " to " +
             std::to_string(block.determined.first_row + block.determined.columns.size - 1) +
             " are declared to determine columns " + std::to_string(block.determined.columns.start) + " to " +
             std::to_string(block.determined.columns.start + block.determined.columns.size - 1) +
             " of X, but they are not equalities with the identity on those columns";
    return ReturnCode::InvalidInput;
}

ReturnCode QPAssembler::involvesDetermined(const BoundedRows& block, int column)
{
    const auto other = std::find_if(determined_.begin(), determined_.end(), [&](const BoundedRows& d) {
        return column >= d.determined.columns.start && column < d.determined.columns.start + d.determined.columns.size;
    });
    error_ = "constraint '" + *block.name + "': its determining rows involve column " + std::to_string(column) +
             " of X, which constraint '" + *other->name +
             "' determines: the rows that give columns outright may involve no other such column";
    return ReturnCode::InvalidInput;
}

ReturnCode QPAssembler::buildSubstitution()
{
    // Each cycle writes the determining constraints' free columns of T; the
    // others stay 0 unless those columns change (X keeping its size).
    bool same_columns = substitution_columns_.size() == determined_.size();
    for (std::size_t b = 0; same_columns && b < determined_.size(); ++b)
        same_columns = *determined_[b].columns == substitution_columns_[b];
    if (!same_columns) {
        substitution_.setZero();
        substitution_columns_.clear();
        determined_checked_ = false;
        // A block whose constraint has no free column (tau_fb = 0) leaves
        // its rows of T zero: X there is the constant t.
        constant_row_.assign(substitution_.rows(), 0);
        for (const auto& block : determined_) {
            substitution_columns_.push_back(*block.columns);
            bool constant = true;
            for (const auto& segment : *block.columns)
                for (int j = 0; j < segment.size; ++j)
                    constant = constant && z_index_[segment.start + j] < 0;
            const int first = determined_row_[block.determined.columns.start];
            std::fill_n(constant_row_.begin() + first, block.determined.columns.size, constant ? 1 : 0);
        }
    }
    // Row k of a block: X[col_k] + sum_{free j} C(k, j) X[j] = b_k, so
    // X[col_k] = b_k - sum_j C(k, j) z_j.
    for (const auto& block : determined_) {
        const auto& function = *block.function;
        const int rows = block.determined.columns.size;
        const int first_row = block.determined.first_row;
        const int first = determined_row_[block.determined.columns.start];
        int offset = 0, own_columns = 0;
        for (const auto& segment : *block.columns) {
            for (int j = 0; j < segment.size;) {
                const int col = segment.start + j;
                const int fi = z_index_[col];
                if (fi < 0) {
                    // A determined column: the identity on the block's own,
                    // zero on every other block's (checked when the blocks
                    // or their columns change: a row or so per entry of C
                    // each cycle otherwise, a fiftieth of a Talos cycle).
                    if (determined_checked_) {
                        ++j;
                        continue;
                    }
                    const int k = col - block.determined.columns.start;
                    const auto c = function.C().col(offset + j).segment(first_row, rows);
                    const bool own = k >= 0 && k < rows;
                    own_columns += own ? 1 : 0;
                    if (own && !(c[k] == 1.0 && c.head(k).isZero(0.0) && c.tail(rows - k - 1).isZero(0.0)))
                        return notDetermining(block);
                    if (!own && !c.isZero(0.0))
                        return involvesDetermined(block, col);
                    ++j;
                    continue;
                }
                // Consecutive free columns go to consecutive columns of T:
                // one block each.
                int count = 1;
                while (j + count < segment.size && z_index_[segment.start + j + count] == fi + count)
                    ++count;
                substitution_.middleCols(fi, count).middleRows(first, rows) =
                    -function.C().block(first_row, offset + j, rows, count);
                j += count;
            }
            offset += segment.size;
        }
        if (!determined_checked_ &&
            (own_columns != rows || !(function.lowerBound().segment(first_row, rows).array() ==
                                      function.upperBound().segment(first_row, rows).array())
                                         .all()))
            return notDetermining(block);
        substitution_offset_.segment(first, rows) = function.lowerBound().segment(first_row, rows);
    }
    determined_checked_ = true;
    return ReturnCode::Success;
}

template <class Matrix>
void QPAssembler::mapThroughT(const Matrix& C, const std::vector<Segment>& columns, Eigen::Ref<Eigen::MatrixXd> out,
                              Eigen::Ref<Eigen::VectorXd> constant) const
{
    // X = T z + t: a free column of X is a column of z, a determined one the
    // row of T (and t) it is given by. (out is zeroed by the caller, as part
    // of a larger block: zeroing it here would take a call per column.)
    constant.setZero();
    forEachPiece(z_runs_, columns, [&](const Run& run, int first, int size, int index) {
        const auto block = C.middleCols(first, size);
        if (run.copied) {
            out.middleCols(index, size) += block;
            return;
        }
        // Only the nonzero columns of C on nonzero rows of T count in the
        // product (the floating-base rows of the dynamics touch tau_fb alone
        // among the torques, and tau_fb = t): the others add C t alone.
        const auto multiplied = [&](int k) { return !constant_row_[index + k] && !block.col(k).isZero(0.0); };
        for (int k = 0; k < size; ++k)
            if (constant_row_[index + k])
                constant.noalias() += block.col(k) * substitution_offset_[index + k];
        for (int k = 0; k < size;) {
            if (!multiplied(k)) {
                ++k;
                continue;
            }
            int last = k + 1;
            while (last < size && multiplied(last))
                ++last;
            out.noalias() += block.middleCols(k, last - k) * substitution_.middleRows(index + k, last - k);
            constant.noalias() += block.middleCols(k, last - k) * substitution_offset_.segment(index + k, last - k);
            k = last;
        }
    });
}

template <class Matrix, class Out>
void QPAssembler::mapThroughP(const Matrix& C, const std::vector<Segment>& columns, const Eigen::MatrixBase<Out>& out_,
                              Eigen::Ref<Eigen::VectorXd> offset_out) const
{
    auto& out = const_cast<Eigen::MatrixBase<Out>&>(out_).derived();
    // C's columns on unit rows of P are copied to their column of y (p is 0
    // there); those on dense rows are multiplied by those rows of P, either
    // row by row (a task's or a constraint's few rows) or as one product.
    if constexpr (!Out::IsRowMajor) {
        if (C.rows() <= kFewRows) { // made row by row as below, then copied
            if (row_block_.rows() < C.rows() || row_block_.cols() != dense_rows_.cols())
                row_block_.resize(std::max<Eigen::Index>(row_block_.rows(), C.rows()), dense_rows_.cols());
            auto rows = row_block_.topRows(C.rows());
            mapThroughP(C, columns, rows, offset_out);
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
        forEachPiece(y_runs_, columns, [&](const Run& run, int first, int size, int index) {
            if (run.copied) {
                out.middleCols(index, size) += C.middleCols(first, size);
                return;
            }
            const auto ny = dense_rows_.cols();
            for (int k = 0; k < size; ++k) {
                const double* P_k = &dense_rows_(index + k, 0);
                for (Eigen::Index i = 0; i < C.rows(); ++i) {
                    const double c = C(i, first + k);
                    if (c == 0.0)
                        continue;
                    math::subtractScaled(&out(i, 0), P_k, -c, ny); // += C_ik P_k
                    offset_out[i] += c * dense_offset_[index + k];
                }
            }
        });
        return;
    }
    // Many rows: the columns of C on dense rows are gathered as long as their
    // rows of P follow each other (the pivots' in the order of z, then the
    // determined columns' in the order of T, so a segment's mostly do),
    // then multiplied by those rows in one product.
    if (gathered_.rows() < C.rows() || gathered_.cols() < dense_rows_.rows())
        gathered_.resize(std::max(gathered_.rows(), C.rows()), std::max(gathered_.cols(), dense_rows_.rows()));
    int gathered = 0, first_dense = 0;
    const auto multiply = [&]() {
        if (gathered == 0)
            return;
        const auto G = gathered_.topLeftCorner(C.rows(), gathered);
        out.noalias() += G * dense_rows_.middleRows(first_dense, gathered);
        offset_out.noalias() += G * dense_offset_.segment(first_dense, gathered);
        gathered = 0;
    };
    forEachPiece(y_runs_, columns, [&](const Run& run, int first, int size, int index) {
        const auto block = C.middleCols(first, size);
        if (run.copied) {
            out.middleCols(index, size) += block;
            return;
        }
        if (gathered > 0 && index != first_dense + gathered)
            multiply();
        if (gathered == 0)
            first_dense = index;
        gathered_.block(0, gathered, C.rows(), size) = block;
        gathered += size;
    });
    multiply();
}

void QPAssembler::addIdentityTask(double w, const Eigen::VectorXd& W, const Eigen::VectorXd& f,
                                  const std::vector<Segment>& columns, Eigen::MatrixXd& H, Eigen::VectorXd& g)
{
    // A unit row e_j adds w W_r to H_jj and w W_r f_r to g_j. A dense row k
    // of P adds w W_r (P_k' P_k, P_k' (p_k + f_r)): its weight and target are
    // summed over the tasks here, the products made once (addDenseRows).
    forEachPiece(y_runs_, columns, [&](const Run& run, int row, int rows, int index) {
        if (run.copied) {
            for (int k = 0; k < rows; ++k) {
                H(index + k, index + k) += w * W[row + k];
                g[index + k] += w * W[row + k] * f[row + k];
            }
        } else {
            dense_weighted_ = true;
            dense_weight_.segment(index, rows) += w * W.segment(row, rows);
            dense_target_.segment(index, rows) += w * W.segment(row, rows).cwiseProduct(f.segment(row, rows));
        }
    });
}

int QPAssembler::addCorrection(double w, const Eigen::VectorXd& W, const Eigen::VectorXd& f,
                               const std::vector<Segment>& columns, const LowRankCorrection& correction,
                               int first_row, int first_subtracted, Eigen::VectorXd& g)
{
    // With the identity task on y, A y + a (A = S P, a = S p + f), and
    // U y + u = B x_C - b: w || A y + a - K (U y + u) ||^2_W is the identity
    // task's cost and
    //     H += w (U'Z + Z'U),  Z = G U / 2 - V,
    //     g += w (U' (G u - K'W a) - V' u),
    // with V = K'W A and G = K'W K: products of rank k, where the rows
    // A - K U made dense would each be mapped through P and into the Gram.
    // H's part is a difference of Grams, for addGram's kernel:
    //     2 (U_r'Z_r + Z_r'U_r) = P_r'P_r - Q_r'Q_r,  P_r, Q_r = s U_r +- Z_r / s,
    // rows sqrt(w/2) P_r into R after first_row, sqrt(w/2) Q_r into the
    // subtracted rows after first_subtracted; s = (|Z_r| / |U_r|)^1/2 gives
    // P_r and Q_r one size, so that their difference loses no more than the
    // product would. Returns k.
    const int k = correction.rank;
    const auto ny = dense_rows_.cols();
    const auto rows = W.size();
    // Sized at the correction's capacity, not its rank (see addCost).
    const auto capacity = correction.B.rows();
    if (correction_rows_.rows() < 2 * capacity || correction_rows_.cols() != ny)
        correction_rows_.resize(std::max(correction_rows_.rows(), 2 * capacity), ny);
    if (correction_offsets_.size() < 3 * capacity)
        correction_offsets_.resize(3 * capacity);
    if (weighted_correction_.rows() < capacity || weighted_correction_.cols() < rows)
        weighted_correction_.resize(std::max(weighted_correction_.rows(), capacity),
                                    std::max(weighted_correction_.cols(), rows));
    if (correction_gram_.rows() < capacity)
        correction_gram_.resize(capacity, capacity);

    auto KW = weighted_correction_.topLeftCorner(k, rows);
    KW.noalias() = correction.K.leftCols(k).transpose() * W.asDiagonal();
    auto U = correction_rows_.topRows(k);
    auto V = correction_rows_.middleRows(k, k);
    auto u = correction_offsets_.head(k);
    auto KWa = correction_offsets_.segment(k, k);
    auto Gu = correction_offsets_.segment(2 * k, k);
    correction_columns_.assign(1, Segment{0, static_cast<int>(correction.B.cols())});
    mapThroughP(correction.B.topRows(k), correction_columns_, U, u);
    u -= correction.b.head(k);
    mapThroughP(KW, columns, V, KWa);
    KWa.noalias() += KW * f;
    auto G = correction_gram_.topLeftCorner(k, k);
    G.noalias() = KW * correction.K.leftCols(k);

    Gu.noalias() = G * u;
    Gu -= KWa;
    g.head(ny).noalias() += w * (U.transpose() * Gu);
    g.head(ny).noalias() -= w * (V.transpose() * u);
    auto Z = cost_rows_.middleRows(first_row, k); // Z, then P there
    Z.noalias() = 0.5 * G * U;
    Z -= V;
    const double half = std::sqrt(0.5 * w);
    for (int r = 0; r < k; ++r) {
        const double norm_u = U.row(r).norm(), norm_z = Z.row(r).norm();
        const double s = norm_u > 0.0 && norm_z > 0.0 ? std::sqrt(norm_z / norm_u) : 1.0;
        auto P = Z.row(r);
        auto Q = subtracted_rows_.row(first_subtracted + r);
        Q = (half / s) * Z.row(r);          // sqrt(w/2) Z_r / s
        P = (half * s) * U.row(r) + Q;      // sqrt(w/2) (s U_r + Z_r / s)
        Q = P - 2.0 * Q;                    // sqrt(w/2) (s U_r - Z_r / s)
    }
    return k;
}

int QPAssembler::addDenseRows(int first_row, Eigen::VectorXd& g)
{
    // sum_k omega_k (P_k' P_k, P_k' p_k) + P_k' phi_k, with omega the summed
    // weights and phi the summed w W f of the dense rows: g here, and the
    // rows sqrt(omega_k) P_k into R, copied by runs of consecutive weighted
    // rows (a zero row of P, tau_fb = 0, adds nothing: left out).
    const auto ny = dense_rows_.cols();
    const auto dense_rows = dense_rows_.rows();
    dense_target_ += dense_weight_.cwiseProduct(dense_offset_);
    g.head(ny).noalias() += dense_rows_.transpose() * dense_target_;
    const auto r = dense_rows - substitution_.rows(); // the pivots' rows, then the determined columns'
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
        cost_rows_.block(first_row + rows, 0, run, ny).noalias() =
            dense_weight_.segment(k, run).cwiseSqrt().asDiagonal() * dense_rows_.middleRows(k, run);
        rows += static_cast<int>(run);
        k = end;
    }
    return rows;
}

template <class Visit>
void QPAssembler::forEachRowBlock(const std::vector<BoundedRows>& constraints, bool equalities, bool all,
                                  Visit visit) const
{
    // Consecutive rows of one constraint that are all equalities (or all
    // inequalities, or any), and not determined: one block each.
    for (const auto& c : constraints) {
        if (c.bound || c.isSoft())
            continue;
        const auto& function = *c.function;
        const RowRange determined = determinedRows(c.function);
        const auto wanted = [&](int i) {
            return !determined.contains(i) &&
                   (all || isEquality(function.lowerBound()[i], function.upperBound()[i]) == equalities);
        };
        for (int i = 0; i < function.rows();) {
            if (!wanted(i)) {
                ++i;
                continue;
            }
            int end = i + 1;
            while (end < function.rows() && wanted(end))
                ++end;
            visit(c, i, end - i);
            i = end;
        }
    }
}

ReturnCode QPAssembler::build(int size, const std::vector<WeightedRows>* shared,
                              const std::vector<WeightedRows>& cost, const std::vector<BoundedRows>& constraints)
{
    shared_cost_built_ = false;
    for (const auto* tasks : {shared, &cost})
        if (tasks)
            if (const ReturnCode code = checkCorrections(*tasks, size); code != ReturnCode::Success)
                return code;
    if (gatherDetermined(constraints)) {
        classified_size_ = -1;
        // A column is given by one block at most.
        for (std::size_t a = 0; a < determined_.size(); ++a)
            for (std::size_t b = 0; b < a; ++b) {
                const auto& x = determined_[a].determined.columns;
                const auto& y = determined_[b].determined.columns;
                if (x.start < y.start + y.size && y.start < x.start + x.size) {
                    error_ = "constraints '" + *determined_[b].name + "' and '" + *determined_[a].name +
                             "' both declare that they determine column " + std::to_string(std::max(x.start, y.start)) +
                             " of X: at most one may";
                    determined_.clear(); // looked at again next cycle
                    return ReturnCode::InvalidInput;
                }
            }
    }
    classifyColumns(size);
    if (const ReturnCode code = buildSubstitution(); code != ReturnCode::Success)
        return code;

    // The variable bounds on X, intersected.
    Eigen::VectorXd& lb = column_lower_;
    Eigen::VectorXd& ub = column_upper_;
    lb.setConstant(size, -kInf);
    ub.setConstant(size, kInf);
    for (const auto& c : constraints) {
        if (!c.bound || c.isSoft())
            continue;
        const auto& function = *c.function;
        int offset = 0;
        for (const auto& segment : *c.columns) {
            lb.segment(segment.start, segment.size) =
                lb.segment(segment.start, segment.size).cwiseMax(function.lowerBound().segment(offset, segment.size));
            ub.segment(segment.start, segment.size) =
                ub.segment(segment.start, segment.size).cwiseMin(function.upperBound().segment(offset, segment.size));
            offset += segment.size;
        }
    }

    // Crossed bounds have no solution: say so rather than let a solver search
    // (the QP on X is made whole all the same, as the reference to look at).
    if (reduce_) {
        if ((lb.array() > ub.array()).any())
            return ReturnCode::PrimalInfeasible;
        for (const auto& c : constraints)
            if ((c.function->lowerBound().array() > c.function->upperBound().array()).any())
                return ReturnCode::PrimalInfeasible;
    }

    // 2. The remaining equalities on z: B z = c (without the reduction, none:
    // the equality rows go to A and the fixed columns keep their bounds).
    int equalities = 0, inequalities = 0;
    forEachRowBlock(constraints, true, !reduce_, [&](const BoundedRows&, int, int rows) {
        (reduce_ ? equalities : inequalities) += rows;
    });
    if (reduce_)
        forEachRowBlock(constraints, false, false, [&](const BoundedRows&, int, int rows) { inequalities += rows; });
    // A column whose bounds are rows or bounds of y: with the reduction, two
    // different bounds, at least one finite (equal ones are equalities).
    const auto bounded = [&](int col) {
        return !(reduce_ && isEquality(lb[col], ub[col])) && (std::isfinite(lb[col]) || std::isfinite(ub[col]));
    };
    // A bounded column on a dense row of P (once buildP has made it): that
    // row, with the bounds less p, becomes an inequality.
    const auto boundedOnDenseRow = [&](int col) { return dense_row_[col] >= 0 && bounded(col); };
    if (reduce_)
        for (int col = 0; col < size; ++col)
            if (isEquality(lb[col], ub[col]))
                ++equalities;
    equalities_.setZero(equalities, nz_);
    equality_targets_.resize(equalities);
    int row = 0;
    if (reduce_) {
        forEachRowBlock(constraints, true, false, [&](const BoundedRows& c, int first, int rows) {
            const auto& function = *c.function;
            auto constant = equality_targets_.segment(row, rows);
            mapThroughT(function.C().middleRows(first, rows), *c.columns, equalities_.middleRows(row, rows), constant);
            // The determined columns' constant part moves to the right-hand side.
            constant = function.lowerBound().segment(first, rows) - constant;
            row += rows;
        });
        for (int col = 0; col < size; ++col) {
            if (!isEquality(lb[col], ub[col]))
                continue;
            const int d = determined_row_[col];
            if (d >= 0) {
                equalities_.row(row) = substitution_.row(d);
                equality_targets_[row++] = lb[col] - substitution_offset_[d];
            } else {
                equalities_(row, z_index_[col]) = 1.0;
                equality_targets_[row++] = lb[col];
            }
        }
    }

    if (!partition_.solve(equalities_, equality_targets_))
        return ReturnCode::PrimalInfeasible;
    if (partition_.rechosen())
        p_layout_stale_ = true;
    buildP(size);
    const int ny = static_cast<int>(partition_.free().size());
    int slacks = 0;
    for (const auto& c : constraints)
        if (c.isSoft())
            slacks += static_cast<int>(
                (c.function->lowerBound().array() != c.function->upperBound().array()).count());
    qp_.slacks_ = slacks;

    // The cost is linear in its tasks (their rows' Gram, the dense rows'
    // summed weights): a shared part is made apart, then added.
    const int nv = ny + slacks;
    if (shared) {
        shared_hessian_.setZero(nv, nv);
        shared_gradient_.setZero(nv);
        addCost(*shared, shared_hessian_, shared_gradient_);
        shared_cost_built_ = true;
        qp_.H_ = shared_hessian_;
        qp_.g_ = shared_gradient_;
    } else {
        qp_.H_.setZero(nv, nv);
        qp_.g_.setZero(nv);
    }
    addCost(cost, qp_.H_, qp_.g_);

    // Inequalities on y: every inequality row (without the reduction, every
    // row), and the bounds of X's columns on dense rows of P. The bounds of
    // the others are bounds of y.
    for (int col = 0; col < size; ++col)
        if (boundedOnDenseRow(col))
            ++inequalities;
    inequalities += slacks;
    auto& A = qp_.A_;
    auto& lbA = qp_.lbA_;
    auto& ubA = qp_.ubA_;
    A.resize(inequalities, ny + slacks);
    A.rightCols(slacks).setZero();
    lbA.resize(inequalities);
    ubA.resize(inequalities);
    row = 0;
    forEachRowBlock(constraints, false, !reduce_, [&](const BoundedRows& c, int first, int rows) {
        const auto& function = *c.function;
        auto offset = lbA.segment(row, rows); // C p, then the shifted bounds
        mapThroughP(function.C().middleRows(first, rows), *c.columns, A.block(row, 0, rows, ny), offset);
        ubA.segment(row, rows) = function.upperBound().segment(first, rows) - offset;
        lbA.segment(row, rows) = function.lowerBound().segment(first, rows) - offset;
        row += rows;
    });
    qp_.lb_.setConstant(ny + slacks, -kInf);
    qp_.ub_.setConstant(ny + slacks, kInf);
    // The bounds of unit rows are y's; those of dense rows become rows of A,
    // consecutive ones (the joint torques) copied as one block.
    for (int col = 0; col < size;) {
        if (!bounded(col)) {
            ++col;
            continue;
        }
        if (unit_index_[col] >= 0) {
            qp_.lb_[unit_index_[col]] = lb[col];
            qp_.ub_[unit_index_[col]] = ub[col];
            ++col;
            continue;
        }
        const int d = dense_row_[col];
        int run = 1;
        while (col + run < size && boundedOnDenseRow(col + run) && dense_row_[col + run] == d + run)
            ++run;
        A.block(row, 0, run, ny) = dense_rows_.middleRows(d, run);
        lbA.segment(row, run) = lb.segment(col, run) - dense_offset_.segment(d, run);
        ubA.segment(row, run) = ub.segment(col, run) - dense_offset_.segment(d, run);
        row += run;
        col += run;
    }

    // The soft constraints, on y through X = P y + p, with their slacks after y.
    int largest_soft = 0, slack = ny;
    for (const auto& c : constraints)
        if (c.isSoft())
            largest_soft = std::max(largest_soft, c.rows());
    soft_rows_.resize(largest_soft, ny);
    soft_offset_.resize(largest_soft);
    for (const auto& c : constraints) {
        if (!c.isSoft())
            continue;
        auto rows = soft_rows_.topRows(c.rows());
        auto offset = soft_offset_.head(c.rows());
        mapThroughP(c.function->C(), *c.columns, rows, offset);
        addSoftRows(c.soft_weight, rows, offset, *c.function, row, slack);
    }
    return ReturnCode::Success;
}

void QPAssembler::addSoftRows(double w, const Eigen::Ref<const Eigen::MatrixXd>& M,
                              const Eigen::Ref<const Eigen::VectorXd>& o, const math::ConstraintFunction& function,
                              int& row, int& slack)
{
    auto& H = qp_.H_;
    auto& g = qp_.g_;
    auto& A = qp_.A_;
    const int n = static_cast<int>(M.cols());
    for (int i = 0; i < function.rows(); ++i) {
        const double lower = function.lowerBound()[i], upper = function.upperBound()[i];
        if (lower == upper) {
            // 1/2 w (m' v + o - b)^2: H += w m m', g += w m (o - b).
            H.topLeftCorner(n, n).noalias() += w * M.row(i).transpose() * M.row(i);
            g.head(n) += w * (o[i] - lower) * M.row(i).transpose();
            continue;
        }
        A.row(row).head(n) = M.row(i);
        A.row(row).tail(A.cols() - n).setZero();
        A(row, slack) = -1.0 / std::sqrt(w);
        qp_.lbA_[row] = lower - o[i];
        qp_.ubA_[row] = upper - o[i];
        H(slack, slack) = 1.0;
        ++row;
        ++slack;
    }
}

void QPAssembler::addCost(const std::vector<WeightedRows>& cost, Eigen::MatrixXd& H, Eigen::VectorXd& g)
{
    // g task by task, H += R' R with R the rows sqrt(w W) E P of every task
    // stacked (and a correction's first rows), made once at the end, less
    // the Gram of the corrections' subtracted rows. The slacks of the soft
    // constraints get no cost here.
    const auto ny = dense_rows_.cols();
    const auto dense_rows = dense_rows_.rows();
    // (a correction's rows counted at its capacity, so that a rank that
    // grows with the priorities finds its room made)
    int general_rows = 0, subtracted_rows = 0;
    for (const auto& task : cost) {
        if (!task.function->isIdentity())
            general_rows += task.rows();
        else if (task.correction)
            subtracted_rows += static_cast<int>(task.correction->B.rows()); // and as many rows in R
    }
    general_rows += subtracted_rows;
    if (subtracted_rows_.rows() < subtracted_rows || subtracted_rows_.cols() != ny)
        subtracted_rows_.resize(std::max<Eigen::Index>(subtracted_rows_.rows(), subtracted_rows), ny);
    // The levels of a cascade have different tasks on the same y: the
    // buffers only grow, so that alternating levels do not reallocate them.
    if (cost_rows_.rows() < general_rows + dense_rows || cost_rows_.cols() != ny)
        cost_rows_.resize(std::max<Eigen::Index>(cost_rows_.rows(), general_rows + dense_rows), ny);
    if (task_offsets_.size() < general_rows)
        task_offsets_.resize(general_rows);
    dense_weight_.setZero(dense_rows);
    dense_target_.setZero(dense_rows);
    dense_weighted_ = false;
    task_rows_.clear(); // (within the capacity of the largest level seen)
    int r_rows = 0, q_rows = 0;
    for (const auto& task : cost) {
        const double w = task.weight;
        if (w == 0.0 || ny == 0) // with no y left, the cost is a constant
            continue;
        const auto& norm = *task.function;
        if (norm.isIdentity()) {
            addIdentityTask(w, norm.getNormWeights(), norm.f(), *task.columns, H, g);
            if (task.correction) {
                const int k = addCorrection(w, norm.getNormWeights(), norm.f(), *task.columns, *task.correction,
                                            r_rows, q_rows, g);
                r_rows += k;
                q_rows += k;
            }
            continue;
        }
        const int rows = norm.rows();
        auto EP = cost_rows_.middleRows(r_rows, rows);
        auto Ep = task_offsets_.segment(r_rows, rows);
        mapThroughP(norm.E(), *task.columns, EP, Ep);
        Ep += norm.f();
        // g += w (EP)' W (Ep + f), then R's rows (w W)^1/2 EP
        Ep.array() *= norm.getNormWeights().array();
        g.head(ny).noalias() += w * EP.transpose() * Ep;
        EP = (w * norm.getNormWeights()).cwiseSqrt().asDiagonal() * EP;
        task_rows_.push_back({task.function, task.columns, r_rows, rows});
        r_rows += rows;
    }
    if (dense_weighted_)
        r_rows += addDenseRows(r_rows, g);
    if (r_rows == 0)
        return;
    math::addGram(cost_rows_.topRows(r_rows), H.topLeftCorner(ny, ny));
    if (q_rows > 0)
        math::addGram(subtracted_rows_.topRows(q_rows), H.topLeftCorner(ny, ny), -1.0);
}

bool QPAssembler::weightedRowsOf(const WeightedRows& task, Eigen::Ref<Eigen::MatrixXd> out) const
{
    for (const auto& made : task_rows_)
        if (made.function == task.function && made.columns == task.columns) {
            out = cost_rows_.middleRows(made.first, made.rows) / std::sqrt(task.weight);
            return true;
        }
    return false;
}

ReturnCode QPAssembler::buildLowerLevelCost(const std::vector<WeightedRows>& cost, Eigen::MatrixXd& H,
                                            Eigen::VectorXd& g)
{
    if (!shared_cost_built_) {
        error_ = "a lower level of a cascade was built after a first level without a shared cost";
        return ReturnCode::InvalidInput;
    }
    if (const ReturnCode code = checkCorrections(cost, static_cast<int>(offset_.size())); code != ReturnCode::Success)
        return code;
    H = shared_hessian_;
    g = shared_gradient_;
    addCost(cost, H, g);
    const auto ny = dense_rows_.cols();
    for (int s = 0; s < qp_.slacks_; ++s)
        H(ny + s, ny + s) = 1.0;
    return ReturnCode::Success;
}

void QPAssembler::mapToVariables(const Eigen::MatrixXd& C, const std::vector<Segment>& columns,
                                 Eigen::Ref<Eigen::MatrixXd> out, Eigen::Ref<Eigen::VectorXd> offset) const
{
    mapThroughP(C, columns, out, offset);
}

void QPAssembler::buildP(int size)
{
    // z = z0 + N y: z_y = y, z_pivot = z0_pivot - K y; the determined
    // columns X_D = T z + t = PD y + pD with PD = T_y - T_pivot K.
    // The dense rows of P are the pivots' (-K, z0_pivot), then the determined
    // columns' (PD, pD): two blocks, written in place.
    const auto& pivots = partition_.pivots();
    const auto& y_columns = partition_.free();
    const auto& K = partition_.K();
    const auto& z0_pivot = partition_.z0Pivot();
    const int ny = static_cast<int>(y_columns.size());
    const int r = static_cast<int>(pivots.size());
    const auto determined = substitution_.rows();
    dense_rows_.resize(r + determined, ny);
    dense_offset_.resize(r + determined);
    dense_rows_.topRows(r) = -K;
    dense_offset_.head(r) = z0_pivot;
    auto PD = dense_rows_.bottomRows(determined);
    auto pD = dense_offset_.tail(determined);
    for (int k = 0; k < ny; ++k)
        PD.col(k) = substitution_.col(y_columns[k]);
    pD = substitution_offset_;
    if (r > 0) {
        math::gatherColumns(substitution_, pivots, substitution_pivots_);
        if (partition_.hasFactors()) { // T_pivot K = (T_pivot Kl) Kr, two thin products
            substitution_pivots_left_.noalias() = substitution_pivots_ * partition_.leftFactor();
            PD.noalias() -= substitution_pivots_left_ * partition_.rightFactor();
        } else {
            PD.noalias() -= substitution_pivots_ * K;
        }
        pD.noalias() += substitution_pivots_ * z0_pivot;
    }

    if (p_layout_stale_) {
        // Which rows of P are unit rows (their index in y), and which dense
        // row each other column of X has.
        unit_index_.assign(size, -1);
        dense_row_.assign(size, -1);
        y_runs_.clear();
        for (int col = 0; col < size; ++col) {
            const int fi = z_index_[col];
            if (fi >= 0 && partition_.freeIndex()[fi] >= 0) {
                unit_index_[col] = partition_.freeIndex()[fi];
                appendColumn(y_runs_, col, true, unit_index_[col]);
                continue;
            }
            dense_row_[col] = fi >= 0 ? partition_.pivotIndex()[fi] : r + determined_row_[col];
            appendColumn(y_runs_, col, false, dense_row_[col]);
        }
        p_layout_stale_ = false;
    }
    offset_.setZero(size);
    for (int col = 0; col < size; ++col)
        if (dense_row_[col] >= 0)
            offset_[col] = dense_offset_[dense_row_[col]];
}

ReturnCode QPAssembler::checkDeterminedSolution() const
{
    // Each row reads lbA <= 0 <= ubA here.
    const double tolerance = 1e-9 * (1.0 + offset_.cwiseAbs().maxCoeff());
    const bool holds = (qp_.lbA_.array() <= tolerance).all() && (qp_.ubA_.array() >= -tolerance).all();
    return holds ? ReturnCode::Success : ReturnCode::PrimalInfeasible;
}

void QPAssembler::recover(const Eigen::VectorXd& y, Eigen::VectorXd& x) const
{
    x.resize(static_cast<Eigen::Index>(unit_index_.size()));
    x_dense_.resize(dense_offset_.size());
    x_dense_ = dense_offset_;
    if (dense_rows_.cols() > 0) // y, then the slacks of the soft constraints
        x_dense_.noalias() += dense_rows_ * y.head(dense_rows_.cols());
    for (const auto& run : y_runs_) {
        if (run.copied)
            x.segment(run.start, run.size) = y.segment(run.index, run.size);
        else
            x.segment(run.start, run.size) = x_dense_.segment(run.index, run.size);
    }
}

} // namespace orca::optim
