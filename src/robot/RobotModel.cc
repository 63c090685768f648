// With PinocchioDynamics.cc, the translation units that include Pinocchio's headers.
#include <orca/robot/PackagePaths.h>

#include <orca/common/Error.h>
#include <orca/math/SE3Error.h>
#include <orca/robot/RobotModel.h>

#include "math/RigidTransform.h"
#include "robot/MimicReduction.h"
#include "robot/PinocchioDynamics.h"
#include "robot/UrdfTree.h"
#include "robot/WorldFrameDynamics.h"

#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>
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
    std::string urdf_xml;
    std::string base_frame;
    std::size_t root_link_frame = 0;
    pinocchio::SE3 root_H_base = pinocchio::SE3::Identity();
    std::vector<std::string> joint_names;
    std::vector<std::string> frame_names;
    std::vector<std::string> load_warnings;
    /// Per driven joint, how its positions (one per dof) sit in Pinocchio's q.
    struct JointCoordinates {
        enum class Kind { OneDof, Unbounded, Planar, Free };
        Kind kind = Kind::OneDof;
        int idx_q = 0;
        int first_dof = 0; ///< in joint_pos
        /// Its placement for a multi-dof joint's positions p, for differences.
        std::pair<Eigen::Matrix3d, Eigen::Vector3d> placement(const Eigen::VectorXd& p) const;
    };
    std::vector<JointCoordinates> coordinates;
    /// Per follower (a <mimic> joint), where its position sits in q, made
    /// from its leader's dof.
    struct Follower {
        int idx_q = 0;
        bool unbounded = false;
        int leader_dof = 0; ///< in joint_pos
        double multiplier = 1.0, offset = 0.0;
    };
    std::vector<Follower> followers;
    std::vector<MimicJoint> mimic_joints;
    /// Per column of Pinocchio's velocity (every joint free, nv_ext of
    /// them): the dof it follows (a follower's, its leader's) and by how
    /// much; per dof, its column.
    std::vector<int> column_of;
    std::vector<double> factor;
    std::vector<int> extended_column;
    int nv = 0; ///< nfb + ndof
    int ndof = 0;
    int nfb = 0;

    Eigen::VectorXd q, v;
    Eigen::VectorXd joint_pos, joint_vel;
    Eigen::VectorXd pos_min, pos_max, vel_max, torque_max;
    bool valid = true;
    std::string state_error; ///< why the last state was refused

    double total_mass = 0.0;
    /// The placements, Jacobians, M, bias forces and centre of mass of the
    /// current state (computeState): orca's passes on the tree unpacked from
    /// the model, or Pinocchio's algorithms on the model.
    std::unique_ptr<RigidBodyDynamics> dynamics;
    bool pinocchio_algorithms = false;
    /// The centroidal momentum (Ag, h, its rate) and the CoM's Jacobian,
    /// velocity and bias acceleration: a cache, made on the first read of a
    /// state (a controller without a CoM or momentum task never pays for it).
    struct Centroidal {
        RigidBodyDynamics::Centroidal momentum;
        Eigen::MatrixXd com_jacobian;
        Eigen::Vector3d com_velocity, com_bias_acceleration;
        bool current = false;
    };
    mutable Centroidal centroidal_cache;

    /// The followers of the degrees of freedom, by their URDF <mimic> tags: a
    /// moving joint whose tag names another one-dof moving joint (through a
    /// chain of followers if need be) follows it, joint index -> (leader,
    /// multiplier, offset). A tag on a fixed joint moves nothing; one whose
    /// leader is not a moving joint is said and left out.
    std::map<int, std::tuple<int, double, double>> readFollowers(const std::vector<UrdfMimic>& tags, int first_joint)
    {
        std::map<int, std::tuple<int, double, double>> tagged;
        const auto moving = [&](const std::string& name) {
            const int id = model.existJointName(name) ? static_cast<int>(model.getJointId(name)) : -1;
            return id >= first_joint && model.joints[id].nv() == 1 ? id : -1;
        };
        for (const auto& tag : tags) {
            const int follower = moving(tag.joint);
            if (follower < 0)
                continue;
            const int leader = moving(tag.leader);
            if (leader < 0 || leader == follower) {
                load_warnings.push_back("joint '" + tag.joint + "': <mimic joint=\"" + tag.leader +
                                        "\"/> names no other moving one-dof joint; read as a joint of its own");
                continue;
            }
            tagged[follower] = {leader, tag.multiplier, tag.offset};
        }
        // A follower of a follower follows the first leader:
        // q = m (m' q_leader + o') + o. A loop of tags is said and left out.
        std::map<int, std::tuple<int, double, double>> followers;
        for (const auto& [follower, link] : tagged) {
            auto [leader, multiplier, offset] = link;
            std::size_t steps = 0;
            for (; tagged.count(leader) > 0 && steps <= tagged.size(); ++steps) {
                const auto& [next, m, o] = tagged.at(leader);
                offset += multiplier * o;
                multiplier *= m;
                leader = next;
            }
            if (steps > tagged.size()) {
                load_warnings.push_back("joint '" + model.names[follower] +
                                        "': its <mimic> tags come back to it; read as a joint of its own");
                continue;
            }
            followers[follower] = {leader, multiplier, offset};
        }
        return followers;
    }

    /// The driven joints below the base (from joint `first_joint` on), their
    /// names (one per dof) and coordinates, and their followers; the dof each
    /// of Pinocchio's velocity columns follows; whether Pinocchio's
    /// algorithms must compute the model.
    void readJoints(int first_joint, const std::vector<UrdfMimic>& tags, const std::string& robot_name)
    {
        using Kind = JointCoordinates::Kind;
        const auto followed = readFollowers(tags, first_joint);
        const auto dof_names = [&](const std::string& joint, std::initializer_list<const char*> suffixes) {
            for (const char* suffix : suffixes)
                joint_names.push_back(joint + "_" + suffix);
        };
        column_of.assign(model.nv, 0);
        factor.assign(model.nv, 1.0);
        for (int j = 1; j < model.njoints; ++j) {
            const auto& joint = model.joints[j];
            if (followed.count(j) > 0)
                continue;
            for (int k = 0; k < joint.nv(); ++k) {
                column_of[joint.idx_v() + k] = nv;
                extended_column.push_back(joint.idx_v() + k);
                ++nv;
            }
            if (j < first_joint)
                continue; // the floating base's free flyer
            const std::string& name = model.names[j];
            const std::string kind = joint.shortname();
            JointCoordinates coordinates_of_joint;
            coordinates_of_joint.idx_q = joint.idx_q();
            coordinates_of_joint.first_dof = column_of[joint.idx_v()] - nfb;
            if (kind == "JointModelPlanar") {
                coordinates_of_joint.kind = Kind::Planar;
                dof_names(name, {"x", "y", "theta"});
                pinocchio_algorithms = true;
            } else if (kind == "JointModelFreeFlyer") {
                coordinates_of_joint.kind = Kind::Free;
                dof_names(name, {"x", "y", "z", "rx", "ry", "rz"});
            } else if (oneDofJoint(joint)) {
                coordinates_of_joint.kind = joint.nq() == 2 ? Kind::Unbounded : Kind::OneDof;
                joint_names.push_back(name);
            } else {
                throw Error("RobotModel '" + robot_name + "': joint '" + name + "' is a " + kind +
                            ", which orca does not know how to place; expected the joints of a URDF");
            }
            coordinates.push_back(coordinates_of_joint);
        }
        for (const auto& [j, link] : followed) {
            const auto& [leader, multiplier, offset] = link;
            const auto& joint = model.joints[j];
            const int leader_column = column_of[model.joints[leader].idx_v()];
            column_of[joint.idx_v()] = leader_column;
            factor[joint.idx_v()] = multiplier;
            followers.push_back({joint.idx_q(), joint.nq() == 2, leader_column - nfb, multiplier, offset});
            mimic_joints.push_back({model.names[j], model.names[leader], multiplier, offset});
        }
    }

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
        dynamics->compute(q, v, model.gravity.linear());
        centroidal_cache.current = false;
    }

    const Centroidal& centroidal() const
    {
        auto& c = centroidal_cache;
        if (c.current)
            return c;
        dynamics->computeCentroidal(v, model.gravity.linear(), c.momentum);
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
        return dynamics->jointRotation(frame.parentJoint) * frame.placement.translation() +
               dynamics->jointTranslation(frame.parentJoint);
    }

    /// Pinocchio's configuration from the joint positions, one per dof.
    void setConfiguration(const Eigen::VectorXd& joint_pos)
    {
        using Kind = JointCoordinates::Kind;
        // A one-dof joint's position, an unbounded one's as (cos, sin).
        const auto setOneDof = [this](int i, bool unbounded, double position) {
            if (unbounded) {
                q[i] = std::cos(position);
                q[i + 1] = std::sin(position);
            } else {
                q[i] = position;
            }
        };
        for (const auto& joint : coordinates) {
            const int i = joint.idx_q, d = joint.first_dof;
            switch (joint.kind) {
            case Kind::OneDof:
            case Kind::Unbounded:
                setOneDof(i, joint.kind == Kind::Unbounded, joint_pos[d]);
                break;
            case Kind::Planar:
                q.segment<2>(i) = joint_pos.segment<2>(d);
                q[i + 2] = std::cos(joint_pos[d + 2]);
                q[i + 3] = std::sin(joint_pos[d + 2]);
                break;
            case Kind::Free:
                q.segment<3>(i) = joint_pos.segment<3>(d);
                q.segment<4>(i + 3) = Eigen::Quaterniond(math::exp3(joint_pos.segment<3>(d + 3))).coeffs();
                break;
            }
        }
        for (const auto& follower : followers)
            setOneDof(follower.idx_q, follower.unbounded,
                      follower.multiplier * joint_pos[follower.leader_dof] + follower.offset);
    }
};

