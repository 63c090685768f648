#pragma once

#include "robot/RigidBodyDynamics.h"

#include <pinocchio/multibody/fwd.hpp>

#include <memory>

namespace orca::robot {

/// The rigid-body quantities computed by Pinocchio's own algorithms (CRBA
/// in world convention, RNEA, joint Jacobians, CCRBA, forward kinematics):
/// for the trees WorldFrameDynamics does not compute, those with a planar
/// joint. Every joint kind Pinocchio builds from a URDF is covered; the
/// results are the same quantities, in the same frames, as
/// WorldFrameDynamics gives.
class PinocchioDynamics final : public RigidBodyDynamics {
public:
    /// The model (its gravity included) must outlive this object.
    explicit PinocchioDynamics(const pinocchio::Model& model);
    ~PinocchioDynamics() override;

    /// The gravity is the model's (RobotModel keeps the two the same).
    void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::Vector3d& gravity) override;
    void computeCentroidal(const Eigen::VectorXd& v, const Eigen::Vector3d& gravity, Centroidal& out) const override;

    const Eigen::Matrix3d& jointRotation(int joint) const override;
    const Eigen::Vector3d& jointTranslation(int joint) const override;

    void frameJacobian(int joint, const Eigen::Vector3d& point, Eigen::Ref<Eigen::MatrixXd> J) const override;
    Eigen::Matrix<double, 6, 1> frameVelocity(int joint, const Eigen::Vector3d& point) const override;
    Eigen::Matrix<double, 6, 1> frameBiasAcceleration(int joint, const Eigen::Vector3d& point) const override;

private:
    struct Work; ///< Pinocchio's data and the buffers its algorithms fill
    const pinocchio::Model& model_;
    std::unique_ptr<Work> work_;
};

} // namespace orca::robot
