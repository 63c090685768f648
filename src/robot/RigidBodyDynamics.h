#pragma once

#include <Eigen/Core>

namespace orca::robot {

/// The rigid-body quantities of one state that RobotModel reads, whoever
/// computes them: WorldFrameDynamics for the trees of one-dof and free
/// joints, PinocchioDynamics for every other tree a URDF can hold, and
/// MimicReduction over either when joints follow others.
///
/// q and v are Pinocchio's configuration and velocity of the model; joints
/// are Pinocchio's joint indices (0, the world). Spatial motions are in
/// world axes at the world origin, [linear; angular], the linear part the
/// velocity of the body point passing through the origin.
class RigidBodyDynamics {
public:
    virtual ~RigidBodyDynamics() = default;

    /// Every quantity below, at this state.
    virtual void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::Vector3d& gravity) = 0;

    /// The centroidal momentum matrix Ag, with the centroidal momentum
    /// h = Ag nu [linear; angular about the CoM] and its rate at dnu = 0.
    struct Centroidal {
        Eigen::MatrixXd Ag; ///< 6 x nv
        Eigen::Matrix<double, 6, 1> momentum = Eigen::Matrix<double, 6, 1>::Zero();
        Eigen::Matrix<double, 6, 1> bias_rate = Eigen::Matrix<double, 6, 1>::Zero();
    };
    /// Those of the state compute() was given, into `out` (no allocation
    /// once sized; most controllers never need them).
    virtual void computeCentroidal(const Eigen::VectorXd& v, const Eigen::Vector3d& gravity,
                                   Centroidal& out) const = 0;

    /// The placement of a joint's frame in the world.
    virtual const Eigen::Matrix3d& jointRotation(int joint) const = 0;
    virtual const Eigen::Vector3d& jointTranslation(int joint) const = 0;

    /// At `point` (world), in world axes, [linear; angular], of the frame
    /// rigidly attached to `joint`: its Jacobian (J has nv columns), its
    /// velocity, and its classical acceleration at dnu = 0 (dJ nu).
    virtual void frameJacobian(int joint, const Eigen::Vector3d& point, Eigen::Ref<Eigen::MatrixXd> J) const = 0;
    virtual Eigen::Matrix<double, 6, 1> frameVelocity(int joint, const Eigen::Vector3d& point) const = 0;
    virtual Eigen::Matrix<double, 6, 1> frameBiasAcceleration(int joint, const Eigen::Vector3d& point) const = 0;

    virtual const Eigen::MatrixXd& massMatrix() const = 0;     ///< M, armature included
    virtual const Eigen::VectorXd& biasForces() const = 0;     ///< C + G
    virtual const Eigen::VectorXd& gravityTorques() const = 0; ///< G
    virtual const Eigen::Vector3d& centerOfMass() const = 0;
};

} // namespace orca::robot
