#pragma once

#include <orca/constraint/GenericConstraint.h>
#include <orca/math/Types.h>

#include <Eigen/Core>

#include <string>

namespace orca::constraint {

/// A surface contact at a frame: it adds one external wrench w = [f; tau]
/// (world axes, at the frame origin) to X and constrains, on
/// [dnu ; w] (the rows stacked in this order):
///  - existence: the frame does not accelerate,  J dnu + dJ nu = -Kd J nu
///    (Kd: an optional damping of the residual velocity, 0 by default);
///  - friction: a linearised Coulomb pyramid of n faces inscribed in the cone
///    of coefficient mu - margin about the cone's normal (the frame's z turned
///    by the cone orientation):  t_k . f <= mu' f_n,  mu' = (mu - margin) cos(pi/n);
///  - centre of pressure in the sole rectangle [x_min, x_max] x [y_min, y_max]
///    of the frame:  x_min f_z <= -tau_y <= x_max f_z,  y_min f_z <= tau_x <= y_max f_z;
///  - normal force:  f_min <= f_n <= f_max.
/// On activation and deactivation the normal force bounds ramp from and to 0
/// (an infinite f_max ramps from twice the robot's weight), so that the force
/// moves to or from the other contacts continuously (with several contacts,
/// regularise the wrenches, e.g. RegularisationTask<ExternalWrenches>, so that
/// their split is unique and moves continuously). Units N, N.m, m.
class Contact : public GenericConstraint {
public:
    explicit Contact(std::string name);

    void setContactFrame(const std::string& frame);
    const std::string& getContactFrame() const { return frame_; }
    void setFrictionCoeff(double mu);
    void setNumberOfFaces(int faces);
    void setMargin(double margin);
    /// The cone's rotation relative to the contact frame.
    void setConeOrientation(const Eigen::Matrix3d& rotation);
    void setContactRectangle(double x_min, double x_max, double y_min, double y_max);
    void setNormalForceLimits(double f_min, double f_max);
    void setExistenceDamping(double kd);

    /// The wrench of the last solution ([force; torque], world axes, frame origin).
    const math::Vector6d& getWrench() const { return wrench_; }

    bool ownsExternalWrench() const override { return true; }
    int getExternalWrenchFrameIndex() const override { return frame_index_; }
    void setExternalWrenchSolution(const Eigen::Ref<const Eigen::VectorXd>& wrench) override { wrench_ = wrench; }

    /// contact_frame, friction_coeff, number_of_faces, margin,
    /// contact_rectangle [x_min, x_max, y_min, y_max], normal_force_limits
    /// [f_min, f_max], existence_damping, and the TaskBase keys.
    void configure(const common::ConfigurationNode& node) override;

protected:
    void onResize() override;
    void onActivation() override;
    void onUpdateConstraintFunction(double current_time, double dt) override;

private:
    std::string frame_;
    int frame_index_ = -1;
    double mu_ = 0.5, margin_ = 0.0, kd_ = 0.0;
    int faces_ = 4;
    Eigen::Matrix3d cone_orientation_ = Eigen::Matrix3d::Identity();
    double x_min_, x_max_, y_min_, y_max_;
    double f_min_ = 0.0, f_max_;
    math::Vector6d wrench_ = math::Vector6d::Zero();
    Eigen::MatrixXd J_;
};

} // namespace orca::constraint
