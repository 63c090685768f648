#pragma once

namespace orca::optim {

/// What the controller's output stage gives the drives (Controller::setCommandMode).
/// In every mode the torque command (getJointTorqueCommand) is computed as in
/// Torque mode, fallback, rate limit and torque limits included; the other
/// modes derive their commands from it and from the solution's joint
/// accelerations ddq, over the cycle's dt:
///  - Torque: the joint torques, for torque-controlled drives.
///  - JointImpedance: for drives running tau = kp (q_des - q) + kd (dq_des - dq)
///    + tau_ff at their own rate (quadrupeds' motor drivers): from the
///    measured state, dq_des = dq + ddq dt and q_des = q + dq dt + ddq dt^2 / 2;
///    tau_ff = tau - kp (q_des - q) - kd (dq_des - dq), so that at the measured
///    state the drive applies exactly the torque command. After a failed
///    cycle ddq is taken as zero and tau is the fallback's torque.
///  - JointPosition: q_des for position servos, integrated from the last
///    command, not the measured state (dq_des += ddq dt, q_des += dq_des dt),
///    so that the servo's steady error under a load (gravity) is integrated
///    away by the tasks' feedback; kept within the position limits and moving
///    by at most the maximum step per cycle (dq_des is the step taken).
///    After a failed cycle the last q_des is held (dq_des = 0).
///  - JointVelocity: dq_des for velocity servos, integrated from the last
///    command (dq_des += ddq dt), within the velocity limits, changing by at
///    most the maximum step per cycle, and such that q + dq_des dt stays
///    within the position limits. After a failed cycle dq_des = 0.
enum class CommandMode { Torque, JointImpedance, JointPosition, JointVelocity };

/// "torque", "joint_impedance", "joint_position", "joint_velocity" (as in YAML).
const char* toString(CommandMode mode);

} // namespace orca::optim
