#include "controller/TorqueOutput.h"

#include <orca/common/Error.h>

#include <cmath>

namespace orca::optim {

const char* toString(CommandSource source)
{
    switch (source) {
    case CommandSource::NoCommand: return "NoCommand";
    case CommandSource::Solution: return "Solution";
    case CommandSource::HeldCommand: return "HeldCommand";
    case CommandSource::SafeCommand: return "SafeCommand";
    }
    return "unknown";
}

void TorqueOutput::resize(const std::string& owner, int ndof, const Eigen::VectorXd& torque_max)
{
    owner_ = owner;
    torque_max_ = torque_max;
    command_.setZero(ndof);
    last_valid_.setZero(ndof);
    has_valid_ = false;
    sent_ = false;
    failures_ = 0;
    source_ = CommandSource::NoCommand;
}

void TorqueOutput::setFallbackPolicy(const FallbackPolicy& policy)
{
    if (policy.hold_cycles < 0)
        throw Error("Controller '" + owner_ + "': fallback hold_cycles " + std::to_string(policy.hold_cycles) +
                    ": expected a number of cycles >= 0");
    if (!(std::isfinite(policy.joint_damping) && policy.joint_damping >= 0.0))
        throw Error("Controller '" + owner_ + "': fallback joint_damping " + std::to_string(policy.joint_damping) +
                    ": expected a finite value >= 0");
    policy_ = policy;
}

void TorqueOutput::setRateLimit(const Eigen::VectorXd& max_rate)
{
    const auto n = command_.size();
    if (max_rate.size() != 0 && max_rate.size() != n)
        throw Error("Controller '" + owner_ + "': torque rate limit of size " + std::to_string(max_rate.size()) +
                    ": expected " + std::to_string(n) + " values (one per joint), or none");
    for (Eigen::Index i = 0; i < max_rate.size(); ++i)
        if (!(max_rate[i] > 0.0))
            throw Error("Controller '" + owner_ + "': torque rate limit of joint " + std::to_string(i) + " is " +
                        std::to_string(max_rate[i]) + ": expected a value > 0 (N.m/s; +inf for none)");
    max_rate_ = max_rate;
}

void TorqueOutput::fromSolution(const Eigen::VectorXd& torque, double dt)
{
    failures_ = 0;
    source_ = CommandSource::Solution;
    output(torque, dt);
    last_valid_ = command_;
    has_valid_ = true;
}

void TorqueOutput::afterFailure(const Eigen::VectorXd& safe, double dt)
{
    ++failures_;
    if (has_valid_ && failures_ <= policy_.hold_cycles) {
        source_ = CommandSource::HeldCommand;
        output(last_valid_, dt);
    } else {
        source_ = CommandSource::SafeCommand;
        output(safe, dt);
    }
}

void TorqueOutput::output(const Eigen::VectorXd& candidate, double dt)
{
    for (Eigen::Index i = 0; i < command_.size(); ++i) {
        const double previous = command_[i];
        double tau = std::isfinite(candidate[i]) ? candidate[i] : previous;
        // The rate limit needs a previous command that was sent.
        if (sent_ && i < max_rate_.size() && std::isfinite(max_rate_[i]) && std::isfinite(dt) && dt > 0.0) {
            const double step = max_rate_[i] * dt;
            tau = std::min(std::max(tau, previous - step), previous + step);
        }
        if (i < torque_max_.size() && std::isfinite(torque_max_[i]) && torque_max_[i] > 0.0)
            tau = std::min(std::max(tau, -torque_max_[i]), torque_max_[i]);
        command_[i] = tau;
    }
    sent_ = true;
}

} // namespace orca::optim
