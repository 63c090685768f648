#pragma once

#include <string>

namespace orca::robot {

/// Checks, before the URDF parser sees it, that a description is well-formed
/// XML whose joints link its links into a tree: each link the child of at
/// most one joint, no chain of parents coming back to where it started.
/// Throws std::runtime_error saying what is wrong. (The parser would report
/// a loop too, but leaks the links it had built.)
void checkUrdfTree(const std::string& urdf_xml);

} // namespace orca::robot
