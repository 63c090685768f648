#pragma once

#include <orca/constraint/JointBoundConstraint.h>

namespace orca::constraint {

/// -tau_max <= tau_j <= tau_max  (N.m or N), tau_max from the URDF's effort
/// limits unless setLimits is called.
class JointTorqueLimitConstraint : public JointBoundConstraint {
public:
    explicit JointTorqueLimitConstraint(std::string name);

protected:
    void defaultLimits(Eigen::VectorXd& min, Eigen::VectorXd& max) const override;
};

} // namespace orca::constraint
