#pragma once

#include <string>
#include <vector>

namespace orca::robot {

/// Directories searched for package://NAME/... URIs, in order:
/// ROS_PACKAGE_PATH entries, AMENT_PREFIX_PATH/share entries, then the robot
/// descriptions installed beside orca's own dependencies (the cmeel prefix
/// holding example-robot-data).
std::vector<std::string> packageSearchRoots();

/// Path of a package:// URI (or the argument itself when it is a plain
/// path, or file://). Throws orca::Error naming the roots searched when the
/// package cannot be found.
std::string resolvePackageUri(const std::string& uri);

} // namespace orca::robot
