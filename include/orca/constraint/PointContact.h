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
/// A ball foot (setFootRadius(r), the frame at the ball's centre c): the
/// contact is at the ball's lowest point p = c - r n along the ground's
/// normal n, where the force acts, and the ball rolls without slipping:
///   a_c = alpha x (c - p),  i.e.  (J_lin + r [n]x J_ang) dnu + dJ_lin nu + r n x dJ_ang nu = 0
/// (the Jacobian at p, without the centripetal acceleration of the point of
/// the ball that is there: that point leaves the floor as the ball rolls).
/// Holding the centre instead would ask the floor to let the ball turn in
/// place, which it can only do by slipping (r x the turn).
class PointContact : public FrictionContact {
public:
    explicit PointContact(std::string name);

    /// The force of the last solution (world axes, at the point).
    Eigen::Vector3d getForce() const { return getWrench().head<3>(); }
    /// The foot is a ball of this radius about the frame's origin (0: a point
    /// at the origin).
    void setFootRadius(double radius);
    double getFootRadius() const { return foot_radius_; }

    optim::DeterminedColumns determinedColumns() const override;
    bool transmitsTorque() const override { return false; }
    /// The ball's lowest point now, in the frame's axes (the origin for r = 0).
    Eigen::Vector3d getExternalWrenchPoint() const override;

protected:
    void onResizeKindRows() override;
    void updateKindRows() override;

private:
    double foot_radius_ = 0.0;
};

} // namespace orca::constraint
