#pragma once

#include <coal/collision_object.h>

#include <Eigen/Core>

#include <memory>
#include <string>

namespace orca::collision {

/// The shape itself when it is convex already (a sphere, a box, a capsule,
/// a cylinder, a convex polytope), the convex hull of a mesh otherwise, with
/// its bounding volume computed. `what` names it in the orca::Error thrown
/// for a shape Coal cannot take (a height field, an octree, an empty mesh).
std::shared_ptr<const coal::CollisionGeometry> convexShape(const std::shared_ptr<coal::CollisionGeometry>& shape,
                                                           const std::string& what);

/// The convex hull of a mesh file (STL, OBJ, DAE, ...: what Coal's loader
/// reads), scaled along its axes. Throws orca::Error naming the file.
std::shared_ptr<const coal::CollisionGeometry> meshHull(const std::string& path, const Eigen::Vector3d& scale);

} // namespace orca::collision
