#pragma once

#include <orca/constraint/GenericConstraint.h>

#include <Eigen/Core>

namespace orca::constraint {

/// A constant box  min <= x <= max  on a per-joint control variable
/// (one entry per degree of freedom). Until setLimits is called the limits
/// are the robot's defaults (defaultLimits()).
class JointBoundConstraint : public GenericConstraint {
public:
    JointBoundConstraint(std::string name, optim::ControlVariable variable);

    /// One entry per degree of freedom, min <= max (throws orca::Error otherwise).
    void setLimits(const Eigen::VectorXd& min, const Eigen::VectorXd& max);
    const Eigen::VectorXd& getMinLimit() const { return min_; }
    const Eigen::VectorXd& getMaxLimit() const { return max_; }

    bool isBound() const override { return true; }

protected:
    /// The limits used until setLimits, sized ndof (the robot is known here).
    virtual void defaultLimits(Eigen::VectorXd& min, Eigen::VectorXd& max) const = 0;

    void onResize() override;
    void onUpdateConstraintFunction(double current_time, double dt) override;

private:
    Eigen::VectorXd min_, max_;
    bool user_limits_ = false;
};

} // namespace orca::constraint
