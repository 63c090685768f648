// The only translation unit that includes Pinocchio's headers.
#include <orca/robot/PackagePaths.h>

#include <orca/common/Error.h>
#include <orca/robot/RobotModel.h>

#include "robot/UrdfTree.h"

#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <Eigen/Geometry>

#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

namespace orca::robot {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// URDF parsers write "no limit" as the largest double.
Eigen::VectorXd infiniteWhereUnset(Eigen::VectorXd v)
{
    for (Eigen::Index i = 0; i < v.size(); ++i)
        if (std::abs(v[i]) >= std::numeric_limits<double>::max() / 2)
            v[i] = v[i] > 0 ? kInf : -kInf;
    return v;
}

std::string sizeMismatch(const char* what, Eigen::Index got, Eigen::Index expected)
{
    return std::string(what) + " has size " + std::to_string(got) + ", expected " + std::to_string(expected);
}
} // namespace

struct RobotModel::Impl {
    pinocchio::Model model;
    // Built in place from the model: copying a fresh Data reads members Eigen
    // leaves uninitialised (an LLT's status), which sanitizers rightly flag.
    std::optional<pinocchio::Data> data;
    BaseType base = BaseType::Fixed;
    std::string urdf_url;
    std::string base_frame;
    std::size_t root_link_frame = 0;
    pinocchio::SE3 root_H_base = pinocchio::SE3::Identity();
    std::vector<std::string> joint_names;
    std::vector<std::string> frame_names;
    /// Per degree of freedom: where it sits in Pinocchio's q, and whether it
    /// is an unbounded revolute joint (stored as cos, sin).
    std::vector<int> q_index;
    std::vector<bool> unbounded;
    int ndof = 0;
    int nfb = 0;

    Eigen::VectorXd q, v;
    Eigen::VectorXd joint_pos, joint_vel;
    Eigen::VectorXd pos_min, pos_max, vel_max, torque_max;
    Eigen::VectorXd bias, gravity_torques;
    Eigen::MatrixXd com_jacobian;
    pinocchio::Data::Matrix6x J;
    bool dirty = true;
    bool valid = true;
    std::string state_error; ///< why the last state was refused

    double total_mass = 0.0;
    /// Per joint: its body's mass, centre of mass and rotational inertia
    /// about it, in the joint's frame (model.inertias, unpacked once).
    struct BodyInertia {
        double mass;
        Eigen::Vector3d com;
        Eigen::Matrix3d rotational;
    };
    std::vector<BodyInertia> bodies;

    // The centre of mass and the centroidal momentum, from what compute()
    // has anyway (computeMomentum); the centroidal momentum matrix is
    // copied out of Pinocchio's data only when a task asks for it.
    Eigen::Vector3d com, com_velocity, com_bias_acceleration;
    math::Vector6d momentum, momentum_bias_rate;
    pinocchio::Force wrench_about_origin; ///< sum of the bodies' of_i (computeBiasForces)
    Eigen::MatrixXd Ag;
    bool centroidal_dirty = true;

    void compute()
    {
        // What every controller reads, in two passes: the CRBA in the world
        // convention gives the joint placements, the world-frame joint
        // Jacobians (data.J), M and the centroidal momentum matrix data.Ag;
        // computeBiasForces gives the bias forces and the joint velocities
        // and accelerations at dnu = 0 from what the CRBA left.
        // (computeAllTerms would add the energies, dJ and dAg, unused here.)
        pinocchio::crba(model, *data, q, pinocchio::Convention::WORLD);
        computeBiasForces();
        // The CRBA fills M's upper triangle; M is read in place, whole.
        auto& M = data->M;
        M.triangularView<Eigen::StrictlyLower>() = M.transpose().triangularView<Eigen::StrictlyLower>();
        // The linear rows of data.Ag are each joint's contribution to the
        // linear momentum: the CoM Jacobian once divided by the mass, and
        // (with gravity g) the gravity torques -Ag_lin' g.
        const auto Ag_linear = data->Ag.topRows<3>();
        gravity_torques.noalias() = -Ag_linear.transpose() * model.gravity.linear();
        com_jacobian = Ag_linear / total_mass;
        computeMomentum();
        dirty = false;
        centroidal_dirty = true;
    }

