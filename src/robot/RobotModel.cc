// The only translation unit that includes Pinocchio's headers.
#include <orca/robot/PackagePaths.h>

#include <orca/common/Error.h>
#include <orca/robot/RobotModel.h>

#include "robot/UrdfTree.h"
#include "robot/WorldFrameDynamics.h"

#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <Eigen/Geometry>

#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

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

/// A 1-dof joint of Pinocchio's URDF parser that WorldFrameDynamics computes:
/// its motion and its axis, read from the joint's type (no joint data is
/// made: the visitors that would make it cost a dozen seconds of compilation).
struct OneDofJoint {
    TreeJoint::Kind kind;
    Eigen::Vector3d axis;
};

std::optional<OneDofJoint> oneDofJoint(const pinocchio::JointModel& joint)
{
    using Kind = TreeJoint::Kind;
    const std::string kind = joint.shortname();
    const auto& variant = joint.toVariant();
    if (kind == "JointModelRevoluteUnaligned")
        return OneDofJoint{Kind::Revolute, boost::get<pinocchio::JointModelRevoluteUnaligned>(variant).axis};
    if (kind == "JointModelRevoluteUnboundedUnaligned")
        return OneDofJoint{Kind::RevoluteUnbounded,
                           boost::get<pinocchio::JointModelRevoluteUnboundedUnaligned>(variant).axis};
    if (kind == "JointModelPrismaticUnaligned")
        return OneDofJoint{Kind::Prismatic, boost::get<pinocchio::JointModelPrismaticUnaligned>(variant).axis};
    // The aligned kinds name their axis last: JointModelRX, JointModelRUBY, JointModelPZ.
    static const std::map<std::string, Kind> aligned = {
        {"JointModelRX", Kind::Revolute},           {"JointModelRY", Kind::Revolute},
        {"JointModelRZ", Kind::Revolute},           {"JointModelRUBX", Kind::RevoluteUnbounded},
        {"JointModelRUBY", Kind::RevoluteUnbounded}, {"JointModelRUBZ", Kind::RevoluteUnbounded},
        {"JointModelPX", Kind::Prismatic},          {"JointModelPY", Kind::Prismatic},
        {"JointModelPZ", Kind::Prismatic}};
    const auto found = aligned.find(kind);
    if (found == aligned.end())
        return std::nullopt;
    return OneDofJoint{found->second, Eigen::Vector3d::Unit(kind.back() - 'X')};
}

std::string sizeMismatch(const char* what, Eigen::Index got, Eigen::Index expected)
{
    return std::string(what) + " has size " + std::to_string(got) + ", expected " + std::to_string(expected);
}
} // namespace

struct RobotModel::Impl {
    pinocchio::Model model;
    BaseType base = BaseType::Fixed;
    std::string urdf_url;
    std::string base_frame;
    std::size_t root_link_frame = 0;
    pinocchio::SE3 root_H_base = pinocchio::SE3::Identity();
    std::vector<std::string> joint_names;
    std::vector<std::string> frame_names;
    std::vector<std::string> load_warnings;
    /// Per degree of freedom: where it sits in Pinocchio's q, and whether it
    /// is an unbounded revolute joint (stored as cos, sin).
    std::vector<int> q_index;
    std::vector<bool> unbounded;
    int ndof = 0;
    int nfb = 0;

    Eigen::VectorXd q, v;
    Eigen::VectorXd joint_pos, joint_vel;
    Eigen::VectorXd pos_min, pos_max, vel_max, torque_max;
    bool valid = true;
    std::string state_error; ///< why the last state was refused

    double total_mass = 0.0;
    /// The placements, Jacobians, M, bias forces and centre of mass of the
    /// current state (computeState), on the tree unpacked from the model.
    WorldFrameDynamics dynamics;
    /// The centroidal momentum (Ag, h, its rate) and the CoM's Jacobian,
    /// velocity and bias acceleration: a cache, made on the first read of a
    /// state (a controller without a CoM or momentum task never pays for it).
    struct Centroidal {
        WorldFrameDynamics::Centroidal momentum;
        Eigen::MatrixXd com_jacobian;
        Eigen::Vector3d com_velocity, com_bias_acceleration;
        bool current = false;
    };
    mutable Centroidal centroidal_cache;

