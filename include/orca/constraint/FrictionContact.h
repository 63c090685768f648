#pragma once

#include <orca/constraint/ContactExistenceConditionConstraint.h>
#include <orca/constraint/GenericConstraint.h>
#include <orca/constraint/LinearizedCoulombConstraint.h>
#include <orca/math/Types.h>

#include <Eigen/Core>

#include <string>

namespace orca::constraint {

/// What every contact is made of: one external wrench w = [f; tau] (world
/// axes, at the contact point) added to X, and rows on [dnu ; w] in this order:
///  - existence (ContactExistenceConditionConstraint): the frame, or only its
///    origin, does not accelerate,  J dnu + dJ nu = -Kd J nu;
///  - friction and normal force (LinearizedCoulombConstraint): a pyramid of n
///    faces inscribed in the cone of coefficient mu - margin, and
///    f_min <= f_n <= f_max;
///  - the rows of the kind of contact (Contact: the centre of pressure in the
///    sole; PointContact: no torque).
/// On activation and deactivation the normal force bounds ramp from and to 0
/// (an infinite f_max ramps from twice the robot's weight), so that the force
/// moves to or from the other contacts continuously (with several contacts,
/// regularise the wrenches, e.g. RegularisationTask<ExternalWrenches>, so that
/// their split is unique and moves continuously). Units N, N.m, m.
class FrictionContact : public GenericConstraint {
public:
    void setContactFrame(const std::string& frame);
    const std::string& getContactFrame() const { return existence_.getContactFrame(); }
    void setFrictionCoeff(double mu) { friction_.setFrictionCoeff(mu); }
    void setNumberOfFaces(int faces);
    void setMargin(double margin) { friction_.setMargin(margin); }
    /// The cone's rotation (relative to the contact frame for a Contact, to
    /// the world for a PointContact).
    void setConeOrientation(const Eigen::Matrix3d& rotation) { friction_.setConeOrientation(rotation); }
    void setNormalForceLimits(double f_min, double f_max) { friction_.setNormalForceLimits(f_min, f_max); }
    void setExistenceDamping(double kd) { existence_.setExistenceDamping(kd); }

    /// The two constraints the contact is built from, for reading their
    /// parameters into them directly (as a configuration does).
    ContactExistenceConditionConstraint& existenceConstraint() { return existence_; }
    LinearizedCoulombConstraint& frictionConstraint() { return friction_; }

    /// The wrench of the last solution ([force; torque], world axes, at the
    /// contact point: the frame's origin for a Contact).
    const math::Vector6d& getWrench() const { return wrench_; }

    /// The contact point in the world (the frame's origin for a Contact).
    Eigen::Vector3d getContactPosition() const;

    bool ownsExternalWrench() const override { return true; }
    int getExternalWrenchFrameIndex() const override { return existence_.getContactFrameIndex(); }
    void setExternalWrenchSolution(const Eigen::Ref<const Eigen::VectorXd>& wrench) override { wrench_ = wrench; }

protected:
    /// existence_rows: 6 to hold the frame still, 3 to hold its origin only;
    /// kind_rows: the rows the derived contact writes after the friction rows.
    FrictionContact(std::string name, int existence_rows, int kind_rows);

    /// The first of the rows of the kind of contact.
    int kindRow() const { return existence_rows_ + friction_.getNumberOfRows(); }
    /// The contact frame's index on the robot.
    int frameIndex() const { return existence_.getContactFrameIndex(); }
    const LinearizedCoulombConstraint& friction() const { return friction_; }

    void onResize() override;
    void onActivation() override;
    void onUpdateConstraintFunction(double current_time, double dt) override;
    /// After resize (C zeroed): the constant part of the kind's rows.
    virtual void onResizeKindRows() {}
    /// Each cycle: the varying part of the kind's rows.
    virtual void updateKindRows() {}

private:
    ContactExistenceConditionConstraint existence_;
    LinearizedCoulombConstraint friction_;
    int existence_rows_, kind_rows_;
    math::Vector6d wrench_ = math::Vector6d::Zero();
};

} // namespace orca::constraint