    /// The recursive Newton-Euler algorithm at dnu = 0, on the placements
    /// and the world-frame joint columns J_i of data.J the CRBA computed,
    /// so that no joint is evaluated twice. Every joint load() accepts
    /// (revolute, continuous, prismatic, the free flyer) has a motion
    /// subspace constant in its own frame and no bias acceleration of its
    /// own, so in the world frame, with J_i dq_i joint i's motion,
    ///     ov_i = ov_parent + J_i dq_i,  oa_i = oa_parent + ov_parent x J_i dq_i
    /// (d/dt J_i = ov_i x J_i). In body i's frame, where the frames'
    /// functions read them, v_i = oMi^-1 ov_i and a_i = oMi^-1 oa_i (a
    /// spatial acceleration, without gravity); the body's force is
    ///     f_i = I_i (a_i - g_i) + v_i x* I_i v_i  (g_i: gravity in its frame),
    /// and going back to the root, of_parent += of_i (of_i = oMi f_i) and
    /// (C + G)_i = J_i' of_i.
    void computeBiasForces()
    {
        auto& d = *data;
        const auto joint_motion = [&](pinocchio::JointIndex i) -> pinocchio::Motion {
            const int first = model.idx_vs[i];
            if (model.nvs[i] == 1)
                return pinocchio::Motion(d.J.col(first) * v[first]);
            return pinocchio::Motion(d.J.middleCols<6>(first) * v.segment<6>(first));
        };
        d.ov[0].setZero();
        d.oa[0].setZero();
        wrench_about_origin.setZero();
        d.v[0].setZero();
        d.a[0].setZero();
        const auto njoints = static_cast<pinocchio::JointIndex>(model.njoints);
        // Written out on 3-vectors (Pinocchio's spatial operators are calls
        // here): with (w, u) a motion's angular and linear parts,
        // (w1, u1) x (w2, u2) = (w1 x w2, w1 x u2 + u1 x w2), the dual
        // (w, u) x* (n, f) = (w x n + u x f, w x f), and a body of mass m,
        // centre of mass c and rotational inertia I_c applies to (w, u) the
        // force f = m (u - c x w), n = I_c w + c x f about its origin.
        const Eigen::Vector3d& gravity = model.gravity.linear();
        for (pinocchio::JointIndex i = 1; i < njoints; ++i) {
            const pinocchio::JointIndex parent = model.parents[i];
            const pinocchio::Motion motion = joint_motion(i);
            const auto& ov_parent = d.ov[parent];
            d.ov[i] = ov_parent + motion;
            d.oa[i].angular() = d.oa[parent].angular() + ov_parent.angular().cross(motion.angular());
            d.oa[i].linear() = d.oa[parent].linear() + ov_parent.angular().cross(motion.linear()) +
                               ov_parent.linear().cross(motion.angular());
            // Into the body's frame: x = R' (x_O - p x w_O) for the linear parts.
            const Eigen::Matrix3d& R = d.oMi[i].rotation();
            const Eigen::Vector3d& p = d.oMi[i].translation();
            const Eigen::Vector3d w = R.transpose() * d.ov[i].angular();
            const Eigen::Vector3d u = R.transpose() * (d.ov[i].linear() - p.cross(d.ov[i].angular()));
            const Eigen::Vector3d dw = R.transpose() * d.oa[i].angular();
            const Eigen::Vector3d du = R.transpose() * (d.oa[i].linear() - p.cross(d.oa[i].angular()));
            d.v[i].angular() = w;
            d.v[i].linear() = u;
            d.a[i].angular() = dw;
            d.a[i].linear() = du;
            // f_i = I_i (a_i - g_i) + v_i x* I_i v_i
            const BodyInertia& body = bodies[i];
            const Eigen::Vector3d h_linear = body.mass * (u - body.com.cross(w));
            const Eigen::Vector3d h_angular = body.rotational * w + body.com.cross(h_linear);
            const Eigen::Vector3d du_gravity = du - R.transpose() * gravity;
            Eigen::Vector3d f = body.mass * (du_gravity - body.com.cross(dw));
            Eigen::Vector3d n = body.rotational * dw + body.com.cross(f);
            f += w.cross(h_linear);
            n += w.cross(h_angular) + u.cross(h_linear);
            // Back to the world frame: f_O = R f, n_O = R n + p x f_O.
            d.of[i].linear() = R * f;
            d.of[i].angular() = R * n + p.cross(d.of[i].linear());
        }
        for (pinocchio::JointIndex i = njoints - 1; i > 0; --i) {
            const int first = model.idx_vs[i];
            if (model.nvs[i] == 1)
                bias[first] = d.J.col(first).dot(d.of[i].toVector());
            else
                bias.segment<6>(first).noalias() = d.J.middleCols<6>(first).transpose() * d.of[i].toVector();
            const pinocchio::JointIndex parent = model.parents[i];
            if (parent > 0)
                d.of[parent] += d.of[i];
            else
                wrench_about_origin += d.of[i];
        }
    }

