#pragma once

namespace orca::robot {

/// Whether the robot's root is bolted to the world or free to move
/// (a 6-D unactuated floating base).
enum class BaseType { Fixed, Floating };

} // namespace orca::robot
