#include "robot/PinocchioDynamics.h"

#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>

#include <vector>

namespace orca::robot {

namespace {
// The argument types Pinocchio's library instantiates its algorithms for:
// other types would compile each algorithm again in this unit.
using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
using Matrix6xRef = Eigen::Ref<pinocchio::Data::Matrix6x>;
} // namespace

struct PinocchioDynamics::Work {
    explicit Work(const pinocchio::Model& model)
        : data(model)
        , q(model.nq)
        , zero_acceleration(Eigen::VectorXd::Zero(model.nv))
        , joint_jacobian(6, model.nv)
        , velocity(model.njoints)
        , acceleration(model.njoints)
    {
    }
    mutable pinocchio::Data data;
    Eigen::VectorXd q; ///< of the last compute, for the centroidal quantities read later
    Eigen::VectorXd zero_acceleration;
    mutable pinocchio::Data::Matrix6x joint_jacobian;
    /// Per joint, its body's spatial velocity and acceleration at dnu = 0,
    /// in world axes at the origin.
    std::vector<pinocchio::Motion> velocity, acceleration;
};

PinocchioDynamics::PinocchioDynamics(const pinocchio::Model& model)
    : RigidBodyDynamics(model.nv)
    , model_(model)
    , work_(std::make_unique<Work>(model))
{
}

PinocchioDynamics::~PinocchioDynamics() = default;

void PinocchioDynamics::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::Vector3d&)
{
    auto& data = work_->data;
    work_->q = q;
    const ConstVectorRef q_ref(q), v_ref(v), a_ref(work_->zero_acceleration);
    pinocchio::computeJointJacobians(model_, data, q_ref);
    pinocchio::crba(model_, data, q_ref, pinocchio::Convention::WORLD);
    M_ = data.M;
    M_.triangularView<Eigen::StrictlyLower>() = M_.transpose();
    bias_ = pinocchio::nonLinearEffects(model_, data, q_ref, v_ref);
    gravity_torques_ = pinocchio::computeGeneralizedGravity(model_, data, q_ref);
    com_ = pinocchio::centerOfMass(model_, data, q_ref, false);
    // Last, so that data.v and data.a hold this state's velocities and
    // accelerations at dnu = 0 (the algorithms above reuse them).
    pinocchio::forwardKinematics(model_, data, q_ref, v_ref, a_ref);
    for (pinocchio::JointIndex i = 0; i < static_cast<pinocchio::JointIndex>(model_.njoints); ++i) {
        work_->velocity[i] = data.oMi[i].act(data.v[i]);
        work_->acceleration[i] = data.oMi[i].act(data.a[i]);
    }
}

void PinocchioDynamics::computeCentroidal(const Eigen::VectorXd& v, const Eigen::Vector3d&, Centroidal& out) const
{
    auto& data = work_->data;
    const ConstVectorRef q_ref(work_->q), v_ref(v), a_ref(work_->zero_acceleration);
    // The rate at dnu = 0 first: ccrba below leaves Ag and h of the state.
    pinocchio::computeCentroidalMomentumTimeVariation(model_, data, q_ref, v_ref, a_ref);
    out.bias_rate = data.dhg.toVector();
    pinocchio::ccrba(model_, data, q_ref, v_ref);
    out.Ag = data.Ag;
    out.momentum = data.hg.toVector();
    // Both passes ran the kinematics again, to the same placements and
    // velocities; the accelerations are those at dnu = 0 again.
}

const Eigen::Matrix3d& PinocchioDynamics::jointRotation(int joint) const { return work_->data.oMi[joint].rotation(); }

const Eigen::Vector3d& PinocchioDynamics::jointTranslation(int joint) const
{
    return work_->data.oMi[joint].translation();
}

void PinocchioDynamics::frameJacobian(int joint, const Eigen::Vector3d& point, Eigen::Ref<Eigen::MatrixXd> J) const
{
    auto& S = work_->joint_jacobian;
    S.setZero(); // getJointJacobian writes the columns of the joint's support only
    pinocchio::getJointJacobian(model_, work_->data, static_cast<pinocchio::JointIndex>(joint), pinocchio::WORLD,
                                Matrix6xRef(S));
    for (Eigen::Index col = 0; col < S.cols(); ++col)
        columnAt(S.col(col), point, J, col);
}

Eigen::Matrix<double, 6, 1> PinocchioDynamics::frameVelocity(int joint, const Eigen::Vector3d& point) const
{
    const pinocchio::Motion& v = work_->velocity[joint];
    return velocityAt(v.linear(), v.angular(), point);
}

Eigen::Matrix<double, 6, 1> PinocchioDynamics::frameBiasAcceleration(int joint, const Eigen::Vector3d& point) const
{
    const pinocchio::Motion& v = work_->velocity[joint];
    const pinocchio::Motion& a = work_->acceleration[joint];
    return classicalAccelerationAt(v.linear(), v.angular(), a.linear(), a.angular(), point);
}

} // namespace orca::robot
