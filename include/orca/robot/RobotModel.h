#pragma once

#include <orca/math/Types.h>
#include <orca/robot/BaseType.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace orca::robot {

/// A robot's kinematic and dynamic model (the description parsed by Pinocchio) and its current state.
///
/// The description is loaded once. Each setRobotState (and setGravity)
/// computes the per-state results in one pass (placements, Jacobians, mass
/// matrix, bias forces, centre of mass), which every task and constraint of
/// the cycle then reads; the centroidal quantities (the CoM's Jacobian,
/// velocity and bias acceleration, the centroidal momentum) are made on
/// their first read of a state.
///
/// Conventions. The generalised velocity is nu = [nu_fb (6) ; qdot (ndof)]
/// where nu_fb is the root link's twist expressed in the root link's frame
/// (Pinocchio's free flyer; zero-size on a fixed base), and M dnu + C + G = S tau + sum J' w. Frames are reported at
/// their origin with world-aligned axes: Jacobians map nu to the frame's
/// [linear; angular] velocity in world axes, and getFrameBiasAcc is the
/// classical acceleration of the frame origin when dnu = 0 (dJ nu). SI units.
///
/// Joints. Every joint kind Pinocchio builds from a URDF is controlled.
/// Revolute, continuous and prismatic joints have one degree of freedom
/// each (a continuous joint's position is its angle). A planar joint has
/// three, named <joint>_x, <joint>_y, <joint>_theta, and a floating joint
/// below the root six, <joint>_x, _y, _z, _rx, _ry, _rz: their positions
/// are the translation then the rotation (the angle about the plane's
/// normal, or the rotation vector), their velocities the joint's twist in
/// its own frame (Pinocchio's), and they have no position limits. A
/// <mimic> joint is not a degree of freedom: it follows its leader
/// (q = multiplier q_leader + offset, in any order of the tree), its
/// inertia is in the leader's column and the leader's torque drives both;
/// getMimicJoints() lists it. Trees of one-dof and free joints are computed
/// by orca's own passes in the world frame, a tree with a planar joint by
/// Pinocchio's algorithms (usesPinocchioAlgorithms()).
class RobotModel {
public:
    explicit RobotModel(std::string name = "");
    ~RobotModel();
    RobotModel(const RobotModel&) = delete;
    RobotModel& operator=(const RobotModel&) = delete;

    /// Loads a URDF from a path or a package:// URI. package:// resolves
    /// through ROS_PACKAGE_PATH, AMENT_PREFIX_PATH and the robot descriptions
    /// installed beside orca's dependencies (example-robot-data).
    /// Throws orca::Error when the file is missing or not a valid URDF, or when
    /// a model is already loaded (objects sized on it would be left invalid).
    void loadModelFromFile(const std::string& urdf_url, BaseType base = BaseType::Fixed);
    /// Same, from the URDF text itself.
    void loadModelFromString(const std::string& urdf_xml, BaseType base = BaseType::Fixed);
    bool isInitialized() const;

    const std::string& getName() const { return name_; }
    BaseType getBaseType() const;
    bool isFloatingBase() const { return getBaseType() == BaseType::Floating; }
    const std::string& getUrdfUrl() const;
    /// The description's text, as loaded.
    const std::string& getUrdfXml() const;

    /// Frame whose pose and velocity the floating-base setRobotState gives;
    /// it must be rigidly attached to the root link (default: the root link).
    void setBaseFrame(const std::string& frame);
    const std::string& getBaseFrame() const;
    void setGravity(const Eigen::Vector3d& gravity);
    Eigen::Vector3d getGravity() const;

    /// Fixed base: one position (rad or m) and velocity per degree of freedom.
    void setRobotState(const Eigen::VectorXd& joint_pos, const Eigen::VectorXd& joint_vel);
    /// Floating base: world_H_base is the base frame's pose; base_vel its
    /// [linear; angular] velocity (at the frame origin, world axes).
    void setRobotState(const Eigen::Matrix4d& world_H_base, const Eigen::VectorXd& joint_pos,
                       const math::Vector6d& base_vel, const Eigen::VectorXd& joint_vel,
                       const Eigen::Vector3d& gravity);
    /// False when the last state given was refused: a vector of the wrong
    /// size, a NaN or an infinity, a base pose that is not a rigid transform,
    /// or the fixed-base setRobotState on a floating base. The model then
    /// keeps the last valid state, and a controller's update reports
    /// InvalidInput: setRobotState is part of the control loop and does not
    /// throw (once a model is loaded).
    bool isStateValid() const;
    /// Why the last state was refused, naming the robot and the input; empty
    /// when it was valid.
    const std::string& getStateError() const;

