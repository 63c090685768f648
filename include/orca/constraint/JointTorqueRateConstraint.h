#pragma once

#include <orca/constraint/GenericConstraint.h>

#include <Eigen/Core>

namespace orca::constraint {

/// tau_prev - rate dt <= tau_j <= tau_prev + rate dt: the torque command's
/// rate limit inside the QP, so that the command keeps its limits and its
/// continuity together (a limiter after the QP changes a command the limits
/// were kept for). Controller::setTorqueRateLimit adds it, named
/// "TorqueRateLimit", and gives it the last command before each cycle; the
/// output stage's limiter stays as the last guard. The controller makes it
/// soft (weight 1e4), so that the hard limits win where they must: held hard,
/// a torque that may not change fast enough cannot brake before a position
/// limit. Until a command has gone out it bounds nothing.
class JointTorqueRateConstraint : public GenericConstraint {
public:
    explicit JointTorqueRateConstraint(std::string name);

    /// N.m/s (N/s) per joint, > 0; +inf on a joint for no limit.
    /// orca::Error for a wrong size (once sized) or a value <= 0 or NaN.
    void setMaximumRate(const Eigen::VectorXd& rate);
    const Eigen::VectorXd& getMaximumRate() const { return rate_; }
    /// The torque the next solution stays near, over the cycle's dt (tau_j
    /// in the QP's terms: with the gravity removed from the command, the
    /// command plus the gravity torques).
    void setPreviousTorque(const Eigen::VectorXd& torque, double dt);
    /// No previous torque: no bound.
    void clearPreviousTorque();

    bool isBound() const override { return true; }

protected:
    void onResize() override;
    void onUpdateConstraintFunction(double current_time, double dt) override;

private:
    Eigen::VectorXd rate_;
};

} // namespace orca::constraint
