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

    // What compute() leaves, whoever computes it.
    const Eigen::MatrixXd& massMatrix() const { return M_; }                ///< M, armature included
    const Eigen::VectorXd& biasForces() const { return bias_; }             ///< C + G
    const Eigen::VectorXd& gravityTorques() const { return gravity_torques_; } ///< G
    const Eigen::Vector3d& centerOfMass() const { return com_; }

protected:
    /// The quantities above for nv velocities, zero until compute().
    explicit RigidBodyDynamics(Eigen::Index nv)
        : M_(Eigen::MatrixXd::Zero(nv, nv))
        , bias_(Eigen::VectorXd::Zero(nv))
        , gravity_torques_(Eigen::VectorXd::Zero(nv))
    {
    }

    Eigen::MatrixXd M_;
    Eigen::VectorXd bias_, gravity_torques_;
    Eigen::Vector3d com_ = Eigen::Vector3d::Zero();

    /// A body's spatial velocity (v, w) at the origin, at `point`: v + w x p.
    static Eigen::Matrix<double, 6, 1> velocityAt(const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                                                  const Eigen::Vector3d& point)
    {
        Eigen::Matrix<double, 6, 1> velocity;
        velocity.head<3>() = v + w.cross(point);
        velocity.tail<3>() = w;
        return velocity;
    }
    /// The classical acceleration of the body point at `point`, from the
    /// body's spatial velocity (v, w) and acceleration (a, alpha) at the
    /// origin: the spatial one at the point plus w x (the point's velocity).
    static Eigen::Matrix<double, 6, 1> classicalAccelerationAt(const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                                                               const Eigen::Vector3d& a, const Eigen::Vector3d& alpha,
                                                               const Eigen::Vector3d& point)
    {
        Eigen::Matrix<double, 6, 1> acceleration;
        acceleration.head<3>() = a + alpha.cross(point) + w.cross(v + w.cross(point));
        acceleration.tail<3>() = alpha;
        return acceleration;
    }
    /// A Jacobian column S (at the origin) at `point`, into column `col` of J.
    template <class Column>
    static void columnAt(const Column& S, const Eigen::Vector3d& point, Eigen::Ref<Eigen::MatrixXd> J, Eigen::Index col)
    {
        J.block<3, 1>(0, col) = S.template head<3>() + S.template tail<3>().cross(point);
        J.block<3, 1>(3, col) = S.template tail<3>();
    }
};

} // namespace orca::robot
