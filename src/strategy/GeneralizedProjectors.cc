#include "strategy/GeneralizedProjectors.h"

#include <algorithm>

namespace orca::optim {

namespace {
/// Below this fraction of its own norm, what is left of a row once the rows
/// before it are taken out is round-off: the row is dependent.
constexpr double kDependent = 1e-10;

/// Gram-Schmidt on the rows of M, in order, into Q (same shape): each row of Q
/// is orthonormal to those above it, or zero for a dependent row. Each row is
/// taken out of the rows above twice at once (classical Gram-Schmidt with a
/// second pass: products of the rows above with a vector, which vectorise,
/// where one row at a time read Q across its columns), so that Q stays
/// orthonormal to round-off. With L (rows x rows), also M = L Q, L lower
/// triangular, L_ii = 0 for a dependent row. `residual` has M's columns,
/// `along` at least M's rows. No allocation.
template <class Matrix>
void orthonormaliseRows(const Matrix& M, Eigen::Ref<GeneralizedProjectors::Rows> Q, Eigen::VectorXd& residual,
                        Eigen::VectorXd& along, Eigen::MatrixXd* L = nullptr)
{
    if (L)
        L->setZero();
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
        residual = M.row(i).transpose();
        const double norm = residual.norm();
        const auto above = Q.topRows(i);
        auto coefficients = along.head(i);
        for (int pass = 0; pass < 2 && i > 0; ++pass) {
            coefficients.noalias() = above * residual;
            residual.noalias() -= above.transpose() * coefficients;
            if (L)
                L->row(i).head(i) += coefficients.transpose();
        }
        const double left = residual.norm();
        if (norm == 0.0 || left <= kDependent * norm) {
            Q.row(i).setZero();
            continue;
        }
        Q.row(i) = residual.transpose() / left;
        if (L)
            (*L)(i, i) = left;
    }
}

/// visit(index, col) for each column of a task, in its order: its index
/// among the task's columns (a column of E, a row of an identity task) and
/// its column of X.
template <class Visit>
void forEachColumn(const WeightedRows& task, Visit visit)
{
    int index = 0;
    for (const auto& segment : *task.columns)
        for (int c = 0; c < segment.size; ++c, ++index)
            visit(index, segment.start + c);
}

/// The same for the rows of an identity task, W^1/2 on its columns: they
/// are orthogonal already, so Q's row i is the unit row of the task's i-th
/// column and L = W^1/2 (a row of weight 0, or on a column past dnu, is
/// zero there: dependent). Rows x nv instead of Gram-Schmidt's rows^2 x nv.
void unitRows(const WeightedRows& task, const Eigen::VectorXd& sqrt_weights, int nv, GeneralizedProjectors::Rows& Q,
              Eigen::MatrixXd& L)
{
    Q.setZero();
    L.setZero();
    forEachColumn(task, [&](int row, int col) {
        if (col < nv && sqrt_weights[row] > 0.0) {
            Q(row, col) = 1.0;
            L(row, row) = sqrt_weights[row];
        }
    });
}

bool onAcceleration(const WeightedRows& task, int nv)
{
    return std::any_of(task.columns->begin(), task.columns->end(),
                       [&](const Segment& s) { return s.size > 0 && s.start < nv; });
}

/// Whether the task has columns past dnu (then its view is on all of X).
bool beyondAcceleration(const WeightedRows& task, int nv)
{
    return std::any_of(task.columns->begin(), task.columns->end(),
                       [&](const Segment& s) { return s.size > 0 && s.start + s.size > nv; });
}
} // namespace

void GeneralizedProjectors::leastAcceleration(Prioritised& p) const
{
    // An identity task asks for dnu = -f on its columns of weight > 0 (its
    // rows are unit rows there: the forward substitution below gives that).
    if (p.task->function->isIdentity()) {
        p.desired.setZero();
        const auto& f = p.task->function->f();
        forEachColumn(*p.task, [&](int row, int col) {
            if (col < nv_ && p.sqrt_weights[row] > 0.0)
                p.desired[col] = -f[row];
        });
        return;
    }
    // W^1/2 E_a = L Q (Gram-Schmidt), so dnu* = Q' z with L z = -W^1/2 f by
    // forward substitution: the least acceleration meeting the independent
    // rows (a dependent row, L_ii = 0, takes what the rows before it give).
    auto& z = p.coordinates;
    for (Eigen::Index i = 0; i < z.size(); ++i) {
        const double lii = p.in_basis(i, i);
        z[i] = lii == 0.0 ? 0.0 : (-p.offset[i] - p.in_basis.row(i).head(i).dot(z.head(i))) / lii;
    }
    p.desired.noalias() = p.basis.transpose() * z;
}

