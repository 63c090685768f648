#pragma once

#include <Eigen/Core>

namespace orca::common {

/// u = Kp e + Ki integral(e dt) + Kd e_dot, per axis, with the integral
/// clamped to +-windup_limit. The caller gives e_dot (a velocity error),
/// so there is no finite difference and no derivative kick.
///
/// Gains given as a scalar apply to every axis; a vector gain must have one
/// entry per axis (checked when the dimension is known).
class PIDController {
public:
    explicit PIDController(int dimension = 0);

    void resize(int dimension);
    int size() const { return dimension_; }

    void setProportionalGain(const Eigen::VectorXd& kp);
    void setProportionalGain(double kp);
    void setDerivativeGain(const Eigen::VectorXd& kd);
    void setDerivativeGain(double kd);
    void setIntegralGain(const Eigen::VectorXd& ki);
    void setIntegralGain(double ki);
    void setWindupLimit(const Eigen::VectorXd& limit);
    void setWindupLimit(double limit);
    const Eigen::VectorXd& getProportionalGain() const { return kp_; }
    const Eigen::VectorXd& getDerivativeGain() const { return kd_; }
    const Eigen::VectorXd& getIntegralGain() const { return ki_; }
    const Eigen::VectorXd& getWindupLimit() const { return windup_; }

    /// No allocation once sized.
    const Eigen::VectorXd& computeCommand(const Eigen::Ref<const Eigen::VectorXd>& error,
                                          const Eigen::Ref<const Eigen::VectorXd>& error_derivative,
                                          double dt);
    const Eigen::VectorXd& getCommand() const { return command_; }
    void reset();

private:
    void setGain(Eigen::VectorXd& gain, const Eigen::VectorXd& value, const char* what);
    void fitGain(Eigen::VectorXd& gain, const char* what) const;

    int dimension_ = 0;
    Eigen::VectorXd kp_, kd_, ki_, windup_;
    Eigen::VectorXd integral_, command_;
};

} // namespace orca::common
