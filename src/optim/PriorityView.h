#pragma once

#include <orca/task/GenericTask.h>

#include <Eigen/Core>

#include <memory>

namespace orca::optim {

/// A task as the Generalized strategy's QP sees it: its distance to the
/// acceleration it asks for, seen through a projector P (see
/// GeneralizedProjectors.h), on the whole X:
///     w || W^1/2 E_a P (dnu - dnu*) + W^1/2 E_r r ||^2,
///     dnu* = (W^1/2 E_a)^+ (-W^1/2 f)   (the least acceleration it asks for),
/// E_a the task's columns on dnu, E_r those on the rest r of X, w its
/// effective weight. With P = I it is the task itself (up to a constant when
/// E_a has dependent rows). Built by the controller, never added to it.
class PriorityView : public task::GenericTask {
public:
    explicit PriorityView(const task::GenericTask& task);

    /// Takes X's layout (after it changed).
    void follow(std::shared_ptr<const ControlVariableMapping> mapping);
    /// This cycle's view: P (nv x nv), W^1/2 E_a, W^1/2 E_r and dnu*.
    /// No allocation.
    void see(const Eigen::MatrixXd& projector, const Eigen::MatrixXd& on_acceleration,
             const Eigen::MatrixXd& on_rest, const Eigen::VectorXd& desired);
    const task::GenericTask& seen() const { return task_; }

protected:
    void onResize() override;
    void onUpdateAffineFunction(double, double) override {}

private:
    const task::GenericTask& task_;
};

} // namespace orca::optim