    /// A zero torque or velocity limit, or equal position limits, is how many
    /// descriptions leave a limit unset; taken literally it would command no
    /// torque at all. Each is read as absent and said once.
    void readUnsetLimitsAsAbsent()
    {
        const auto warn = [&](int i, const std::string& what, const std::string& reading) {
            load_warnings.push_back("joint '" + joint_names[i] + "': " + what + " in the description, read as " +
                                    reading + " (a limit given in the configuration replaces it)");
        };
        for (int i = 0; i < ndof; ++i) {
            if (std::isfinite(pos_min[i]) && pos_min[i] == pos_max[i]) {
                warn(i, "lower = upper = " + std::to_string(pos_min[i]), "no position limit");
                pos_min[i] = -kInf;
                pos_max[i] = kInf;
            }
            if (vel_max[i] == 0.0) {
                warn(i, "velocity=\"0\"", "no velocity limit");
                vel_max[i] = kInf;
            }
            if (torque_max[i] == 0.0) {
                warn(i, "effort=\"0\"", "no torque limit");
                torque_max[i] = kInf;
            }
        }
    }

    /// Every per-state quantity the cycle reads, at the state (q, v) and the
    /// gravity just set: the one place they are computed.
    void computeState()
    {
        dynamics.compute(q, v, model.gravity.linear());
        centroidal_cache.current = false;
    }

    const Centroidal& centroidal() const
    {
        auto& c = centroidal_cache;
        if (c.current)
            return c;
        dynamics.computeCentroidal(v, model.gravity.linear(), c.momentum);
        // The linear rows of Ag are each dof's share of m dc.
        c.com_jacobian = c.momentum.Ag.topRows<3>() / total_mass;
        c.com_velocity = c.momentum.momentum.head<3>() / total_mass;
        c.com_bias_acceleration = c.momentum.bias_rate.head<3>() / total_mass;
        c.current = true;
        return c;
    }

    /// Where frame f is, in the world, from its joint's placement.
    Eigen::Vector3d framePosition(int frame_index) const
    {
        const auto& frame = model.frames[frame_index];
        return dynamics.jointRotation(frame.parentJoint) * frame.placement.translation() +
               dynamics.jointTranslation(frame.parentJoint);
    }
};

namespace {
/// The model's joints as WorldFrameDynamics reads them: the kind and axis
/// of each, its place in the tree, and the body it moves (load has checked
/// that each is a free flyer or a joint oneDofJoint knows).
std::vector<TreeJoint> treeJoints(const pinocchio::Model& model)
{
    std::vector<TreeJoint> joints(model.njoints);
    for (pinocchio::JointIndex i = 1; i < static_cast<pinocchio::JointIndex>(model.njoints); ++i) {
        const auto& joint_model = model.joints[i];
        TreeJoint& joint = joints[i];
        joint.parent = static_cast<int>(model.parents[i]);
        joint.idx_q = joint_model.idx_q();
        joint.idx_v = joint_model.idx_v();
        joint.nv = joint_model.nv();
        joint.nv_subtree = joint.nv;
        joint.placement_rotation = model.jointPlacements[i].rotation();
        joint.placement_translation = model.jointPlacements[i].translation();
        joint.mass = model.inertias[i].mass();
        joint.com = model.inertias[i].lever();
        joint.inertia = model.inertias[i].inertia().matrix();
        if (joint_model.shortname() == "JointModelFreeFlyer") {
            joint.kind = TreeJoint::Kind::FreeFlyer;
            continue;
        }
        const OneDofJoint one_dof = *oneDofJoint(joint_model);
        joint.kind = one_dof.kind;
        joint.axis = one_dof.axis;
    }
    for (int i = model.njoints - 1; i > 0; --i)
        joints[joints[i].parent].nv_subtree += joints[i].nv_subtree;
    return joints;
}
} // namespace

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
        if (!oneDofJoint(joint))
            throw Error("RobotModel '" + name_ + "': joint '" + model.names[j] + "' is a " + joint.shortname() +
                        "; expected a revolute, continuous or prismatic joint");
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
    impl->readUnsetLimitsAsAbsent();

    impl->q = pinocchio::neutral(model);
    impl->v.setZero(model.nv);
    impl->dynamics = WorldFrameDynamics(treeJoints(model), model.armature);
    for (pinocchio::JointIndex i = 1; i < static_cast<pinocchio::JointIndex>(model.njoints); ++i)
        impl->total_mass += model.inertias[i].mass();
    impl->joint_pos.setZero(ndof);
    for (int i = 0; i < ndof; ++i)
        if (!impl->unbounded[i])
            impl->joint_pos[i] = impl->q[impl->q_index[i]];
    impl->joint_vel.setZero(ndof);
    impl->computeState();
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

