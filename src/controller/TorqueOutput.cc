#include "controller/TorqueOutput.h"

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

void TorqueOutput::resize(int ndof, const Eigen::VectorXd& torque_max)
{
    torque_max_ = torque_max;
    command_.setZero(ndof);
    last_valid_.setZero(ndof);
    has_valid_ = false;
    sent_ = false;
    failures_ = 0;
    source_ = CommandSource::NoCommand;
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