std::pair<Eigen::Matrix3d, Eigen::Vector3d> RobotModel::Impl::JointCoordinates::placement(const Eigen::VectorXd& p) const
{
    if (kind == Kind::Planar)
        return {Eigen::AngleAxisd(p[first_dof + 2], Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                Eigen::Vector3d(p[first_dof], p[first_dof + 1], 0.0)};
    return {math::exp3(p.segment<3>(first_dof + 3)), p.segment<3>(first_dof)};
}

namespace {
/// The model's joints as WorldFrameDynamics reads them: the kind and axis
/// of each, its place in the tree, and the body it moves (for a model whose
/// joints are all free flyers or joints oneDofJoint knows).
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
    std::vector<UrdfMimic> mimic_tags;
    try {
        mimic_tags = readUrdfTree(urdf_xml);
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
    impl->urdf_xml = urdf_xml;
    impl->nfb = base == BaseType::Floating ? 6 : 0;
    if (name_.empty())
        name_ = model.name;

    const int first_joint = base == BaseType::Floating ? 2 : 1;
    // Every joint free in Pinocchio's model, the <mimic> couplings orca's own
    // (MimicReduction): Pinocchio's mimic joints need each leader parsed
    // before its followers, which Romeo's and Talos's full descriptions break.
    impl->readJoints(first_joint, mimic_tags, name_);
    impl->ndof = impl->nv - impl->nfb;
    for (const auto& frame : model.frames)
        impl->frame_names.push_back(frame.name);

    const int ndof = impl->ndof;
    impl->pos_min = Eigen::VectorXd::Constant(ndof, -kInf);
    impl->pos_max = Eigen::VectorXd::Constant(ndof, kInf);
    for (const auto& joint : impl->coordinates) {
        if (joint.kind == Impl::JointCoordinates::Kind::OneDof) {
            impl->pos_min[joint.first_dof] = model.lowerPositionLimit[joint.idx_q];
            impl->pos_max[joint.first_dof] = model.upperPositionLimit[joint.idx_q];
        }
    }
    impl->pos_min = infiniteWhereUnset(impl->pos_min);
    impl->pos_max = infiniteWhereUnset(impl->pos_max);
    impl->vel_max.resize(ndof);
    impl->torque_max.resize(ndof);
    for (int d = 0; d < ndof; ++d) {
        impl->vel_max[d] = model.velocityLimit[impl->extended_column[impl->nfb + d]];
        impl->torque_max[d] = model.effortLimit[impl->extended_column[impl->nfb + d]];
    }
    impl->vel_max = infiniteWhereUnset(impl->vel_max);
    impl->torque_max = infiniteWhereUnset(impl->torque_max);
    impl->readUnsetLimitsAsAbsent();

    impl->q = pinocchio::neutral(model);
    impl->v.setZero(impl->nv);
    if (impl->pinocchio_algorithms)
        impl->dynamics = std::make_unique<PinocchioDynamics>(model);
    else
        impl->dynamics = std::make_unique<WorldFrameDynamics>(treeJoints(model), model.armature);
    if (!impl->followers.empty())
        impl->dynamics = std::make_unique<MimicReduction>(std::move(impl->dynamics), impl->column_of, impl->factor,
                                                          impl->nv);
    for (pinocchio::JointIndex i = 1; i < static_cast<pinocchio::JointIndex>(model.njoints); ++i)
        impl->total_mass += model.inertias[i].mass();
    // Pinocchio's neutral configuration: zero for every coordinate but a
    // one-dof joint's, which is zero too unless the description says otherwise.
    impl->joint_pos.setZero(ndof);
    for (const auto& joint : impl->coordinates)
        if (joint.kind == Impl::JointCoordinates::Kind::OneDof)
            impl->joint_pos[joint.first_dof] = impl->q[joint.idx_q];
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
const std::string& RobotModel::getUrdfXml() const { return loaded("getUrdfXml").urdf_xml; }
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
    if (!math::isRotation(R))
        return refuseState(impl, "the base pose's rotation is not a rotation (R'R = I and det R = 1 within 1e-6)");
    if (!world_H_base.bottomRows<1>().isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-12))
        return refuseState(impl, "the base pose's last row is not [0 0 0 1]");
    impl.valid = true;
    impl.state_error.clear();

    impl.setConfiguration(joint_pos);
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
int RobotModel::getGeneralizedVelocitySize() const { return loaded("getGeneralizedVelocitySize").nv; }
const std::vector<std::string>& RobotModel::getJointNames() const { return loaded("getJointNames").joint_names; }
const std::vector<RobotModel::MimicJoint>& RobotModel::getMimicJoints() const
{
    return loaded("getMimicJoints").mimic_joints;
}
bool RobotModel::usesPinocchioAlgorithms() const { return loaded("usesPinocchioAlgorithms").pinocchio_algorithms; }
const Eigen::VectorXd& RobotModel::getJointPos() const { return loaded("getJointPos").joint_pos; }

void RobotModel::getJointPosDifference(const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                                       Eigen::Ref<Eigen::VectorXd> out) const
{
    const auto& impl = loaded("getJointPosDifference");
    if (from.size() != impl.ndof || to.size() != impl.ndof || out.size() != impl.ndof)
        throw Error("RobotModel '" + name_ + "': getJointPosDifference takes vectors of " +
                    std::to_string(impl.ndof) + " joint positions, got " + std::to_string(from.size()) + ", " +
                    std::to_string(to.size()) + " and an output of " + std::to_string(out.size()));
    out = to - from;
    // A planar joint (SE(2)) and a free one (SE(3)): the twist of the motion
    // from one placement to the other, in the moving frame (SE(2)'s
    // exponential coordinates are SE(3)'s of a motion in the plane).
    using Kind = Impl::JointCoordinates::Kind;
    for (const auto& joint : impl.coordinates) {
        if (joint.kind != Kind::Planar && joint.kind != Kind::Free)
            continue;
        const auto [R_from, p_from] = joint.placement(from);
        const auto [R_to, p_to] = joint.placement(to);
        const math::Vector6d twist = math::log6(R_from.transpose() * R_to, R_from.transpose() * (p_to - p_from));
        if (joint.kind == Kind::Planar) {
            out.segment<2>(joint.first_dof) = twist.head<2>();
            out[joint.first_dof + 2] = twist[5];
        } else {
            out.segment<6>(joint.first_dof) = twist;
        }
    }
}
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

const Eigen::MatrixXd& RobotModel::getMassMatrix() const { return computed().dynamics->massMatrix(); }
const Eigen::VectorXd& RobotModel::getGeneralizedBiasForces() const { return computed().dynamics->biasForces(); }
const Eigen::VectorXd& RobotModel::getGeneralizedGravityTorques() const { return computed().dynamics->gravityTorques(); }
double RobotModel::getTotalMass() const { return loaded("getTotalMass").total_mass; }
Eigen::Vector3d RobotModel::getCenterOfMassPosition() const { return computed().dynamics->centerOfMass(); }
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
    // A link and a joint may share a name (Pinocchio then makes two frames
    // of it): the link's is the one meant.
    int index = -1;
    for (std::size_t f = 0; f < impl.model.frames.size(); ++f) {
        if (impl.model.frames[f].name != frame)
            continue;
        if (index < 0 || impl.model.frames[f].type == pinocchio::BODY)
            index = static_cast<int>(f);
    }
    if (index < 0) {
        std::string links;
        for (const auto& f : impl.model.frames)
            if (f.type == pinocchio::BODY)
                links += (links.empty() ? "" : ", ") + f.name;
        throw Error("RobotModel '" + name_ + "': unknown frame '" + frame + "'; expected a frame of the model, "
                    "e.g. a link: " + links);
    }
    return index;
}

Eigen::Matrix4d RobotModel::getTransform(int frame_index) const
{
    // The placement of that frame only (Talos has some 120 frames, a task or
    // a contact reads a few).
    const auto& impl = computed();
    const auto& frame = impl.model.frames[frame_index];
    Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
    transform.topLeftCorner<3, 3>().noalias() =
        impl.dynamics->jointRotation(frame.parentJoint) * frame.placement.rotation();
    transform.topRightCorner<3, 1>() = impl.framePosition(frame_index);
    return transform;
}

void RobotModel::getFrameFreeFloatingJacobian(int frame_index, Eigen::Ref<Eigen::MatrixXd> J) const
{
    const auto& impl = computed();
    impl.dynamics->frameJacobian(impl.model.frames[frame_index].parentJoint, impl.framePosition(frame_index), J);
}

math::Vector6d RobotModel::getFrameBiasAcc(int frame_index) const
{
    const auto& impl = computed();
    return impl.dynamics->frameBiasAcceleration(impl.model.frames[frame_index].parentJoint,
                                               impl.framePosition(frame_index));
}

math::Vector6d RobotModel::getFrameVelocity(int frame_index) const
{
    const auto& impl = computed();
    return impl.dynamics->frameVelocity(impl.model.frames[frame_index].parentJoint, impl.framePosition(frame_index));
}

Eigen::Vector3d RobotModel::getPointPosition(int frame_index, const Eigen::Vector3d& point) const
{
    const auto& impl = computed();
    const auto& frame = impl.model.frames[frame_index];
    return impl.framePosition(frame_index) +
           impl.dynamics->jointRotation(frame.parentJoint) * (frame.placement.rotation() * point);
}

void RobotModel::getPointFreeFloatingJacobian(int frame_index, const Eigen::Vector3d& point,
                                              Eigen::Ref<Eigen::MatrixXd> J) const
{
    const auto& impl = computed();
    impl.dynamics->frameJacobian(impl.model.frames[frame_index].parentJoint, getPointPosition(frame_index, point), J);
}

math::Vector6d RobotModel::getPointBiasAcc(int frame_index, const Eigen::Vector3d& point) const
{
    const auto& impl = computed();
    return impl.dynamics->frameBiasAcceleration(impl.model.frames[frame_index].parentJoint,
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