RobotModel::Impl& RobotModel::loaded(const char* what)
{
    std::as_const(*this).loaded(what); // throws without a model
    return *impl_;
}

const RobotModel::Impl& RobotModel::computed() const
{
    return loaded("a state query");
}

BaseType RobotModel::getBaseType() const { return loaded("getBaseType").base; }
const std::string& RobotModel::getUrdfUrl() const { return loaded("getUrdfUrl").urdf_url; }
const std::string& RobotModel::getBaseFrame() const { return loaded("getBaseFrame").base_frame; }

void RobotModel::setBaseFrame(const std::string& frame)
{
    auto& impl = loaded("setBaseFrame");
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
    auto& impl = loaded("setGravity");
    if (!gravity.allFinite())
        throw Error("RobotModel '" + name_ + "': gravity must be finite");
    impl.model.gravity.linear(gravity);
    impl.computeState();
}

Eigen::Vector3d RobotModel::getGravity() const
{
    return loaded("getGravity").model.gravity.linear();
}

void RobotModel::setRobotState(const Eigen::VectorXd& joint_pos, const Eigen::VectorXd& joint_vel)
{
    auto& impl = loaded("setRobotState");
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
    auto& impl = loaded("setRobotState");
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
    impl.computeState();
}

bool RobotModel::isStateValid() const { return loaded("isStateValid").valid; }
const std::string& RobotModel::getStateError() const { return loaded("getStateError").state_error; }
int RobotModel::getNrOfDegreesOfFreedom() const { return loaded("getNrOfDegreesOfFreedom").ndof; }
int RobotModel::getGeneralizedVelocitySize() const { return loaded("getGeneralizedVelocitySize").model.nv; }
const std::vector<std::string>& RobotModel::getJointNames() const { return loaded("getJointNames").joint_names; }
const Eigen::VectorXd& RobotModel::getJointPos() const { return loaded("getJointPos").joint_pos; }
const Eigen::VectorXd& RobotModel::getJointVel() const { return loaded("getJointVel").joint_vel; }
const Eigen::VectorXd& RobotModel::getGeneralizedVelocity() const { return loaded("getGeneralizedVelocity").v; }
const Eigen::VectorXd& RobotModel::getJointPosMin() const { return loaded("getJointPosMin").pos_min; }
const Eigen::VectorXd& RobotModel::getJointPosMax() const { return loaded("getJointPosMax").pos_max; }
const Eigen::VectorXd& RobotModel::getJointVelMax() const { return loaded("getJointVelMax").vel_max; }
const Eigen::VectorXd& RobotModel::getJointTorqueMax() const { return loaded("getJointTorqueMax").torque_max; }
const std::vector<std::string>& RobotModel::getLoadWarnings() const
{
    return loaded("getLoadWarnings").load_warnings;
}