    /// The centroidal momentum and its rate at dnu = 0, and the CoM's
    /// position, velocity and bias acceleration, without another pass:
    /// the CRBA leaves the CoM c (data.com[0]), the centroidal momentum
    /// matrix Ag (data.Ag, about c) and the whole robot's inertia in the
    /// world frame (data.oYcrb[0]); h = Ag nu. The bodies' forces
    /// computeBiasForces summed about the world origin are the momentum's
    /// rate less the gravity wrench, sum_i of_i = dh_O - I_0 g, and a
    /// wrench (f, n_O) about c is (f, n_O + f x c). Then m dc = h_linear and
    /// m ddc = dh_linear.
    void computeMomentum()
    {
        const auto& d = *data;
        com = d.com[0];
        momentum.noalias() = d.Ag * v;
        pinocchio::Force rate = wrench_about_origin + d.oYcrb[0] * model.gravity;
        rate.angular() += rate.linear().cross(com);
        momentum_bias_rate = rate.toVector();
        com_velocity = momentum.head<3>() / total_mass;
        com_bias_acceleration = momentum_bias_rate.head<3>() / total_mass;
    }
};

RobotModel::RobotModel(std::string name)
    : name_(std::move(name))
{
}

RobotModel::~RobotModel() = default;

void RobotModel::loadModelFromFile(const std::string& urdf_url, BaseType base)
{
    const std::string path = resolvePackageUri(urdf_url);
    std::ifstream file(path);
    if (!file)
        throw Error("RobotModel '" + name_ + "': cannot open URDF '" + urdf_url + "'" +
                    (path != urdf_url ? " (resolved to '" + path + "')" : "") + ": expected a readable file");
    std::stringstream content;
    content << file.rdbuf();
    load(content.str(), urdf_url, base);
}

void RobotModel::loadModelFromString(const std::string& urdf_xml, BaseType base)
{
    load(urdf_xml, "", base);
}

void RobotModel::load(const std::string& urdf_xml, const std::string& url, BaseType base)
{
    // Tasks, constraints and controllers size themselves on the model once:
    // a new description needs a new RobotModel.
    if (impl_)
        throw Error("RobotModel '" + name_ + "' already holds '" + impl_->urdf_url +
                    "'; create a new RobotModel for another description");
    auto impl = std::make_unique<Impl>();
    const std::string source = url.empty() ? "the URDF string" : "'" + url + "'";
    try {
        checkUrdfTree(urdf_xml);
        if (base == BaseType::Floating)
            pinocchio::urdf::buildModelFromXML(urdf_xml, pinocchio::JointModelFreeFlyer(), impl->model);
        else
            pinocchio::urdf::buildModelFromXML(urdf_xml, impl->model);
    } catch (const std::exception& e) {
        throw Error("RobotModel '" + name_ + "': " + source + " is not a valid URDF: " + e.what());
    }
    auto& model = impl->model;
    impl->base = base;
    impl->urdf_url = url;
    impl->nfb = base == BaseType::Floating ? 6 : 0;
    if (name_.empty())
        name_ = model.name;

    const int first_joint = base == BaseType::Floating ? 2 : 1;
    for (int j = first_joint; j < model.njoints; ++j) {
        const auto& joint = model.joints[j];
        if (joint.nv() != 1)
            throw Error("RobotModel '" + name_ + "': joint '" + model.names[j] + "' has " +
                        std::to_string(joint.nv()) + " degrees of freedom; expected 1-dof joints "
                        "(revolute, continuous, prismatic)");
        impl->joint_names.push_back(model.names[j]);
        impl->q_index.push_back(joint.idx_q());
        impl->unbounded.push_back(joint.nq() == 2);
    }
    impl->ndof = static_cast<int>(impl->joint_names.size());
    for (const auto& frame : model.frames)
        impl->frame_names.push_back(frame.name);

    const int ndof = impl->ndof;
    impl->pos_min.resize(ndof);
    impl->pos_max.resize(ndof);
    for (int i = 0; i < ndof; ++i) {
        const bool limited = !impl->unbounded[i];
        impl->pos_min[i] = limited ? model.lowerPositionLimit[impl->q_index[i]] : -kInf;
        impl->pos_max[i] = limited ? model.upperPositionLimit[impl->q_index[i]] : kInf;
    }
    impl->pos_min = infiniteWhereUnset(impl->pos_min);
    impl->pos_max = infiniteWhereUnset(impl->pos_max);
    impl->vel_max = infiniteWhereUnset(model.velocityLimit.tail(ndof));
    impl->torque_max = infiniteWhereUnset(model.effortLimit.tail(ndof));

    impl->data.emplace(model);
    impl->q = pinocchio::neutral(model);
    impl->v.setZero(model.nv);
    impl->bias.setZero(model.nv);
    impl->bodies.clear();
    for (const auto& inertia : model.inertias)
        impl->bodies.push_back({inertia.mass(), inertia.lever(), inertia.inertia().matrix()});
    for (pinocchio::JointIndex i = 1; i < static_cast<pinocchio::JointIndex>(model.njoints); ++i)
        impl->total_mass += model.inertias[i].mass();
    impl->joint_pos.setZero(ndof);
    for (int i = 0; i < ndof; ++i)
        if (!impl->unbounded[i])
            impl->joint_pos[i] = impl->q[impl->q_index[i]];
    impl->joint_vel.setZero(ndof);
    impl->J.setZero(6, model.nv);
    // The root link's frame: the first body frame (attached to the free
    // flyer on a floating base, to the universe on a fixed one).
    for (std::size_t f = 0; f < model.frames.size(); ++f) {
        if (model.frames[f].type == pinocchio::BODY) {
            impl->base_frame = model.frames[f].name;
            impl->root_link_frame = f;
            break;
        }
    }
    impl_ = std::move(impl);
}

