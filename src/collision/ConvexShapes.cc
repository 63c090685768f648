#include "collision/ConvexShapes.h"

#include <orca/common/Error.h>

#include <coal/BVH/BVH_model.h>
#include <coal/mesh_loader/loader.h>
#include <coal/shape/convex.h>

namespace orca::collision {

std::shared_ptr<const coal::CollisionGeometry> convexShape(const std::shared_ptr<coal::CollisionGeometry>& shape,
                                                           const std::string& what)
{
    if (shape->getObjectType() == coal::OT_GEOM) {
        shape->computeLocalAABB();
        return shape;
    }
    auto* mesh = dynamic_cast<coal::BVHModelBase*>(shape.get());
    if (shape->getObjectType() != coal::OT_BVH || !mesh || mesh->num_vertices < 4)
        throw Error(what + " is neither a primitive shape nor a mesh of 4 or more vertices: expected one of them");
    // Qhull's "Qt": a hull of triangles, kept with the hull's points. (The
    // call returns whether every vertex is on the hull: false for a mesh
    // that was not convex, which is no failure.)
    mesh->buildConvexHull(true, "Qt");
    if (!mesh->convex)
        throw Error(what + ": the convex hull of its mesh cannot be built (a flat or degenerate mesh?)");
    std::shared_ptr<coal::CollisionGeometry> hull = mesh->convex;
    hull->computeLocalAABB();
    return hull;
}

std::shared_ptr<const coal::CollisionGeometry> meshHull(const std::string& path, const Eigen::Vector3d& scale)
{
    coal::BVHModelPtr_t mesh;
    try {
        mesh = coal::MeshLoader().load(path, scale);
    } catch (const std::exception& e) {
        throw Error("cannot read the mesh '" + path + "': " + e.what());
    }
    if (!mesh)
        throw Error("cannot read the mesh '" + path + "'");
    return convexShape(mesh, "the mesh '" + path + "'");
}

} // namespace orca::collision
