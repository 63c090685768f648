#pragma once

#include <string>
#include <vector>

namespace orca::robot {

/// A joint's <mimic joint="leader" multiplier="m" offset="o"/>: its position
/// is m q_leader + o (m 1 and o 0 when not written).
struct UrdfMimic {
    std::string joint, leader;
    double multiplier = 1.0;
    double offset = 0.0;
};

/// Checks, before the URDF parser sees it, that a description is well-formed
/// XML whose joints link its links into a tree: each link the child of at
/// most one joint, no chain of parents coming back to where it started.
/// Throws std::runtime_error saying what is wrong. (The parser would report
/// a loop too, but leaks the links it had built.) Returns, read in the same
/// pass, its <mimic> tags, which Pinocchio's model is built without.
std::vector<UrdfMimic> readUrdfTree(const std::string& urdf_xml);

} // namespace orca::robot