bool RobotModel::isInitialized() const
{
    return impl_ != nullptr;
}

const RobotModel::Impl& RobotModel::loaded(const char* what) const
{
    if (!impl_)
        throw Error("RobotModel '" + name_ + "': " + what + " needs a loaded model; call loadModelFromFile first");
    return *impl_;
}

const RobotModel::Impl& RobotModel::computed() const
{
    auto& impl = const_cast<Impl&>(loaded("a state query"));
    if (impl.dirty)
        impl.compute();
    return impl;
}

BaseType RobotModel::getBaseType() const { return loaded("getBaseType").base; }
const std::string& RobotModel::getUrdfUrl() const { return loaded("getUrdfUrl").urdf_url; }
const std::string& RobotModel::getBaseFrame() const { return loaded("getBaseFrame").base_frame; }

void RobotModel::setBaseFrame(const std::string& frame)
{
    auto& impl = const_cast<Impl&>(loaded("setBaseFrame"));
    const int id = getFrameIndex(frame);
    const auto& f = impl.model.frames[id];
    if (impl.base == BaseType::Floating) {
        if (f.parentJoint != 1)
            throw Error("RobotModel '" + name_ + "': base frame '" + frame +
                        "' must be rigidly attached to the root link '" + impl.model.frames[impl.root_link_frame].name + "'");
        impl.root_H_base = f.placement;
    }
    impl.base_frame = frame;
}

void RobotModel::setGravity(const Eigen::Vector3d& gravity)
{
    auto& impl = const_cast<Impl&>(loaded("setGravity"));
    if (!gravity.allFinite())
        throw Error("RobotModel '" + name_ + "': gravity must be finite");
    impl.model.gravity.linear(gravity);
    impl.dirty = true;
}

Eigen::Vector3d RobotModel::getGravity() const
{
    return loaded("getGravity").model.gravity.linear();
}

void RobotModel::setRobotState(const Eigen::VectorXd& joint_pos, const Eigen::VectorXd& joint_vel)
{
    auto& impl = const_cast<Impl&>(loaded("setRobotState"));
    if (impl.base == BaseType::Floating) {
        refuseState(impl, "it has a floating base: the state needs the base pose and velocity too "
                          "(setRobotState(world_H_base, joint_pos, base_vel, joint_vel, gravity))");
        return;
    }
    setRobotState(Eigen::Matrix4d::Identity(), joint_pos, math::Vector6d::Zero(), joint_vel, getGravity());
}

void RobotModel::refuseState(Impl& impl, const std::string& why) const
{
    impl.valid = false;
    impl.state_error = "RobotModel '" + name_ + "': state refused, " + why;
}

