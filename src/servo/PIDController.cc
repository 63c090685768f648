#include <orca/common/Error.h>
#include <orca/servo/PIDController.h>

#include <limits>

namespace orca::common {

PIDController::PIDController(int dimension)
    : kp_(Eigen::VectorXd::Zero(1))
    , kd_(Eigen::VectorXd::Zero(1))
    , ki_(Eigen::VectorXd::Zero(1))
    , windup_(Eigen::VectorXd::Constant(1, std::numeric_limits<double>::infinity()))
{
    resize(dimension);
}

void PIDController::fitGain(Eigen::VectorXd& gain, const char* what) const
{
    if (gain.size() == dimension_ || dimension_ == 0)
        return; // right size, or dimension not known yet: checked again by resize()
    if (gain.size() == 1) {
        gain = Eigen::VectorXd::Constant(dimension_, gain[0]);
        return;
    }
    throw Error(std::string("PIDController: ") + what + " has " + std::to_string(gain.size()) +
                " entries, expected " + std::to_string(dimension_) + " (one per axis) or a scalar");
}

void PIDController::resize(int dimension)
{
    if (dimension < 0)
        throw Error("PIDController: dimension " + std::to_string(dimension) + ", expected >= 0");
    if (dimension == 0)
        return;
    // A gain set as a scalar before the size was known applies to every axis.
    auto broadcast = [](Eigen::VectorXd& gain) {
        if (gain.size() > 0 && (gain.array() == gain[0]).all())
            gain.conservativeResize(1);
    };
    if (dimension != dimension_) {
        broadcast(kp_);
        broadcast(kd_);
        broadcast(ki_);
        broadcast(windup_);
    }
    dimension_ = dimension;
    fitGain(kp_, "the proportional gain");
    fitGain(kd_, "the derivative gain");
    fitGain(ki_, "the integral gain");
    fitGain(windup_, "the windup limit");
    integral_.setZero(dimension_);
    command_.setZero(dimension_);
}

void PIDController::setGain(Eigen::VectorXd& gain, const Eigen::VectorXd& value, const char* what)
{
    // +inf is a meaningful windup limit (none), never a meaningful gain.
    const bool may_be_infinite = &gain == &windup_;
    if (value.hasNaN() || (!may_be_infinite && !value.allFinite()))
        throw Error(std::string("PIDController: ") + what + " must be finite");
    if ((value.array() < 0.0).any())
        throw Error(std::string("PIDController: ") + what + " must be non-negative");
    Eigen::VectorXd candidate = value;
    fitGain(candidate, what);
    gain = candidate;
}

void PIDController::setProportionalGain(const Eigen::VectorXd& kp) { setGain(kp_, kp, "the proportional gain"); }
void PIDController::setProportionalGain(double kp) { setProportionalGain(Eigen::VectorXd::Constant(1, kp)); }
void PIDController::setDerivativeGain(const Eigen::VectorXd& kd) { setGain(kd_, kd, "the derivative gain"); }
void PIDController::setDerivativeGain(double kd) { setDerivativeGain(Eigen::VectorXd::Constant(1, kd)); }
void PIDController::setIntegralGain(const Eigen::VectorXd& ki) { setGain(ki_, ki, "the integral gain"); }
void PIDController::setIntegralGain(double ki) { setIntegralGain(Eigen::VectorXd::Constant(1, ki)); }
void PIDController::setWindupLimit(const Eigen::VectorXd& limit) { setGain(windup_, limit, "the windup limit"); }
void PIDController::setWindupLimit(double limit) { setWindupLimit(Eigen::VectorXd::Constant(1, limit)); }

const Eigen::VectorXd& PIDController::computeCommand(const Eigen::Ref<const Eigen::VectorXd>& error,
                                                     const Eigen::Ref<const Eigen::VectorXd>& error_derivative,
                                                     double dt)
{
    if (dt > 0.0)
        integral_ = (integral_ + error * dt).cwiseMax(-windup_).cwiseMin(windup_);
    command_ = kp_.cwiseProduct(error) + kd_.cwiseProduct(error_derivative) + ki_.cwiseProduct(integral_);
    return command_;
}

void PIDController::reset()
{
    integral_.setZero();
    command_.setZero();
}

} // namespace orca::common