void GeneralizedProjectors::generalizedProjector(int own)
{
    // The tasks above `own`, by decreasing alpha (insertion sort: a few
    // tasks, and std::stable_sort may allocate).
    order_.clear();
    for (int j = 0; j < static_cast<int>(prioritised_.size()); ++j) {
        if (j == own || alpha_(own, j) <= 0.0)
            continue;
        order_.push_back(j);
        for (std::size_t k = order_.size() - 1; k > 0 && alpha_(own, order_[k - 1]) < alpha_(own, order_[k]); --k)
            std::swap(order_[k - 1], order_[k]);
    }
    Prioritised& p = prioritised_[own];
    orders_[static_cast<std::size_t>(own)] = order_; // (within its reserved capacity)
    // A task before it with the same tasks above, at the same alphas, has
    // the same projector (the tasks of one level below the same levels).
    for (int other = 0; other < own; ++other) {
        if (orders_[static_cast<std::size_t>(other)] != order_ ||
            !std::all_of(order_.begin(), order_.end(), [&](int j) { return alpha_(own, j) == alpha_(other, j); }))
            continue;
        const Prioritised& q = prioritised_[other];
        p.above_rows = q.above_rows;
        p.above.topRows(q.above_rows) = q.above.topRows(q.above_rows);
        p.above_alpha.head(q.above_rows) = q.above_alpha.head(q.above_rows);
        return;
    }
    int rows = 0; // stack_ has room for every task's rows
    for (const int j : order_) {
        const auto& basis = prioritised_[j].basis;
        stack_.middleRows(rows, basis.rows()) = basis;
        p.above_alpha.segment(rows, basis.rows()).setConstant(alpha_(own, j));
        rows += static_cast<int>(basis.rows());
    }
    p.above_rows = rows;
    orthonormaliseRows(stack_.topRows(rows), p.above.topRows(rows), residual_, along_);
}

void GeneralizedProjectors::seeThroughProjector(Prioritised& p)
{
    // E_a P = E_a - (E_a B') A B, and the view's offset
    // W^1/2 f + E_a (I - P) dnu* = W^1/2 f + (E_a B' A) (B dnu*).
    const int k = p.above_rows;
    const auto B = p.above.topRows(k);
    auto EBA = p.along_above.leftCols(k);
    EBA.noalias() = p.on_acceleration * B.transpose();
    for (int c = 0; c < k; ++c)
        EBA.col(c) *= p.above_alpha[c];
    p.seen = p.on_acceleration;
    p.seen.noalias() -= EBA * B;
    auto Bd = p.desired_above.head(k);
    Bd.noalias() = B * p.desired;
    p.seen_offset = p.offset;
    p.seen_offset.noalias() += EBA * Bd;
}

void GeneralizedProjectors::correctIdentityTask(Prioritised& p)
{
    // E_a P = S - (S B' A) B on dnu and the view's offset W^1/2 (f + S B'A B
    // dnu*): the task's own rows less K (B dnu - b), K = S B' A, b = B dnu*,
    // on the rows of B that project (a dependent row is zero), so that the
    // correction's rank is the projector's.
    auto& c = p.correction;
    int k = 0;
    for (int r = 0; r < p.above_rows; ++r) {
        if (p.above_alpha[r] <= 0.0 || p.above.row(r).isZero(0.0))
            continue;
        c.B.row(k) = p.above.row(r);
        c.b[k] = p.above.row(r).dot(p.desired);
        forEachColumn(*p.task, [&](int row, int col) {
            c.K(row, k) = col < nv_ ? p.above(r, col) * p.above_alpha[r] : 0.0;
        });
        ++k;
    }
    c.rank = k;
}

WeightedRows GeneralizedProjectors::viewOf(Prioritised& p) const
{
    // E = [W^1/2 E_a P | W^1/2 E_r] on dnu then the rest of X (or dnu alone),
    // W = 1, with the task's weight: the task's own weight carries its ramp.
    const bool whole = p.view.cols() > nv_; // (sized in project)
    auto& E = p.view.E();
    E.leftCols(nv_) = p.seen;
    if (whole)
        E.rightCols(E.cols() - nv_) = p.on_rest;
    p.view.f() = p.seen_offset;
    return {&p.view, &p.view_columns, p.task->weight, p.task->level, p.task->name};
}