void RobotModel::setRobotState(const Eigen::Matrix4d& world_H_base, const Eigen::VectorXd& joint_pos,
                               const math::Vector6d& base_vel, const Eigen::VectorXd& joint_vel,
                               const Eigen::Vector3d& gravity)
{
    // A state is input of the control loop: a bad one is refused (the model
    // keeps the last valid state, the controller reports InvalidInput), never thrown.
    auto& impl = const_cast<Impl&>(loaded("setRobotState"));
    if (joint_pos.size() != impl.ndof)
        return refuseState(impl, sizeMismatch("the joint position vector", joint_pos.size(), impl.ndof));
    if (joint_vel.size() != impl.ndof)
        return refuseState(impl, sizeMismatch("the joint velocity vector", joint_vel.size(), impl.ndof));
    if (!joint_pos.allFinite() || !joint_vel.allFinite())
        return refuseState(impl, "a joint position or velocity is not finite (NaN or infinity)");
    if (!world_H_base.allFinite() || !base_vel.allFinite() || !gravity.allFinite())
        return refuseState(impl, "the base pose, the base velocity or the gravity is not finite (NaN or infinity)");
    const Eigen::Matrix3d R = world_H_base.topLeftCorner<3, 3>();
    if (!((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0.0))
        return refuseState(impl, "the base pose's rotation is not a rotation (R'R = I and det R = 1 within 1e-6)");
    if (!world_H_base.bottomRows<1>().isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-12))
        return refuseState(impl, "the base pose's last row is not [0 0 0 1]");
    impl.valid = true;
    impl.state_error.clear();

    for (int i = 0; i < impl.ndof; ++i) {
        const int iq = impl.q_index[i];
        if (impl.unbounded[i]) {
            impl.q[iq] = std::cos(joint_pos[i]);
            impl.q[iq + 1] = std::sin(joint_pos[i]);
        } else {
            impl.q[iq] = joint_pos[i];
        }
    }
    impl.v.tail(impl.ndof) = joint_vel;
    if (impl.base == BaseType::Floating) {
        const pinocchio::SE3 world_H_base_frame(R, world_H_base.topRightCorner<3, 1>());
        const pinocchio::SE3 world_H_root = world_H_base_frame * impl.root_H_base.inverse();
        const Eigen::Quaterniond quaternion(world_H_root.rotation());
        impl.q.head<3>() = world_H_root.translation();
        impl.q.segment<4>(3) = quaternion.normalized().coeffs();
        // The free flyer's velocity is the root's twist in the root frame.
        const Eigen::Vector3d omega = base_vel.tail<3>();
        const Eigen::Vector3d root_linear =
            base_vel.head<3>() + omega.cross(world_H_root.translation() - world_H_base_frame.translation());
        impl.v.head<3>() = world_H_root.rotation().transpose() * root_linear;
        impl.v.segment<3>(3) = world_H_root.rotation().transpose() * omega;
        impl.model.gravity.linear(gravity);
    }
    impl.joint_pos = joint_pos;
    impl.joint_vel = joint_vel;
    impl.dirty = true;
}

bool RobotModel::isStateValid() const { return loaded("isStateValid").valid; }
const std::string& RobotModel::getStateError() const { return loaded("getStateError").state_error; }
int RobotModel::getNrOfDegreesOfFreedom() const { return loaded("getNrOfDegreesOfFreedom").ndof; }
int RobotModel::getGeneralisedVelocitySize() const { return loaded("getGeneralisedVelocitySize").model.nv; }
const std::vector<std::string>& RobotModel::getJointNames() const { return loaded("getJointNames").joint_names; }
const Eigen::VectorXd& RobotModel::getJointPos() const { return loaded("getJointPos").joint_pos; }
const Eigen::VectorXd& RobotModel::getJointVel() const { return loaded("getJointVel").joint_vel; }
const Eigen::VectorXd& RobotModel::getGeneralisedVelocity() const { return loaded("getGeneralisedVelocity").v; }
const Eigen::VectorXd& RobotModel::getJointPosMin() const { return loaded("getJointPosMin").pos_min; }
const Eigen::VectorXd& RobotModel::getJointPosMax() const { return loaded("getJointPosMax").pos_max; }
const Eigen::VectorXd& RobotModel::getJointVelMax() const { return loaded("getJointVelMax").vel_max; }
const Eigen::VectorXd& RobotModel::getJointTorqueMax() const { return loaded("getJointTorqueMax").torque_max; }

