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
///
/// A ball foot (setFootRadius(r), the frame at the ball's centre): the
/// contact holds the point of the foot that is lowest along the cone's
/// normal at activation, and the force acts there. As the leg turns the ball
/// pivots on that point, which to first order is how it rolls without
/// slipping; holding the centre instead would ask the floor to let the ball
/// turn in place, which it can only do by slipping (r x the turn).
class PointContact : public FrictionContact {
public:
    explicit PointContact(std::string name);

    /// The force of the last solution (world axes, at the point).
    Eigen::Vector3d getForce() const { return getWrench().head<3>(); }
    /// The foot is a ball of this radius about the frame's origin (0: a point
    /// at the origin). Takes effect at the next activation.
    void setFootRadius(double radius);
    double getFootRadius() const { return foot_radius_; }

    optim::DeterminedColumns determinedColumns() const override;
    bool transmitsTorque() const override { return false; }

protected:
    void onActivation() override;
    void onResizeKindRows() override;

private:
    double foot_radius_ = 0.0;
};

} // namespace orca::constraint
