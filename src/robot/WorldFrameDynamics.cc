#include "robot/WorldFrameDynamics.h"

#include <Eigen/Geometry>

#include <cmath>
#include <utility>

namespace orca::robot {

namespace {
Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& a)
{
    Eigen::Matrix3d m;
    m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
    return m;
}
} // namespace

WorldFrameDynamics::WorldFrameDynamics(std::vector<TreeJoint> joints, const Eigen::VectorXd& armature)
    : RigidBodyDynamics(armature.size())
    , joints_(std::move(joints))
    , armature_(armature)
{
    rotation_terms_.resize(joints_.size());
    for (std::size_t i = 1; i < joints_.size(); ++i) {
        const TreeJoint& joint = joints_[i];
        const Eigen::Matrix3d& P = joint.placement_rotation;
        const Eigen::Matrix3d P_aa = P * joint.axis * joint.axis.transpose();
        rotation_terms_[i] = {P_aa, P - P_aa, P * crossMatrix(joint.axis)};
    }
    state_.resize(joints_.size());
    const auto nv = armature.size();
    J_.setZero(6, nv);
    Ag_.setZero(6, nv);
}

// (In two fixed-size halves: a comma initialiser of two 3-vectors into the
// 6-row column draws GCC 12's array-bounds warning under AVX.)
void WorldFrameDynamics::setJacobianColumn(int col, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular)
{
    J_.col(col).head<3>() = linear;
    J_.col(col).tail<3>() = angular;
}

void WorldFrameDynamics::placeJoint(int i, const Eigen::VectorXd& q)
{
    const TreeJoint& joint = joints_[i];
    const State& parent = state_[joint.parent];
    State& state = state_[i];
    Eigen::Matrix3d R_local;
    Eigen::Vector3d p_local = joint.placement_translation;
    switch (joint.kind) {
    case TreeJoint::Kind::Revolute:
    case TreeJoint::Kind::RevoluteUnbounded: {
        const bool unbounded = joint.kind == TreeJoint::Kind::RevoluteUnbounded;
        const double c = unbounded ? q[joint.idx_q] : std::cos(q[joint.idx_q]);
        const double s = unbounded ? q[joint.idx_q + 1] : std::sin(q[joint.idx_q]);
        const RotationTerms& terms = rotation_terms_[i];
        R_local = terms.constant + c * terms.cosine + s * terms.sine;
        break;
    }
    case TreeJoint::Kind::Prismatic:
        R_local = joint.placement_rotation;
        p_local += joint.placement_rotation * (q[joint.idx_q] * joint.axis);
        break;
    case TreeJoint::Kind::FreeFlyer: {
        const Eigen::Quaterniond rotation(q[joint.idx_q + 6], q[joint.idx_q + 3], q[joint.idx_q + 4],
                                          q[joint.idx_q + 5]);
        R_local.noalias() = joint.placement_rotation * rotation.toRotationMatrix();
        p_local += joint.placement_rotation * q.segment<3>(joint.idx_q);
        break;
    }
    }
    state.R.noalias() = parent.R * R_local;
    state.p = parent.p + parent.R * p_local;
}