    int getNrOfDegreesOfFreedom() const;
    /// ndof + 6 on a floating base, ndof on a fixed one.
    int getGeneralizedVelocitySize() const;
    /// The driven joints, one name per degree of freedom.
    const std::vector<std::string>& getJointNames() const;
    /// A joint that follows another (URDF <mimic>) and is not a dof.
    struct MimicJoint {
        std::string name;
        std::string leader; ///< a name of getJointNames()
        double multiplier = 1.0;
        double offset = 0.0;
    };
    const std::vector<MimicJoint>& getMimicJoints() const;
    /// Whether Pinocchio's algorithms compute this model (it has a planar
    /// joint) rather than orca's passes.
    bool usesPinocchioAlgorithms() const;
    const Eigen::VectorXd& getJointPos() const;
    /// The displacement from joint positions `from` to `to`, one entry per
    /// degree of freedom, in the velocity's coordinates: to - from for a
    /// one-dof joint, the relative motion's twist (Pinocchio's difference)
    /// for a planar or free joint. `out` has ndof entries.
    void getJointPosDifference(const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                               Eigen::Ref<Eigen::VectorXd> out) const;
    const Eigen::VectorXd& getJointVel() const;
    /// nu = [nu_fb ; qdot] as defined above.
    const Eigen::VectorXd& getGeneralizedVelocity() const;
    /// Limits from the URDF, one per degree of freedom (+-inf where absent).
    /// Many descriptions write effort="0", velocity="0" or lower = upper for
    /// a limit they do not give: those are read as absent, and said in
    /// getLoadWarnings().
    const Eigen::VectorXd& getJointPosMin() const;
    const Eigen::VectorXd& getJointPosMax() const;
    const Eigen::VectorXd& getJointVelMax() const;
    const Eigen::VectorXd& getJointTorqueMax() const;
    /// What the load read differently from the description's letter, one
    /// sentence per joint and limit (empty for most descriptions).
    const std::vector<std::string>& getLoadWarnings() const;

    /// Dynamics at the current state (sizes nv x nv and nv).
    const Eigen::MatrixXd& getMassMatrix() const;
    const Eigen::VectorXd& getGeneralizedBiasForces() const; ///< C(q, nu) nu + G(q)
    const Eigen::VectorXd& getGeneralizedGravityTorques() const; ///< G(q)
    double getTotalMass() const;

    /// Frames by name (throws orca::Error for an unknown frame) ...
    bool hasFrame(const std::string& frame) const;
    int getFrameIndex(const std::string& frame) const;
    const std::vector<std::string>& getFrameNames() const;
    Eigen::Matrix4d getTransform(const std::string& frame) const;
    Eigen::MatrixXd getFrameFreeFloatingJacobian(const std::string& frame) const;
    math::Vector6d getFrameBiasAcc(const std::string& frame) const;
    math::Vector6d getFrameVelocity(const std::string& frame) const;
    /// ... and by index, for the control loop (no look-up, no allocation).
    Eigen::Matrix4d getTransform(int frame_index) const;
    void getFrameFreeFloatingJacobian(int frame_index, Eigen::Ref<Eigen::MatrixXd> J) const;
    math::Vector6d getFrameBiasAcc(int frame_index) const;
    math::Vector6d getFrameVelocity(int frame_index) const;
    /// The same at a point fixed to the frame, given in the frame's axes from
    /// its origin (a contact point away from the frame's origin).
    void getPointFreeFloatingJacobian(int frame_index, const Eigen::Vector3d& point,
                                      Eigen::Ref<Eigen::MatrixXd> J) const;
    math::Vector6d getPointBiasAcc(int frame_index, const Eigen::Vector3d& point) const;
    Eigen::Vector3d getPointPosition(int frame_index, const Eigen::Vector3d& point) const;

    /// Centre of mass, in world axes (m, m/s, m/s^2): position, velocity,
    /// Jacobian (3 x nv, velocity = J nu) and bias acceleration (dJ nu).
    Eigen::Vector3d getCenterOfMassPosition() const;
    Eigen::Vector3d getCenterOfMassVelocity() const;
    const Eigen::MatrixXd& getCenterOfMassJacobian() const;
    Eigen::Vector3d getCenterOfMassBiasAcc() const;

    /// Centroidal momentum h = [m c_dot ; L] (kg.m/s, kg.m^2/s), about the
    /// centre of mass in world axes: h = Ag nu and h_dot = Ag dnu + dAg nu.
    const Eigen::MatrixXd& getCentroidalMomentumMatrix() const; ///< Ag, 6 x nv
    const math::Vector6d& getCentroidalMomentum() const;        ///< h
    const math::Vector6d& getCentroidalMomentumBiasRate() const; ///< dAg nu

private:
    struct Impl;
    void refuseState(Impl& impl, const std::string& why) const;
    void load(const std::string& urdf_xml, const std::string& url, BaseType base);
    /// The model and its current state's results (`what` names the caller,
    /// for the error when no model is loaded).
    const Impl& loaded(const char* what) const;
    Impl& loaded(const char* what);
    /// loaded(), for the getters of the state's results.
    const Impl& computed() const;

    std::string name_;
    std::unique_ptr<Impl> impl_;
};

} // namespace orca::robot