const std::vector<WeightedRows>& GeneralizedProjectors::project(const Formulation& formulation)
{
    nv_ = formulation.accelerations; // X's first columns
    const int rest_of_x = formulation.size - nv_;
    const auto& tasks = formulation.tasks;

    // The tasks on dnu, their rows there.
    int count = 0;
    for (const auto& task : tasks)
        if (onAcceleration(task, nv_))
            ++count;
    prioritised_.resize(count);
    orders_.resize(count);
    order_.reserve(count); // (a change of priorities then allocates nothing)
    for (auto& order : orders_) {
        order.clear();
        order.reserve(count);
    }
    int index = 0, all_rows = 0;
    residual_.resize(nv_);
    for (int t = 0; t < static_cast<int>(tasks.size()); ++t) {
        const auto& task = tasks[t];
        if (!onAcceleration(task, nv_))
            continue;
        Prioritised& p = prioritised_[index++];
        p.task = &task;
        p.index = t;
        const auto& norm = *task.function;
        const int rows = norm.rows();
        p.sqrt_weights = norm.getNormWeights().cwiseSqrt();
        p.offset = p.sqrt_weights.cwiseProduct(norm.f());
        if (!norm.isIdentity()) { // (an identity task's view is a correction of its own rows)
            p.on_acceleration.setZero(rows, nv_);
            p.on_rest.setZero(rows, rest_of_x);
            forEachColumn(task, [&](int index, int col) {
                if (col < nv_)
                    p.on_acceleration.col(col) = norm.E().col(index);
                else
                    p.on_rest.col(col - nv_) = norm.E().col(index);
            });
            // Into a vector first: a replicated expression is evaluated into a
            // temporary (an allocation).
            p.on_acceleration.array().colwise() *= p.sqrt_weights.array();
            p.on_rest.array().colwise() *= p.sqrt_weights.array();
        }
        p.basis.resize(rows, nv_);
        p.in_basis.resize(rows, rows);
        all_rows += rows;
    }
    stack_.resize(all_rows, nv_);
    along_.resize(all_rows);
    for (auto& p : prioritised_) {
        const int rows = p.task->rows();
        p.above.resize(all_rows, nv_);
        p.above_alpha.resize(all_rows);
        p.desired.resize(nv_);
        if (p.task->function->isIdentity()) {
            p.correction.K.resize(rows, all_rows);
            p.correction.B.resize(all_rows, nv_);
            p.correction.b.resize(all_rows);
            continue;
        }
        p.coordinates.resize(rows);
        p.along_above.resize(rows, all_rows);
        p.desired_above.resize(all_rows);
        p.seen.resize(rows, nv_);
        p.seen_offset.resize(rows);
        const int cols = beyondAcceleration(*p.task, nv_) ? formulation.size : nv_;
        if (p.view.rows() != rows || p.view.cols() != cols)
            p.view.resize(rows, cols);
        p.view_columns.assign(1, Segment{0, cols});
    }

    alpha_.setZero(count, count);
    for (int i = 0; i < count; ++i)
        for (int j = 0; j < count; ++j)
            if (i != j)
                alpha_(i, j) =
                    std::clamp(formulation.priorities(prioritised_[i].index, prioritised_[j].index), 0.0, 1.0);
    // Orthonormal rows for the tasks above or below another (the others are
    // given as they are and project nothing); an identity task needs them
    // only above another, to be stacked into its projector.
    for (int i = 0; i < count; ++i) {
        Prioritised& p = prioritised_[i];
        const bool above = (alpha_.col(i).array() > 0.0).any();
        if (p.task->function->isIdentity()) {
            if (above)
                unitRows(*p.task, p.sqrt_weights, nv_, p.basis, p.in_basis);
        } else if (above || (alpha_.row(i).array() > 0.0).any()) {
            orthonormaliseRows(p.on_acceleration, p.basis, residual_, along_, &p.in_basis);
        }
    }

    // Every task as it is, but those with a task above them: their view (a
    // task with nothing above it would see itself, at a higher price). Every
    // buffer is sized above, so that a change of priorities allocates nothing.
    cost_.clear();
    cost_.push_back(formulation.regularisation);
    index = 0;
    for (const auto& task : tasks) {
        if (!onAcceleration(task, nv_)) {
            cost_.push_back(task);
            continue;
        }
        const int i = index++;
        Prioritised& p = prioritised_[i];
        if ((alpha_.row(i).array() <= 0.0).all()) {
            cost_.push_back(task);
            continue;
        }
        generalizedProjector(i);
        leastAcceleration(p);
        if (task.function->isIdentity()) {
            correctIdentityTask(p);
            cost_.push_back({task.function, task.columns, task.weight, task.level, task.name, &p.correction});
            continue;
        }
        seeThroughProjector(p);
        cost_.push_back(viewOf(p));
    }
    return cost_;
}

} // namespace orca::optim
