#pragma once

#include <orca/constraint/GenericConstraint.h>

#include <Eigen/Core>

#include <string>

namespace orca::constraint {

/// Friction and normal force limits on a contact wrench w = [f; tau]
/// (world axes, N), the linearised Coulomb cone:
///   t_k . f <= mu' n . f    for the n faces k = 0..n-1,  mu' = (mu - margin) cos(pi / n)
///   f_min <= n . f <= f_max
/// with n the cone's normal and t_k its tangent directions: the axes of the
/// contact frame turned by the cone orientation (normal = z), or of the world
/// for ConeAxes::World (a point contact, whose frame turns freely on the
/// ground). The pyramid is inscribed in
/// the cone of coefficient mu - margin, so any force it admits is admitted by
/// the true cone. On its own it acts on ControlVariable::ExternalWrench (the
/// wrench given by setExternalWrenchIndex); Contact uses its rows.
class LinearizedCoulombConstraint : public GenericConstraint {
public:
    /// What the cone orientation is relative to.
    enum class ConeAxes { ContactFrame, World };

    explicit LinearizedCoulombConstraint(std::string name);

    void setContactFrame(const std::string& frame);
    const std::string& getContactFrame() const { return frame_; }
    void setFrictionCoeff(double mu);
    double getFrictionCoeff() const { return mu_; }
    void setNumberOfFaces(int faces);
    int getNumberOfFaces() const { return faces_; }
    void setMargin(double margin);
    double getMargin() const { return margin_; }
    /// The cone's rotation relative to the contact frame (or the world, see ConeAxes).
    void setConeOrientation(const Eigen::Matrix3d& rotation);
    const Eigen::Matrix3d& getConeOrientation() const { return cone_orientation_; }
    void setConeAxes(ConeAxes axes) { cone_axes_ = axes; }
    ConeAxes getConeAxes() const { return cone_axes_; }
    void setNormalForceLimits(double f_min, double f_max);
    double getMinNormalForce() const { return f_min_; }
    double getMaxNormalForce() const { return f_max_; }

    /// faces + 1 rows.
    int getNumberOfRows() const { return faces_ + 1; }
    /// The rows at the robot's current state written into a caller's block
    /// (C: rows x 6, on [f; tau]), with the normal force bounds scaled by
    /// force_scale (a contact's ramp; an infinite f_max is then replaced by
    /// twice the robot's weight while force_scale < 1). No allocation.
    void computeRows(Eigen::Ref<Eigen::MatrixXd> C, Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub,
                     double force_scale) const;
    void resolveFrame();

protected:
    void onResize() override;
    void onActivation() override;
    void onUpdateConstraintFunction(double current_time, double dt) override;

private:
    std::string frame_;
    int frame_index_ = -1;
    double mu_ = 0.5, margin_ = 0.0;
    int faces_ = 4;
    Eigen::Matrix3d cone_orientation_ = Eigen::Matrix3d::Identity();
    ConeAxes cone_axes_ = ConeAxes::ContactFrame;
    double f_min_ = 0.0, f_max_;
};

} // namespace orca::constraint
