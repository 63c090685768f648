#include "controller/DriveCommand.h"

#include <orca/common/Error.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace orca::optim {

const char* toString(CommandMode mode)
{
    switch (mode) {
    case CommandMode::Torque: return "torque";
    case CommandMode::JointImpedance: return "joint_impedance";
    case CommandMode::JointPosition: return "joint_position";
    case CommandMode::JointVelocity: return "joint_velocity";
    }
    return "unknown";
}

void DriveCommand::resize(const std::string& owner, int ndof, const Eigen::VectorXd& position_min,
                          const Eigen::VectorXd& position_max, const Eigen::VectorXd& velocity_max,
                          const Eigen::VectorXd& torque_max)
{
    owner_ = owner;
    position_min_ = position_min;
    position_max_ = position_max;
    velocity_max_ = velocity_max;
    torque_max_ = torque_max;
    stiffness_.setZero(ndof);
    damping_.setZero(ndof);
    max_step_.setConstant(ndof, std::numeric_limits<double>::infinity());
    position_.setZero(ndof);
    velocity_.setZero(ndof);
    feedforward_.setZero(ndof);
    started_ = false;
}

void DriveCommand::setMode(CommandMode mode)
{
    if (mode != mode_)
        started_ = false;
    mode_ = mode;
}

void DriveCommand::setGains(const Eigen::VectorXd& stiffness, const Eigen::VectorXd& damping)
{
    const auto n = position_.size();
    for (const auto* gains : {&stiffness, &damping})
        if (gains->size() != n || !gains->allFinite() || (gains->array() < 0.0).any())
            throw Error("Controller '" + owner_ + "': drive gains must be " + std::to_string(n) +
                        " finite values >= 0 (one per degree of freedom), got " + std::to_string(gains->size()) +
                        (gains->size() == n ? " of which some are negative or not finite" : ""));
    stiffness_ = stiffness;
    damping_ = damping;
}

void DriveCommand::setMaximumStep(const Eigen::VectorXd& step)
{
    const auto n = position_.size();
    if (step.size() != n || step.hasNaN() || (step.array() <= 0.0).any())
        throw Error("Controller '" + owner_ + "': the maximum command step must be " + std::to_string(n) +
                    " values > 0 (+inf for none), got " + std::to_string(step.size()) +
                    (step.size() == n ? " of which some are <= 0 or NaN" : ""));
    max_step_ = step;
}

void DriveCommand::update(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                          const Eigen::VectorXd& tau, bool solved, double dt)
{
    switch (mode_) {
    case CommandMode::Torque:
        feedforward_ = tau; // a torque drive is an impedance one without gains
        return;
    case CommandMode::JointImpedance:
        impedance(q, dq, ddq, tau, solved, dt);
        return;
    case CommandMode::JointPosition:
        position(q, dq, ddq, solved, dt);
        return;
    case CommandMode::JointVelocity:
        velocity(q, dq, ddq, solved, dt);
        return;
    }
}

void DriveCommand::driveTorque(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& tau,
                               Eigen::Ref<Eigen::VectorXd> out) const
{
    for (Eigen::Index i = 0; i < q.size(); ++i) {
        double torque = 0.0;
        switch (mode_) {
        case CommandMode::Torque: torque = tau[i]; break;
        case CommandMode::JointImpedance:
        case CommandMode::JointPosition: // (tau_ff is zero in the position mode)
            torque = stiffness_[i] * (position_[i] - q[i]) + damping_[i] * (velocity_[i] - dq[i]) + feedforward_[i];
            break;
        case CommandMode::JointVelocity: torque = damping_[i] * (velocity_[i] - dq[i]); break;
        }
        out[i] = std::clamp(torque, -torque_max_[i], torque_max_[i]);
    }
}

void DriveCommand::impedance(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                             const Eigen::VectorXd& tau, bool solved, double dt)
{
    for (Eigen::Index i = 0; i < q.size(); ++i) {
        const double a = solved ? ddq[i] : 0.0;
        position_[i] = q[i] + dq[i] * dt + 0.5 * a * dt * dt;
        velocity_[i] = dq[i] + a * dt;
        feedforward_[i] = tau[i] - stiffness_[i] * (position_[i] - q[i]) - damping_[i] * (velocity_[i] - dq[i]);
    }
    started_ = true;
}

void DriveCommand::position(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                            bool solved, double dt)
{
    if (!started_) { // the mode's first command starts from the measured state
        position_ = q;
        velocity_ = dq;
    }
    started_ = true;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
        const double wanted = solved ? velocity_[i] + ddq[i] * dt : 0.0; // held after a failure
        const double step = std::clamp(wanted * dt, -max_step_[i], max_step_[i]);
        const double next = std::clamp(position_[i] + step, position_min_[i], position_max_[i]);
        velocity_[i] = (next - position_[i]) / dt;
        position_[i] = next;
    }
    feedforward_.setZero();
}

void DriveCommand::velocity(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                            bool solved, double dt)
{
    if (!started_)
        velocity_ = dq; // the mode's first command starts from the measured velocity
    started_ = true;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
        double next = solved ? velocity_[i] + ddq[i] * dt : 0.0;
        next = std::clamp(next, velocity_[i] - max_step_[i], velocity_[i] + max_step_[i]);
        next = std::clamp(next, -velocity_max_[i], velocity_max_[i]);
        // Not past a position limit at the next cycle (a joint already past
        // one is brought back).
        next = std::clamp(next, (position_min_[i] - q[i]) / dt, (position_max_[i] - q[i]) / dt);
        velocity_[i] = next;
        position_[i] = q[i] + next * dt;
    }
    feedforward_.setZero();
}

} // namespace orca::optim
