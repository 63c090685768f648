#pragma once

namespace orca::optim {

/// What the controller commands when a cycle fails (solver failure, time
/// budget, invalid state, a task raising): the last valid command, held for
/// at most `hold_cycles` consecutive failed cycles (a solver that misses one
/// cycle should not make the robot jerk), then the safe command
///     tau = g(q) - joint_damping * dq
/// (gravity compensation with viscous damping; without a valid state, the
/// gravity torques of the last valid one), until a cycle succeeds again.
/// The output's rate limit and torque limits apply to both.
struct FallbackPolicy {
    int hold_cycles = 20;       ///< >= 0
    double joint_damping = 0.0; ///< N.m.s/rad (N.s/m for prismatic joints), >= 0
};

/// Where the last torque command came from.
enum class CommandSource {
    NoCommand,   ///< no command yet (zero torques)
    Solution,    ///< this cycle's solution
    HeldCommand, ///< the last valid command, held after a failure
    SafeCommand  ///< gravity compensation and damping (FallbackPolicy)
};

const char* toString(CommandSource source);

} // namespace orca::optim