const Eigen::MatrixXd& RobotModel::getMassMatrix() const { return computed().data->M; }
const Eigen::VectorXd& RobotModel::getGeneralizedBiasForces() const { return computed().bias; }
const Eigen::VectorXd& RobotModel::getGeneralizedGravityTorques() const { return computed().gravity_torques; }
double RobotModel::getTotalMass() const { return loaded("getTotalMass").total_mass; }
Eigen::Vector3d RobotModel::getCenterOfMassPosition() const { return computed().com; }
Eigen::Vector3d RobotModel::getCenterOfMassVelocity() const { return computed().com_velocity; }
const Eigen::MatrixXd& RobotModel::getCenterOfMassJacobian() const { return computed().com_jacobian; }
Eigen::Vector3d RobotModel::getCenterOfMassBiasAcc() const { return computed().com_bias_acceleration; }

const Eigen::MatrixXd& RobotModel::getCentroidalMomentumMatrix() const
{
    auto& impl = const_cast<Impl&>(computed());
    if (impl.centroidal_dirty) {
        impl.Ag = impl.data->Ag;
        impl.centroidal_dirty = false;
    }
    return impl.Ag;
}

const math::Vector6d& RobotModel::getCentroidalMomentum() const { return computed().momentum; }
const math::Vector6d& RobotModel::getCentroidalMomentumBiasRate() const { return computed().momentum_bias_rate; }

bool RobotModel::hasFrame(const std::string& frame) const
{
    return loaded("hasFrame").model.existFrame(frame);
}

const std::vector<std::string>& RobotModel::getFrameNames() const { return loaded("getFrameNames").frame_names; }

int RobotModel::getFrameIndex(const std::string& frame) const
{
    const auto& impl = loaded("getFrameIndex");
    if (!impl.model.existFrame(frame)) {
        std::string links;
        for (const auto& f : impl.model.frames)
            if (f.type == pinocchio::BODY)
                links += (links.empty() ? "" : ", ") + f.name;
        throw Error("RobotModel '" + name_ + "': unknown frame '" + frame + "'; expected a frame of the model, "
                    "e.g. a link: " + links);
    }
    return static_cast<int>(impl.model.getFrameId(frame));
}

Eigen::Matrix4d RobotModel::getTransform(int frame_index) const
{
    // The placement of that frame only (Talos has some 120 frames, a task or
    // a contact reads a few); the frame Jacobians and velocities read the
    // joint placements directly.
    const auto& impl = computed();
    return (impl.data->oMi[impl.model.frames[frame_index].parentJoint] * impl.model.frames[frame_index].placement)
        .toHomogeneousMatrix();
}

void RobotModel::getFrameFreeFloatingJacobian(int frame_index, Eigen::Ref<Eigen::MatrixXd> J) const
{
    auto& impl = const_cast<Impl&>(computed());
    impl.J.setZero();
    pinocchio::getFrameJacobian(impl.model, *impl.data, frame_index, pinocchio::LOCAL_WORLD_ALIGNED, impl.J);
    J = impl.J;
}

math::Vector6d RobotModel::getFrameBiasAcc(int frame_index) const
{
    const auto& impl = computed();
    // The accelerations in data are those at dnu = 0 (compute()): this is
    // dJ nu (classical, not spatial).
    return pinocchio::getFrameClassicalAcceleration(impl.model, *impl.data, frame_index,
                                                    pinocchio::LOCAL_WORLD_ALIGNED)
        .toVector();
}

math::Vector6d RobotModel::getFrameVelocity(int frame_index) const
{
    const auto& impl = computed();
    return pinocchio::getFrameVelocity(impl.model, *impl.data, frame_index, pinocchio::LOCAL_WORLD_ALIGNED)
        .toVector();
}

Eigen::Matrix4d RobotModel::getTransform(const std::string& frame) const { return getTransform(getFrameIndex(frame)); }

Eigen::MatrixXd RobotModel::getFrameFreeFloatingJacobian(const std::string& frame) const
{
    Eigen::MatrixXd J(6, getGeneralisedVelocitySize());
    getFrameFreeFloatingJacobian(getFrameIndex(frame), J);
    return J;
}

math::Vector6d RobotModel::getFrameBiasAcc(const std::string& frame) const
{
    return getFrameBiasAcc(getFrameIndex(frame));
}

math::Vector6d RobotModel::getFrameVelocity(const std::string& frame) const
{
    return getFrameVelocity(getFrameIndex(frame));
}

} // namespace orca::robot
