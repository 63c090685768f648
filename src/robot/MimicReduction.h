#pragma once

#include "robot/RigidBodyDynamics.h"

#include <memory>
#include <vector>

namespace orca::robot {

/// The dynamics of a tree whose <mimic> joints follow their leaders, from
/// those of the same tree with every joint free (`extended`, over nv_ext
/// velocities): with G (nv_ext x nv) the map from the degrees of freedom to
/// every joint's velocity, one entry per row (1 for a dof, the multiplier
/// in its leader's column for a follower),
///     nu_ext = G nu,  J = J_ext G,  M = G' M_ext G,  C + G = G' (C + G)_ext,
///     Ag = Ag_ext G,
/// G being constant (q_f = multiplier q_leader + offset), dJ nu = dJ_ext nu_ext.
/// The leader's torque is then the generalised force of every joint it moves.
class MimicReduction final : public RigidBodyDynamics {
public:
    /// column_of[e] and factor[e]: the dof extended velocity e follows, and by how much.
    MimicReduction(std::unique_ptr<RigidBodyDynamics> extended, std::vector<int> column_of, std::vector<double> factor,
                   int nv);

    /// q: every joint's configuration (the followers' set from their leaders); v: the dofs' velocities.
    void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::Vector3d& gravity) override;
    void computeCentroidal(const Eigen::VectorXd& v, const Eigen::Vector3d& gravity, Centroidal& out) const override;

    const Eigen::Matrix3d& jointRotation(int joint) const override { return extended_->jointRotation(joint); }
    const Eigen::Vector3d& jointTranslation(int joint) const override { return extended_->jointTranslation(joint); }

    void frameJacobian(int joint, const Eigen::Vector3d& point, Eigen::Ref<Eigen::MatrixXd> J) const override;
    Eigen::Matrix<double, 6, 1> frameVelocity(int joint, const Eigen::Vector3d& point) const override
    {
        return extended_->frameVelocity(joint, point);
    }
    Eigen::Matrix<double, 6, 1> frameBiasAcceleration(int joint, const Eigen::Vector3d& point) const override
    {
        return extended_->frameBiasAcceleration(joint, point);
    }

private:
    /// out = G' in (in has nv_ext entries, out nv).
    void reduceForces(const Eigen::VectorXd& in, Eigen::VectorXd& out) const;
    /// out = in G, column by column (in has nv_ext columns).
    template <class In, class Out>
    void reduceColumns(const In& in, Out& out) const;

    std::unique_ptr<RigidBodyDynamics> extended_;
    std::vector<int> column_of_;
    std::vector<double> factor_;
    Eigen::VectorXd v_extended_;
    mutable Eigen::MatrixXd J_extended_;
    mutable Centroidal centroidal_extended_;
};

} // namespace orca::robot
