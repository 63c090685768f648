#pragma once

#include <orca/formulation/WeightedRows.h>
#include <orca/math/WeightedEuclidianNormFunction.h>
#include <orca/task/TaskBase.h>

#include <Eigen/Core>

namespace orca::task {

/// A task is the weighted distance  w * || E x + f ||^2_W  on its control
/// variable x. The QP cost is  1/2 X' H X + X' g = 1/2 sum_i w_i || E_i x + f_i ||^2_W
/// up to a constant, so each task adds
///   H += w E' W E,   g += w E' W f        (embedded in X's columns)
/// with w the weight times the lifecycle ramp factor.
///
/// To write a task, derive from it, size E and f in onResize() through
/// euclidianNorm().resize(rows, getVariableSize()) and fill them in
/// onUpdateAffineFunction(). Nothing else is needed.
class GenericTask : public common::TaskBase {
public:
    GenericTask(std::string name, optim::ControlVariable variable);

    /// Non-negative weight w (1 by default).
    void setWeight(double weight);
    double getWeight() const { return weight_; }
    /// w times the ramp factor: what the problem uses this cycle.
    double getEffectiveWeight() const { return weight_ * getRampFactor(); }
    /// Per-row weights of the norm W (all 1 by default).
    void setNormWeights(const Eigen::VectorXd& weights);

    /// 0 is the highest priority (used by MultiLevelWeighted).
    void setPriorityLevel(int level);
    int getPriorityLevel() const { return priority_level_; }

    const Eigen::MatrixXd& getE() const { return norm_.E(); }
    const Eigen::VectorXd& getf() const { return norm_.f(); }
    const math::WeightedEuclidianNormFunction& getEuclidianNorm() const { return norm_; }
    /// This cycle's rows for the problem: the function above on the task's
    /// columns, with the effective weight and the priority level.
    optim::WeightedRows rows() const
    {
        return {&norm_, &getSegments(), getEffectiveWeight(), priority_level_, &getName()};
    }

protected:
    math::WeightedEuclidianNormFunction& euclidianNorm() { return norm_; }
    virtual void onUpdateAffineFunction(double current_time, double dt) = 0;

private:
    void onUpdate(double current_time, double dt) final;

    math::WeightedEuclidianNormFunction norm_;
    double weight_ = 1.0;
    int priority_level_ = 0;
};

} // namespace orca::task
