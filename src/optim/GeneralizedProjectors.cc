#include "optim/GeneralizedProjectors.h"
#include "optim/TaskPriorities.h"

#include <orca/task/GenericTask.h>

#include <algorithm>

namespace orca::optim {

namespace {
/// Below this fraction of its own norm, what is left of a row once the rows
/// before it are taken out is round-off: the row is dependent.
constexpr double kDependent = 1e-10;

/// Gram-Schmidt on the rows of M, in order, into Q (same shape): each row of Q
/// is orthonormal to those above it, or zero for a dependent row. Twice
/// orthogonalised, so that Q stays orthonormal to round-off. No allocation.
void orthonormaliseRows(const Eigen::Ref<const Eigen::MatrixXd>& M, Eigen::Ref<Eigen::MatrixXd> Q,
                        Eigen::VectorXd& residual)
{
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
        residual = M.row(i).transpose();
        const double norm = residual.norm();
        for (int pass = 0; pass < 2; ++pass)
            for (Eigen::Index j = 0; j < i; ++j)
                residual -= Q.row(j).dot(residual) * Q.row(j).transpose();
        const double left = residual.norm();
        if (norm == 0.0 || left <= kDependent * norm) {
            Q.row(i).setZero();
            continue;
        }
        Q.row(i) = residual.transpose() / left;
    }
}

bool onAcceleration(const task::GenericTask& task, int nv)
{
    return std::any_of(task.getSegments().begin(), task.getSegments().end(),
                       [&](const Segment& s) { return s.size > 0 && s.start < nv; });
}
} // namespace

void GeneralizedProjectors::leastAcceleration(Prioritised& p)
{
    // W^1/2 E_a = L Q with Q's rows orthonormal (zero for a dependent row), so
    // dnu* = Q' z with z the least-squares solution of L z = -W^1/2 f: from
    // the normal equations, damped by round-off so that a dependent row's
    // coordinate (a zero column of L) is 0. No allocation once sized.
    p.in_basis.noalias() = p.on_acceleration * p.basis.transpose();
    p.normal.noalias() = p.in_basis.transpose() * p.in_basis;
    const double damping = 1e-12 * (1.0 + p.normal.diagonal().maxCoeff());
    p.normal.diagonal().array() += damping;
    p.factor.compute(p.normal);
    p.coordinates.noalias() = p.in_basis.transpose() * p.offset;
    p.factor.solveInPlace(p.coordinates);
    p.coordinates = -p.coordinates;
    p.desired.noalias() = p.basis.transpose() * p.coordinates;
}

void GeneralizedProjectors::generalizedProjector(int own, Eigen::MatrixXd& P)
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
    int rows = 0; // stack_ has room for every task's rows
    for (const int j : order_) {
        const auto& basis = prioritised_[j].basis;
        stack_.middleRows(rows, basis.rows()) = basis;
        row_alpha_.segment(rows, basis.rows()).setConstant(alpha_(own, j));
        rows += static_cast<int>(basis.rows());
    }
    auto orthonormal = orthonormal_.topRows(rows);
    orthonormaliseRows(stack_.topRows(rows), orthonormal, residual_);
    // P = I - B' A B
    P.setIdentity(nv_, nv_);
    auto scaled = scaled_.topRows(rows);
    scaled = row_alpha_.head(rows).asDiagonal() * orthonormal;
    P.noalias() -= orthonormal.transpose() * scaled;
}

PriorityView& GeneralizedProjectors::viewOf(const task::GenericTask& task,
                                            const std::shared_ptr<const ControlVariableMapping>& mapping)
{
    for (auto& view : views_)
        if (&view->seen() == &task)
            return *view;
    views_.push_back(std::make_unique<PriorityView>(task));
    views_.back()->follow(mapping);
    return *views_.back();
}

const std::vector<task::GenericTask*>& GeneralizedProjectors::see(
    const std::shared_ptr<const ControlVariableMapping>& mapping, const std::vector<task::GenericTask*>& tasks,
    const task::GenericTask& regularisation, const TaskPriorities& priorities)
{
    nv_ = mapping->getSegment(ControlVariable::GeneralisedAcceleration).size; // X's first columns
    const int rest_of_x = mapping->getTotalSize() - nv_;

    // The tasks on dnu, their rows there.
    int count = 0;
    for (const auto* task : tasks)
        if (task != &regularisation && onAcceleration(*task, nv_))
            ++count;
    prioritised_.resize(count);
    int index = 0, all_rows = 0;
    residual_.resize(nv_);
    for (auto* task : tasks) {
        if (task == &regularisation || !onAcceleration(*task, nv_))
            continue;
        Prioritised& p = prioritised_[index++];
        p.task = task;
        const auto& norm = task->getEuclidianNorm();
        const int rows = norm.rows();
        p.on_acceleration.setZero(rows, nv_);
        p.on_rest.setZero(rows, rest_of_x);
        int offset = 0;
        for (const auto& segment : task->getSegments()) {
            for (int c = 0; c < segment.size; ++c) {
                const int col = segment.start + c;
                if (col < nv_)
                    p.on_acceleration.col(col) = norm.E().col(offset + c);
                else
                    p.on_rest.col(col - nv_) = norm.E().col(offset + c);
            }
            offset += segment.size;
        }
        // Into a vector first: a replicated expression is evaluated into a
        // temporary (an allocation).
        p.sqrt_weights = norm.getNormWeights().cwiseSqrt();
        p.on_acceleration.array().colwise() *= p.sqrt_weights.array();
        p.on_rest.array().colwise() *= p.sqrt_weights.array();
        p.basis.resize(rows, nv_);
        orthonormaliseRows(p.on_acceleration, p.basis, residual_);
        all_rows += rows;
    }
    stack_.resize(all_rows, nv_);
    orthonormal_.resize(all_rows, nv_);
    scaled_.resize(all_rows, nv_);
    row_alpha_.resize(all_rows);

    alpha_.setZero(count, count);
    for (int i = 0; i < count; ++i)
        for (int j = 0; j < count; ++j)
            if (i != j)
                alpha_(i, j) = std::clamp(priorities.get(*prioritised_[j].task, *prioritised_[i].task), 0.0, 1.0) *
                               prioritised_[j].task->getRampFactor();

    // Every task as it is, but those with a task above them: their view.
    seen_.clear();
    index = 0;
    for (auto* task : tasks) {
        if (task == &regularisation || !onAcceleration(*task, nv_)) {
            seen_.push_back(task);
            continue;
        }
        const int i = index++;
        // Every task on dnu through its view, P = I or not: the QP's list of
        // tasks stays the same when priorities change (nothing to allocate).
        PriorityView& view = viewOf(*task, mapping);
        Prioritised& p = prioritised_[i];
        generalizedProjector(i, p.projector);
        const auto& norm = task->getEuclidianNorm();
        p.offset = p.sqrt_weights.cwiseProduct(norm.f());
        leastAcceleration(p);
        view.see(p.projector, p.on_acceleration, p.on_rest, p.offset, p.desired);
        seen_.push_back(&view);
    }
    return seen_;
}

void GeneralizedProjectors::follow(const std::shared_ptr<const ControlVariableMapping>& mapping)
{
    for (auto& view : views_)
        view->follow(mapping);
}

void GeneralizedProjectors::forget(const common::TaskBase& task)
{
    views_.erase(std::remove_if(views_.begin(), views_.end(),
                                [&](const auto& view) {
                                    return static_cast<const common::TaskBase*>(&view->seen()) == &task;
                                }),
                 views_.end());
}

} // namespace orca::optim
