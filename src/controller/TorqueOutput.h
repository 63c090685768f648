#pragma once

#include <orca/controller/FallbackPolicy.h>

#include <Eigen/Core>

#include <string>

namespace orca::optim {

/// The last stage of a cycle, between the solution and the motors:
///  1. the source: the solution's torques, or after a failure the held or
///     the safe command (FallbackPolicy);
///  2. the rate limit, if set: each torque moves by at most max_rate * dt
///     from the previous command (not on the first command);
///  3. the torque limits: the command is clamped into [-max, max].
/// The command is finite at every step: a non-finite candidate is replaced
/// by the previous command (zero before any).
class TorqueOutput {
public:
    /// ndof torques, within +-torque_max (non-finite or non-positive entries:
    /// no limit), for the controller named `owner` (in error messages).
    void resize(const std::string& owner, int ndof, const Eigen::VectorXd& torque_max);
    /// orca::Error for a negative hold count or a negative or non-finite damping.
    void setFallbackPolicy(const FallbackPolicy& policy);
    const FallbackPolicy& getFallbackPolicy() const { return policy_; }
    /// N.m/s per joint; infinite entries, or an empty vector, for none.
    /// orca::Error for a wrong size or a value <= 0.
    void setRateLimit(const Eigen::VectorXd& max_rate);
    const Eigen::VectorXd& getRateLimit() const { return max_rate_; }

    /// This cycle's solution gave `torque`.
    void fromSolution(const Eigen::VectorXd& torque, double dt);
    /// This cycle failed; `safe` is the safe command at this state.
    void afterFailure(const Eigen::VectorXd& safe, double dt);

    const Eigen::VectorXd& command() const { return command_; }
    CommandSource source() const { return source_; }
    int consecutiveFailures() const { return failures_; }

private:
    void output(const Eigen::VectorXd& candidate, double dt);

    std::string owner_;
    FallbackPolicy policy_;
    Eigen::VectorXd torque_max_, max_rate_;
    Eigen::VectorXd command_, last_valid_;
    bool has_valid_ = false;
    bool sent_ = false; ///< a command went out (the rate limit starts from it)
    int failures_ = 0;
    CommandSource source_ = CommandSource::NoCommand;
};

} // namespace orca::optim
