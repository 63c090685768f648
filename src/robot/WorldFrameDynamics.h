#pragma once

#include "robot/RigidBodyDynamics.h"

#include <Eigen/Core>

#include <vector>

namespace orca::robot {

/// One joint of a kinematic tree, and the body it moves, as
/// WorldFrameDynamics reads them (unpacked from Pinocchio's model at load).
struct TreeJoint {
    /// A revolute joint turns about `axis` by q (an unbounded one stores q
    /// as cos q, sin q), a prismatic one slides along it; a free flyer
    /// (the floating base) takes a position and a unit quaternion
    /// (x, y, z, w), and its velocity is its twist in its own frame.
    enum class Kind { Revolute, RevoluteUnbounded, Prismatic, FreeFlyer };
    Kind kind = Kind::Revolute;
    int parent = 0;           ///< 0: the world
    int idx_q = 0, idx_v = 0; ///< where its coordinates start in q and v
    int nv = 1;
    int nv_subtree = 1; ///< its own and its descendants' dofs, from idx_v on
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ(); ///< in the joint frame
    /// The joint frame in its parent's at q = 0.
    Eigen::Matrix3d placement_rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d placement_translation = Eigen::Vector3d::Zero();
    double mass = 0.0;                                     ///< of the body it moves
    Eigen::Vector3d com = Eigen::Vector3d::Zero();         ///< in the joint frame
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();     ///< rotational, about the com
};

/// The rigid-body quantities of one state that the controller reads, in one
/// pass from the root to the leaves and one back, in the world frame.
///
/// Motions (u, w) and forces (f, n) are spatial vectors in world axes at the
/// world origin: u is the velocity of the body point passing through the
/// origin, n the moment about it. Joint i's columns S_i of the Jacobian J
/// then do not depend on the frame the result is wanted in, and a body's
/// inertia adds up over a subtree as three plain sums (m, h = m c,
/// I_O = I_c + m [c]x'[c]x). Going out, with s_i = S_i dq_i:
///     v_i = v_parent + s_i,  a_i = a_parent + v_parent x s_i   (dnu = 0)
///     f_i = Y_i (a_i - g) + v_i x* Y_i v_i                    (Newton-Euler)
/// and coming back, with Yc_i the inertia of the subtree at i:
///     (C + G)_i = S_i' F_i,  F_i = f_i + sum over children F_child
///     Ag_i = Yc_i S_i,       M_i,subtree = S_i' Ag_subtree      (CRBA)
/// M is made below its diagonal and mirrored; the centroidal momentum
/// matrix Ag is moved from the origin to the centre of mass c
/// (n_c = n_O + f x c) on demand. Joint 0 is the world.
class WorldFrameDynamics final : public RigidBodyDynamics {
public:
    WorldFrameDynamics() = default;
    /// joints[0] stands for the world (its other fields unused); armature
    /// (one per dof) is added to M's diagonal.
    WorldFrameDynamics(std::vector<TreeJoint> joints, const Eigen::VectorXd& armature);

    void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::Vector3d& gravity) override;
    void computeCentroidal(const Eigen::VectorXd& v, const Eigen::Vector3d& gravity, Centroidal& out) const override;

    const Eigen::Matrix3d& jointRotation(int joint) const override { return state_[joint].R; }
    const Eigen::Vector3d& jointTranslation(int joint) const override { return state_[joint].p; }

    void frameJacobian(int joint, const Eigen::Vector3d& point, Eigen::Ref<Eigen::MatrixXd> J) const override;
    Eigen::Matrix<double, 6, 1> frameVelocity(int joint, const Eigen::Vector3d& point) const override;
    Eigen::Matrix<double, 6, 1> frameBiasAcceleration(int joint, const Eigen::Vector3d& point) const override;

private:
    /// Per joint: the joint frame's placement, the spatial velocity and
    /// acceleration (dnu = 0) of its body, and the force the body needs and
    /// its inertia, which the way back turns into its subtree's.
    struct State {
        Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        Eigen::Vector3d v_lin = Eigen::Vector3d::Zero(), v_ang = Eigen::Vector3d::Zero();
        Eigen::Vector3d a_lin = Eigen::Vector3d::Zero(), a_ang = Eigen::Vector3d::Zero();
        Eigen::Vector3d f = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
        double m = 0.0;
        Eigen::Vector3d h = Eigen::Vector3d::Zero();
        Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    };

    void placeJoint(int i, const Eigen::VectorXd& q);
    void setJacobianColumn(int col, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular);

    std::vector<TreeJoint> joints_;
    /// Per joint, the placement's rotation P times the joint's rotation
    /// about its axis a, P (cos q I + sin q [a]x + (1 - cos q) a a'), as
    /// constant + cos q * cosine + sin q * sine (for revolute joints).
    struct RotationTerms {
        Eigen::Matrix3d constant, cosine, sine;
    };
    std::vector<RotationTerms> rotation_terms_;
    std::vector<State> state_;
    Eigen::VectorXd armature_;
    Eigen::Matrix<double, 6, Eigen::Dynamic> J_;  ///< S_i, joint by joint, [linear; angular]
    Eigen::Matrix<double, 6, Eigen::Dynamic> Ag_; ///< about the origin
};

} // namespace orca::robot
