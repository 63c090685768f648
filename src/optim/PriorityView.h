#pragma once

#include <orca/task/GenericTask.h>

#include <Eigen/Core>

#include <memory>

namespace orca::optim {

/// A task as the Generalized strategy's QP sees it: on the whole X,
///     w || W^1/2 (E_a P dnu + E_r r + f) + W^1/2 E_a (I - P) dnu* ||^2,
///     dnu* = (W^1/2 E_a)^+ (-W^1/2 f)   (the least acceleration it asks for),
/// E_a the task's columns on dnu, E_r those on the rest r of X, P a projector
/// (see GeneralizedProjectors.h), w the task's effective weight. With P = I
/// it is the task itself; for a task on dnu alone it is the distance to what
/// it asks for seen through P, || W^1/2 E_a P (dnu - dnu*) ||^2 (up to a
/// constant when E_a has dependent rows), written on dnu alone. Built by the
/// controller, never added to it.
class PriorityView : public task::GenericTask {
public:
    explicit PriorityView(const task::GenericTask& task);

    /// Takes X's layout (after it changed).
    void follow(std::shared_ptr<const ControlVariableMapping> mapping);
    /// This cycle's view: W^1/2 E_a P, W^1/2 E_r and its offset
    /// W^1/2 f + W^1/2 E_a (I - P) dnu* (GeneralizedProjectors computes
    /// them). No allocation.
    void see(const Eigen::MatrixXd& seen_on_acceleration, const Eigen::MatrixXd& on_rest, const Eigen::VectorXd& offset);
    const task::GenericTask& seen() const { return task_; }

protected:
    void onResize() override;
    void onUpdateAffineFunction(double, double) override {}

private:
    const task::GenericTask& task_;
};

} // namespace orca::optim
