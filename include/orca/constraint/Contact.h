#pragma once

#include <orca/constraint/ContactExistenceConditionConstraint.h>
#include <orca/constraint/GenericConstraint.h>
#include <orca/constraint/LinearizedCoulombConstraint.h>
#include <orca/math/Types.h>

#include <Eigen/Core>

#include <string>

namespace orca::constraint {

/// A surface contact at a frame: it adds one external wrench w = [f; tau]
/// (world axes, at the frame origin) to X and constrains, on
/// [dnu ; w] (the rows stacked in this order):
///  - existence (ContactExistenceConditionConstraint): the frame does not
///    accelerate,  J dnu + dJ nu = -Kd J nu;
///  - friction and normal force (LinearizedCoulombConstraint): a pyramid of n
///    faces inscribed in the cone of coefficient mu - margin, and
///    f_min <= f_n <= f_max;
///  - centre of pressure in the sole rectangle [x_min, x_max] x [y_min, y_max]
///    of the frame:  x_min f_z <= -tau_y <= x_max f_z,  y_min f_z <= tau_x <= y_max f_z.
/// On activation and deactivation the normal force bounds ramp from and to 0
/// (an infinite f_max ramps from twice the robot's weight), so that the force
/// moves to or from the other contacts continuously (with several contacts,
/// regularise the wrenches, e.g. RegularisationTask<ExternalWrenches>, so that
/// their split is unique and moves continuously). Units N, N.m, m.
class Contact : public GenericConstraint {
public:
    explicit Contact(std::string name);

    void setContactFrame(const std::string& frame);
    const std::string& getContactFrame() const { return existence_.getContactFrame(); }
    void setFrictionCoeff(double mu) { friction_.setFrictionCoeff(mu); }
    void setNumberOfFaces(int faces);
    void setMargin(double margin) { friction_.setMargin(margin); }
    /// The cone's rotation relative to the contact frame.
    void setConeOrientation(const Eigen::Matrix3d& rotation) { friction_.setConeOrientation(rotation); }
    void setContactRectangle(double x_min, double x_max, double y_min, double y_max);
    void setNormalForceLimits(double f_min, double f_max) { friction_.setNormalForceLimits(f_min, f_max); }
    void setExistenceDamping(double kd) { existence_.setExistenceDamping(kd); }

    /// The two constraints the contact is built from, for reading their
    /// parameters into them directly (as a configuration does).
    ContactExistenceConditionConstraint& existenceConstraint() { return existence_; }
    LinearizedCoulombConstraint& frictionConstraint() { return friction_; }

    /// The wrench of the last solution ([force; torque], world axes, frame origin).
    const math::Vector6d& getWrench() const { return wrench_; }

    bool ownsExternalWrench() const override { return true; }
    int getExternalWrenchFrameIndex() const override { return existence_.getContactFrameIndex(); }
    void setExternalWrenchSolution(const Eigen::Ref<const Eigen::VectorXd>& wrench) override { wrench_ = wrench; }

protected:
    void onResize() override;
    void onActivation() override;
    void onUpdateConstraintFunction(double current_time, double dt) override;

private:
    ContactExistenceConditionConstraint existence_;
    LinearizedCoulombConstraint friction_;
    double x_min_, x_max_, y_min_, y_max_;
    math::Vector6d wrench_ = math::Vector6d::Zero();
};

} // namespace orca::constraint
