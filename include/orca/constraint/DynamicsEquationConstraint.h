#pragma once

#include <orca/constraint/GenericConstraint.h>
#include <orca/robot/BaseType.h>

#include <Eigen/Core>

#include <string>

namespace orca::constraint {

/// The equation of motion as an equality on the whole optimisation vector:
///   [ -M   S_tau   J_0' ... J_n' ] X = C + G
/// i.e. M dnu + C + G = S_tau tau + sum_i J_i' w_i, with M the mass matrix,
/// C + G the bias forces, J_i the world-aligned Jacobian of wrench i's frame
/// and S_tau = diag(0_6, I_ndof) on a floating base (the base is not actuated,
/// so tau_fb does not enter the dynamics), the identity on a fixed one.
/// Size: nv x size(X) (N, N.m, kg.m^2 / s^2).
///
/// Also usable alone: loadRobotModel(urdf), setGravity(g), update(), then
/// the matrix and the bounds hold the equation at the model's state.
class DynamicsEquationConstraint : public GenericConstraint {
public:
    explicit DynamicsEquationConstraint(std::string name = "DynamicsEquation");

    /// Standalone use: loads its own robot (and a layout of X without wrenches).
    void loadRobotModel(const std::string& urdf_url,
                        robot::BaseType base = robot::BaseType::Fixed);
    void setGravity(const Eigen::Vector3d& gravity);
    /// Recomputes the equation at the robot's current state.
    void update(double current_time = 0.0, double dt = 0.0) { TaskBase::update(current_time, dt); }

    /// The objects owning the wrenches of X, in their order (given by the
    /// controller). A wrench enters the equation at its owner's frame while
    /// the owner is active; without owners the layout's wrench frames are used.
    void setExternalWrenchOwners(std::vector<const common::TaskBase*> owners);

    /// The equation of motion is what the torques are computed from.
    bool canBeSoft() const override { return false; }
    /// The joint rows (after the floating base's) have the identity on
    /// tau_j: they give the joint torques.
    optim::DeterminedColumns determinedColumns() const override;

protected:
    void onResize() override;
    void onUpdateConstraintFunction(double current_time, double dt) override;

private:
    std::vector<int> wrench_frames_;
    std::vector<const common::TaskBase*> owners_;
    Eigen::MatrixXd wrench_jacobian_;
};

} // namespace orca::constraint