const Eigen::MatrixXd& RobotModel::getMassMatrix() const { return computed().dynamics.massMatrix(); }
const Eigen::VectorXd& RobotModel::getGeneralizedBiasForces() const { return computed().dynamics.biasForces(); }
const Eigen::VectorXd& RobotModel::getGeneralizedGravityTorques() const { return computed().dynamics.gravityTorques(); }
double RobotModel::getTotalMass() const { return loaded("getTotalMass").total_mass; }
Eigen::Vector3d RobotModel::getCenterOfMassPosition() const { return computed().dynamics.centerOfMass(); }
Eigen::Vector3d RobotModel::getCenterOfMassVelocity() const { return computed().centroidal().com_velocity; }
const Eigen::MatrixXd& RobotModel::getCenterOfMassJacobian() const { return computed().centroidal().com_jacobian; }
Eigen::Vector3d RobotModel::getCenterOfMassBiasAcc() const
{
    return computed().centroidal().com_bias_acceleration;
}

const Eigen::MatrixXd& RobotModel::getCentroidalMomentumMatrix() const { return computed().centroidal().momentum.Ag; }

const math::Vector6d& RobotModel::getCentroidalMomentum() const
{
    return computed().centroidal().momentum.momentum;
}

const math::Vector6d& RobotModel::getCentroidalMomentumBiasRate() const
{
    return computed().centroidal().momentum.bias_rate;
}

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
    // a contact reads a few).
    const auto& impl = computed();
    const auto& frame = impl.model.frames[frame_index];
    Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
    transform.topLeftCorner<3, 3>().noalias() =
        impl.dynamics.jointRotation(frame.parentJoint) * frame.placement.rotation();
    transform.topRightCorner<3, 1>() = impl.framePosition(frame_index);
    return transform;
}

void RobotModel::getFrameFreeFloatingJacobian(int frame_index, Eigen::Ref<Eigen::MatrixXd> J) const
{
    const auto& impl = computed();
    impl.dynamics.frameJacobian(impl.model.frames[frame_index].parentJoint, impl.framePosition(frame_index), J);
}

math::Vector6d RobotModel::getFrameBiasAcc(int frame_index) const
{
    const auto& impl = computed();
    return impl.dynamics.frameBiasAcceleration(impl.model.frames[frame_index].parentJoint,
                                               impl.framePosition(frame_index));
}

math::Vector6d RobotModel::getFrameVelocity(int frame_index) const
{
    const auto& impl = computed();
    return impl.dynamics.frameVelocity(impl.model.frames[frame_index].parentJoint, impl.framePosition(frame_index));
}

Eigen::Vector3d RobotModel::getPointPosition(int frame_index, const Eigen::Vector3d& point) const
{
    const auto& impl = computed();
    const auto& frame = impl.model.frames[frame_index];
    return impl.framePosition(frame_index) +
           impl.dynamics.jointRotation(frame.parentJoint) * (frame.placement.rotation() * point);
}

void RobotModel::getPointFreeFloatingJacobian(int frame_index, const Eigen::Vector3d& point,
                                              Eigen::Ref<Eigen::MatrixXd> J) const
{
    const auto& impl = computed();
    impl.dynamics.frameJacobian(impl.model.frames[frame_index].parentJoint, getPointPosition(frame_index, point), J);
}

math::Vector6d RobotModel::getPointBiasAcc(int frame_index, const Eigen::Vector3d& point) const
{
    const auto& impl = computed();
    return impl.dynamics.frameBiasAcceleration(impl.model.frames[frame_index].parentJoint,
                                               getPointPosition(frame_index, point));
}

Eigen::Matrix4d RobotModel::getTransform(const std::string& frame) const { return getTransform(getFrameIndex(frame)); }

Eigen::MatrixXd RobotModel::getFrameFreeFloatingJacobian(const std::string& frame) const
{
    Eigen::MatrixXd J(6, getGeneralizedVelocitySize());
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
