#pragma once

#include <Eigen/Core>

namespace orca::trajectory {

/// Minimum-jerk interpolation between two vectors (positions in m, joint
/// positions in rad, ...) over a duration T:
///   x(t) = x0 + (x1 - x0) s(t/T),   s(u) = 10 u^3 - 15 u^4 + 6 u^5
/// which starts and ends at rest (zero velocity and acceleration). Before 0
/// it holds x0, after T it holds x1.
class MinJerkTrajectory {
public:
    MinJerkTrajectory() = default;
    /// Throws orca::Error for sizes that differ or a duration that is not > 0.
    MinJerkTrajectory(const Eigen::VectorXd& start, const Eigen::VectorXd& end, double duration);

    double getDuration() const { return duration_; }
    const Eigen::VectorXd& getStart() const { return start_; }
    const Eigen::VectorXd& getEnd() const { return end_; }

    /// Position, velocity and acceleration at time t (from the start).
    void evaluate(double t, Eigen::Ref<Eigen::VectorXd> position, Eigen::Ref<Eigen::VectorXd> velocity,
                  Eigen::Ref<Eigen::VectorXd> acceleration) const;
    Eigen::VectorXd position(double t) const;

    /// The time scaling s(t/T) and its first two time derivatives.
    static void timeScaling(double t, double duration, double& s, double& ds, double& dds);

private:
    Eigen::VectorXd start_, end_;
    double duration_ = 1.0;
};

} // namespace orca::trajectory
