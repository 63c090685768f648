#pragma once

#include <orca/constraint/ViableJointLimitConstraint.h>

namespace orca::constraint {

/// Joint velocity limits -v_max <= qdot <= v_max (the URDF's by default) as
/// bounds on this cycle's joint accelerations, for one control period dt of
/// constant acceleration:  qdot + dt ddq in [v_min, v_max], i.e.
///   (v_min - qdot) / dt <= ddq <= (v_max - qdot) / dt.
/// From inside the limits this interval contains 0, so it never conflicts
/// with the acceleration limits; a joint found beyond its limit is brought
/// back at the capacity A at most (see ViableJointLimitConstraint).
class JointVelocityLimitConstraint : public ViableJointLimitConstraint {
public:
    explicit JointVelocityLimitConstraint(std::string name);

protected:
    void defaultLimits(Eigen::VectorXd& min, Eigen::VectorXd& max) const override;
    void accelerationInterval(double q, double qdot, double min, double max, double A, double dt, double& lower,
                              double& upper) const override;
};

} // namespace orca::constraint
