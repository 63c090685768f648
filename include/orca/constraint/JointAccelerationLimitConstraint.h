#pragma once

#include <orca/constraint/JointBoundConstraint.h>

namespace orca::constraint {

/// min <= dnu_j <= max  (rad/s^2 or m/s^2). URDF has no acceleration limits,
/// so until setLimits is called the bounds are infinite.
class JointAccelerationLimitConstraint : public JointBoundConstraint {
public:
    explicit JointAccelerationLimitConstraint(std::string name);

protected:
    void defaultLimits(Eigen::VectorXd& min, Eigen::VectorXd& max) const override;
};

} // namespace orca::constraint
