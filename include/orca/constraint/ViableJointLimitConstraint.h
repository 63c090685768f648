#pragma once

#include <orca/constraint/GenericConstraint.h>

#include <Eigen/Core>

namespace orca::constraint {

/// What the joint position and velocity limits share: a limit on a joint
/// state (min <= s <= max per degree of freedom, the robot's defaults until
/// setLimits) turned into bounds on the joint accelerations of this cycle,
///   lb(q, qdot, dt) <= ddq <= ub(q, qdot, dt),
/// written on ControlVariable::JointAcceleration as variable bounds.
///
/// Both take the acceleration capacity A (rad/s^2 or m/s^2 per joint, the
/// deceleration the joint can always produce; setMaximumAcceleration, 10 by
/// default) and keep the bounds within [-A, A]: when the state is such that
/// the limit cannot be kept with |ddq| <= A (outside the viable set, e.g. at
/// a position limit moving outward at full speed), the bound becomes the
/// largest braking acceleration A instead of an infeasible interval, so the
/// QP stays feasible together with a JointAccelerationLimitConstraint of the
/// same A and the overshoot is the smallest the capacity allows.
class ViableJointLimitConstraint : public GenericConstraint {
public:
    explicit ViableJointLimitConstraint(std::string name);

    /// One entry per degree of freedom, min <= max (orca::Error otherwise).
    void setLimits(const Eigen::VectorXd& min, const Eigen::VectorXd& max);
    const Eigen::VectorXd& getMinLimit() const { return min_; }
    const Eigen::VectorXd& getMaxLimit() const { return max_; }
    /// A > 0, one value for every joint or one per joint.
    void setMaximumAcceleration(double acceleration);
    void setMaximumAcceleration(const Eigen::VectorXd& acceleration);
    const Eigen::VectorXd& getMaximumAcceleration() const { return capacity_; }
    bool isBound() const override { return true; }

protected:
    /// The robot's limits used until setLimits, sized ndof.
    virtual void defaultLimits(Eigen::VectorXd& min, Eigen::VectorXd& max) const = 0;
    /// The acceleration interval of joint i that keeps its state within
    /// [min, max] at the state (q, qdot), for a control period dt and a
    /// capacity A; either end may lie outside [-A, A].
    virtual void accelerationInterval(double q, double qdot, double min, double max, double A, double dt,
                                      double& lower, double& upper) const = 0;

private:
    void onResize() override;
    void onUpdateConstraintFunction(double current_time, double dt) override;

    Eigen::VectorXd min_, max_, capacity_;
    bool user_limits_ = false;
    bool user_capacity_ = false;
    double default_capacity_ = 10.0;
};

} // namespace orca::constraint
