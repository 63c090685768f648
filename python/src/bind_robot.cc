// orca.robot: the robot model (URDF, state, kinematics, dynamics) and package:// lookup.
#include "bindings.h"

namespace orca::python {

using robot::BaseType;
using robot::RobotModel;
using namespace nb::literals;

namespace {

/// The by-index queries are the control loop's, without a look-up or a
/// check; from Python an index comes from anywhere, so check it here rather
/// than read past Pinocchio's frame array.
int checkedFrame(const RobotModel& r, int frame_index)
{
    const int n = static_cast<int>(r.getFrameNames().size());
    if (frame_index < 0 || frame_index >= n)
        throw Error("RobotModel '" + r.getName() + "': frame index " + std::to_string(frame_index) +
                    " out of range, expected 0 <= index < " + std::to_string(n) + " (see getFrameIndex)");
    return frame_index;
}

} // namespace

void bindRobot(nb::module_& m)
{
    nb::enum_<BaseType>(m, "BaseType",
                        "Whether the robot's root is bolted to the world or free to move (a 6-D unactuated "
                        "floating base).")
        .value("Fixed", BaseType::Fixed)
        .value("Floating", BaseType::Floating);

    m.def("packageSearchRoots", &robot::packageSearchRoots,
          "Directories searched for package://NAME/... URIs, in order: ROS_PACKAGE_PATH, AMENT_PREFIX_PATH/share, "
          "then the robot descriptions installed beside orca's dependencies.");
    m.def("resolvePackageUri", &robot::resolvePackageUri, "uri"_a,
          "Path of a package:// URI (or the argument itself for a plain path or file://). Raises RuntimeError "
          "naming the roots searched when the package cannot be found.");

    // Vectors and matrices are returned as copies, not views into the model:
    // the model's storage is rewritten by every setRobotState and reallocated
    // by a new loadModelFromFile, and a history of views would silently all
    // show the latest state. The copies are small (nv x nv at most).
    nb::class_<RobotModel::MimicJoint>(m, "MimicJoint", "A joint that follows another: q = multiplier q_leader + offset.")
        .def_ro("name", &RobotModel::MimicJoint::name)
        .def_ro("leader", &RobotModel::MimicJoint::leader)
        .def_ro("multiplier", &RobotModel::MimicJoint::multiplier)
        .def_ro("offset", &RobotModel::MimicJoint::offset)
        .def("__repr__", [](const RobotModel::MimicJoint& j) {
            return "MimicJoint(" + j.name + " = " + std::to_string(j.multiplier) + " * " + j.leader + " + " +
                   std::to_string(j.offset) + ")";
        });

    nb::class_<RobotModel>(
        m, "RobotModel",
        "A robot's kinematic and dynamic model (Pinocchio inside) and its current state.\n"
        "nu = [nu_fb (6) ; qdot (ndof)], M dnu + C + G = S tau + sum J' w; frames are reported at their origin "
        "with world-aligned axes. SI units.\n"
        "Held by std::shared_ptr on the C++ side: a Controller keeps the model alive.")
        .def(nb::init<std::string>(), "name"_a = "")
        .def("loadModelFromFile", &RobotModel::loadModelFromFile, "urdf_url"_a, "base"_a = BaseType::Fixed,
             "Loads a URDF from a path or a package:// URI (RuntimeError when missing or invalid).")
        .def("loadModelFromString", &RobotModel::loadModelFromString, "urdf_xml"_a, "base"_a = BaseType::Fixed,
             "Loads a URDF from its XML text.")
        .def("isInitialized", &RobotModel::isInitialized)
        .def("getName", &RobotModel::getName)
        .def("getBaseType", &RobotModel::getBaseType)
        .def("isFloatingBase", &RobotModel::isFloatingBase)
        .def("getUrdfUrl", &RobotModel::getUrdfUrl)
        .def("setBaseFrame", &RobotModel::setBaseFrame, "frame"_a,
             "Frame whose pose and velocity the floating-base setRobotState gives (default: the root link).")
        .def("getBaseFrame", &RobotModel::getBaseFrame)
        .def("setGravity", &RobotModel::setGravity, "gravity"_a)
        .def("getGravity", &RobotModel::getGravity)
        .def("setRobotState",
             nb::overload_cast<const Eigen::VectorXd&, const Eigen::VectorXd&>(&RobotModel::setRobotState),
             "joint_pos"_a, "joint_vel"_a, "Fixed base: one position and one velocity per degree of freedom.")
        .def("setRobotState",
             nb::overload_cast<const Eigen::Matrix4d&, const Eigen::VectorXd&, const math::Vector6d&,
                               const Eigen::VectorXd&, const Eigen::Vector3d&>(&RobotModel::setRobotState),
             "world_H_base"_a, "joint_pos"_a, "base_vel"_a, "joint_vel"_a, "gravity"_a,
             "Floating base: the base frame's pose (4x4), its [linear; angular] velocity at the frame origin in "
             "world axes, the joints' positions and velocities, and gravity.")
        .def("isStateValid", &RobotModel::isStateValid,
             "False when the last state was refused (a wrong size, a NaN or an infinity, a base pose that is not "
             "rigid); the last valid state is kept and a controller's update reports InvalidInput.")
        .def("getStateError", &RobotModel::getStateError, "Why the last state was refused; empty when it was valid.")
        .def("getNrOfDegreesOfFreedom", &RobotModel::getNrOfDegreesOfFreedom)
        .def("getGeneralizedVelocitySize", &RobotModel::getGeneralizedVelocitySize,
             "ndof + 6 on a floating base, ndof on a fixed one.")
        .def("getJointNames", &RobotModel::getJointNames,
             "The driven joints, one name per degree of freedom (a planar joint's are <joint>_x, _y, _theta; a "
             "floating joint's <joint>_x, _y, _z, _rx, _ry, _rz).")
        .def("getMimicJoints", &RobotModel::getMimicJoints,
             "The joints that follow another (URDF <mimic>: q = multiplier q_leader + offset), not dofs.")
        .def("usesPinocchioAlgorithms", &RobotModel::usesPinocchioAlgorithms,
             "Whether Pinocchio's algorithms compute this model (it has a planar joint) rather than orca's passes.")
        .def("getJointPos", &RobotModel::getJointPos)
        .def(
            "getJointPosDifference",
            [](const RobotModel& r, const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
                Eigen::VectorXd out(r.getNrOfDegreesOfFreedom());
                r.getJointPosDifference(from, to, out);
                return out;
            },
            "from_pos"_a, "to_pos"_a,
            "The displacement from one set of joint positions to another, in the velocity's coordinates: to - "
            "from for one-dof joints, the relative motion's twist for a planar or floating joint.")
        .def("getJointVel", &RobotModel::getJointVel)
        .def("getGeneralizedVelocity", &RobotModel::getGeneralizedVelocity, "nu = [nu_fb ; qdot].")
        .def("getJointPosMin", &RobotModel::getJointPosMin)
        .def("getJointPosMax", &RobotModel::getJointPosMax)
        .def("getJointVelMax", &RobotModel::getJointVelMax)
        .def("getJointTorqueMax", &RobotModel::getJointTorqueMax)
        .def("getLoadWarnings", &RobotModel::getLoadWarnings,
             "What the load read differently from the description's letter (effort=\"0\", velocity=\"0\" or "
             "lower = upper read as no limit), one sentence each.")
        .def("getMassMatrix", &RobotModel::getMassMatrix, "M(q), nv x nv (a copy).")
        .def("getGeneralizedBiasForces", &RobotModel::getGeneralizedBiasForces, "C(q, nu) nu + G(q) (a copy).")
        .def("getGeneralizedGravityTorques", &RobotModel::getGeneralizedGravityTorques, "G(q) (a copy).")
        .def("getTotalMass", &RobotModel::getTotalMass)
        .def("hasFrame", &RobotModel::hasFrame, "frame"_a)
        .def("getFrameIndex", &RobotModel::getFrameIndex, "frame"_a)
        .def("getFrameNames", &RobotModel::getFrameNames)
        .def("getTransform", nb::overload_cast<const std::string&>(&RobotModel::getTransform, nb::const_),
             "frame"_a, "world_H_frame (4x4) of a frame given by name or by index.")
        .def(
            "getTransform", [](const RobotModel& r, int i) { return r.getTransform(checkedFrame(r, i)); },
            "frame_index"_a)
        .def("getFrameFreeFloatingJacobian",
             nb::overload_cast<const std::string&>(&RobotModel::getFrameFreeFloatingJacobian, nb::const_),
             "frame"_a, "World-aligned Jacobian (6 x nv) of the frame origin, by name or by index.")
        .def(
            "getFrameFreeFloatingJacobian",
            [](const RobotModel& r, int i) {
                Eigen::MatrixXd J(6, r.getGeneralizedVelocitySize());
                r.getFrameFreeFloatingJacobian(checkedFrame(r, i), J);
                return J;
            },
            "frame_index"_a)
        .def("getFrameBiasAcc", nb::overload_cast<const std::string&>(&RobotModel::getFrameBiasAcc, nb::const_),
             "frame"_a, "dJ nu: the classical acceleration of the frame origin when dnu = 0 (6, world axes).")
        .def(
            "getFrameBiasAcc", [](const RobotModel& r, int i) { return r.getFrameBiasAcc(checkedFrame(r, i)); },
            "frame_index"_a)
        .def("getFrameVelocity",
             nb::overload_cast<const std::string&>(&RobotModel::getFrameVelocity, nb::const_), "frame"_a,
             "[linear; angular] velocity of the frame origin in world axes.")
        .def(
            "getFrameVelocity", [](const RobotModel& r, int i) { return r.getFrameVelocity(checkedFrame(r, i)); },
            "frame_index"_a)
        .def("getCenterOfMassPosition", &RobotModel::getCenterOfMassPosition)
        .def("getCenterOfMassVelocity", &RobotModel::getCenterOfMassVelocity)
        .def("getCenterOfMassJacobian", &RobotModel::getCenterOfMassJacobian, "3 x nv: the CoM velocity is J nu.")
        .def("getCenterOfMassBiasAcc", &RobotModel::getCenterOfMassBiasAcc, "dJcom nu (m/s^2).")
        .def("getCentroidalMomentumMatrix", &RobotModel::getCentroidalMomentumMatrix,
             "Ag (6 x nv): the centroidal momentum h = [m c_dot; L] (about the CoM, world axes) is Ag nu.")
        .def("getCentroidalMomentum", &RobotModel::getCentroidalMomentum, "h = Ag nu.")
        .def("getCentroidalMomentumBiasRate", &RobotModel::getCentroidalMomentumBiasRate,
             "dAg nu: h_dot = Ag dnu + dAg nu.");
}

} // namespace orca::python