void WorldFrameDynamics::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::Vector3d& gravity)
{
    const int njoints = static_cast<int>(joints_.size());
    State& world = state_[0];
    world.f.setZero();
    world.n.setZero();
    world.m = 0.0;
    world.h.setZero();
    world.I.setZero();

    // Out from the root: placements, S_i, velocities, accelerations at
    // dnu = 0 and each body's Newton-Euler force.
    for (int i = 1; i < njoints; ++i) {
        placeJoint(i, q);
        const TreeJoint& joint = joints_[i];
        const State& parent = state_[joint.parent];
        State& s = state_[i];
        const int col = joint.idx_v;
        Eigen::Vector3d motion_lin = Eigen::Vector3d::Zero(), motion_ang = Eigen::Vector3d::Zero(); // s_i = S_i dq_i
        switch (joint.kind) {
        case TreeJoint::Kind::Revolute:
        case TreeJoint::Kind::RevoluteUnbounded: {
            const Eigen::Vector3d w = s.R * joint.axis;
            const Eigen::Vector3d u = s.p.cross(w);
            setJacobianColumn(col, u, w);
            motion_lin = v[col] * u;
            motion_ang = v[col] * w;
            break;
        }
        case TreeJoint::Kind::Prismatic: {
            const Eigen::Vector3d u = s.R * joint.axis;
            setJacobianColumn(col, u, Eigen::Vector3d::Zero());
            motion_lin = v[col] * u;
            break;
        }
        case TreeJoint::Kind::FreeFlyer:
            // Its velocity is its own twist: S_i = [R, p x R; 0, R].
            for (int k = 0; k < 3; ++k) {
                setJacobianColumn(col + k, s.R.col(k), Eigen::Vector3d::Zero());
                setJacobianColumn(col + 3 + k, s.p.cross(s.R.col(k)), s.R.col(k));
            }
            motion_ang.noalias() = s.R * v.segment<3>(col + 3);
            motion_lin.noalias() = s.R * v.segment<3>(col);
            motion_lin += s.p.cross(motion_ang);
            break;
        }
        s.v_lin = parent.v_lin + motion_lin;
        s.v_ang = parent.v_ang + motion_ang;
        s.a_lin = parent.a_lin + parent.v_ang.cross(motion_lin) + parent.v_lin.cross(motion_ang);
        s.a_ang = parent.a_ang + parent.v_ang.cross(motion_ang);

        // The body's force, by Newton and Euler at its centre of mass c:
        // f = m (a_c - g) with a_c the classical acceleration of c, and
        // n_c = I_c dw + w x I_c w, about the origin n = n_c + c x f.
        const Eigen::Vector3d c = s.R * joint.com + s.p;
        const Eigen::Matrix3d I_c = s.R * joint.inertia * s.R.transpose();
        const Eigen::Vector3d c_velocity = s.v_lin + s.v_ang.cross(c);
        const Eigen::Vector3d c_acceleration = s.a_lin + s.a_ang.cross(c) + s.v_ang.cross(c_velocity);
        s.f = joint.mass * (c_acceleration - gravity);
        s.n = I_c * s.a_ang + s.v_ang.cross(I_c * s.v_ang) + c.cross(s.f);
        // Its inertia about the origin, for the subtree sums: m, h = m c,
        // I_O = I_c + m [c]x'[c]x, applied to a motion (u, w) as
        // (m u - h x w, I_O w + h x u).
        s.m = joint.mass;
        s.h = joint.mass * c;
        s.I = I_c;
        s.I.diagonal().array() += joint.mass * c.squaredNorm();
        s.I.noalias() -= s.h * c.transpose();
    }

    // Back to the root: each joint's share of the subtree's force, the
    // subtree's inertia, its momentum per unit joint velocity, and the
    // joint's column of M below the diagonal (the subtree's dofs follow
    // the joint's own, contiguous).
    for (int i = njoints - 1; i > 0; --i) {
        const TreeJoint& joint = joints_[i];
        State& s = state_[i];
        for (int k = 0; k < joint.nv; ++k) {
            const int col = joint.idx_v + k;
            const auto S_lin = J_.col(col).head<3>();
            const auto S_ang = J_.col(col).tail<3>();
            bias_[col] = S_lin.dot(s.f) + S_ang.dot(s.n);
            Ag_.col(col).head<3>() = s.m * S_lin - s.h.cross(S_ang);
            Ag_.col(col).tail<3>() = s.I * S_ang + s.h.cross(S_lin);
        }
        for (int k = 0; k < joint.nv; ++k) {
            const int col = joint.idx_v + k;
            const auto S = J_.col(col);
            for (int row = col; row < joint.idx_v + joint.nv_subtree; ++row)
                M_(row, col) = Ag_.col(row).dot(S);
        }
        State& parent = state_[joint.parent];
        parent.f += s.f;
        parent.n += s.n;
        parent.m += s.m;
        parent.h += s.h;
        parent.I += s.I;
    }
    M_.diagonal() += armature_;
    M_.triangularView<Eigen::StrictlyUpper>() = M_.transpose();

    // The whole robot: its centre of mass, and G = -Ag_lin' g (the linear
    // rows are each dof's share of m dc).
    com_ = world.m > 0.0 ? Eigen::Vector3d(world.h / world.m) : Eigen::Vector3d::Zero();
    gravity_torques_.noalias() = Ag_.topRows<3>().transpose() * (-gravity);
}

void WorldFrameDynamics::computeCentroidal(const Eigen::VectorXd& v, const Eigen::Vector3d& gravity,
                                           Centroidal& out) const
{
    // Ag from the origin to the centre of mass; sum_i f_i = dh_O - Y g, so
    // the rate is the forces' sum plus the gravity wrench (m g, h x g),
    // about the origin, then about the CoM.
    const State& world = state_[0];
    out.Ag = Ag_;
    for (Eigen::Index col = 0; col < out.Ag.cols(); ++col)
        out.Ag.col(col).tail<3>() += out.Ag.col(col).head<3>().cross(com_);
    out.momentum.noalias() = out.Ag * v;
    const Eigen::Vector3d rate_lin = world.f + world.m * gravity;
    out.bias_rate.head<3>() = rate_lin;
    out.bias_rate.tail<3>() = world.n + world.h.cross(gravity) + rate_lin.cross(com_);
}

void WorldFrameDynamics::frameJacobian(int joint, const Eigen::Vector3d& point, Eigen::Ref<Eigen::MatrixXd> J) const
{
    // The columns of the joints on the way to the root, moved from the
    // origin to the point (u + w x p); the others are zero. (Fixed-size
    // blocks: J.setZero() on a strided block is a call per column.)
    for (Eigen::Index col = 0; col < J.cols(); ++col)
        J.block<6, 1>(0, col).setZero();
    for (int k = joint; k > 0; k = joints_[k].parent) {
        for (int col = joints_[k].idx_v; col < joints_[k].idx_v + joints_[k].nv; ++col)
            columnAt(J_.col(col), point, J, col);
    }
}

Eigen::Matrix<double, 6, 1> WorldFrameDynamics::frameVelocity(int joint, const Eigen::Vector3d& point) const
{
    const State& s = state_[joint];
    return velocityAt(s.v_lin, s.v_ang, point);
}

Eigen::Matrix<double, 6, 1> WorldFrameDynamics::frameBiasAcceleration(int joint, const Eigen::Vector3d& point) const
{
    const State& s = state_[joint];
    return classicalAccelerationAt(s.v_lin, s.v_ang, s.a_lin, s.a_ang, point);
}

} // namespace orca::robot
