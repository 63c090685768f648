#pragma once

#include <orca/constraint/FrictionContact.h>

#include <Eigen/Core>

#include <string>

namespace orca::constraint {

/// A point contact at a frame (a ball foot, a fingertip): it transmits a
/// force and no torque. Its origin does not accelerate (3 existence rows,
/// the frame's orientation is free), the force stays in the friction pyramid
/// within its normal bounds (see FrictionContact), and the torque of its
/// wrench is zero:  tau = 0  (3 rows that give the torque's columns of X
/// outright, so that the reduced problem keeps only the 3 force variables;
/// the dynamics takes the force alone, J_lin' f).
/// The frame turns freely, so the friction cone is not attached to it: its
/// orientation (setConeOrientation) is relative to the world, the ground's,
/// with the normal along the world's z by default.
class PointContact : public FrictionContact {
public:
    explicit PointContact(std::string name);

    /// The force of the last solution (world axes, at the point).
    Eigen::Vector3d getForce() const { return getWrench().head<3>(); }

    optim::DeterminedColumns determinedColumns() const override;
    bool transmitsTorque() const override { return false; }

protected:
    void onResizeKindRows() override;
};

} // namespace orca::constraint
