#pragma once

#include <string>
#include <vector>

namespace orca::robot {

/// Checks, before the URDF parser sees it, that a description is well-formed
/// XML whose joints link its links into a tree: each link the child of at
/// most one joint, no chain of parents coming back to where it started.
/// Throws std::runtime_error saying what is wrong. (The parser would report
/// a loop too, but leaks the links it had built.)
void checkUrdfTree(const std::string& urdf_xml);

/// A joint's <mimic joint="leader" multiplier="m" offset="o"/>: its position
/// is m q_leader + o (m 1 and o 0 when not written).
struct UrdfMimic {
    std::string joint, leader;
    double multiplier = 1.0;
    double offset = 0.0;
};
/// The <mimic> tags of a well-formed description (checkUrdfTree first).
std::vector<UrdfMimic> readMimicTags(const std::string& urdf_xml);

} // namespace orca::robot
