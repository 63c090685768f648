"""What MuJoCo refuses in a robot description that Pinocchio takes, and what
the simulation does instead.

Many descriptions hold things Pinocchio's model never reads (collision meshes
in COLLADA, a missing or oversized mesh file) or accepts as they are (a
dummy link's singular inertia, a massless link under a joint). MuJoCo's
compiler refuses them. ``make_compilable`` changes the spec so that it
compiles, as little as it can, and says each change in one sentence: the
dynamics stay those of the controller's model, to within the tiny inertias
given to links that had none.
"""

from __future__ import annotations

import struct
from pathlib import Path

import mujoco
import numpy as np

# The mesh formats MuJoCo decodes, and the face count its STL decoder takes.
_DECODABLE_MESHES = (".stl", ".obj", ".msh")
_STL_MAX_FACES = 200000
# What a link without mass or inertia gets: far below any real link.
_TINY_MASS, _TINY_INERTIA = 1e-6, 1e-9


def make_compilable(spec: mujoco.MjSpec) -> list[str]:
    """Changes ``spec`` so that MuJoCo compiles it; returns what was changed."""
    changes = _drop_unreadable_meshes(spec)
    changes += _make_inertias_physical(spec)
    changes += _weigh_massless_moving_bodies(spec)
    # A body's inertia is given explicitly (the URDF's <inertial>): a mesh's
    # own volume matters only to MuJoCo's mesh checks, which a thin shell
    # passes whatever its thickness.
    for mesh in spec.meshes:
        mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL
    return changes


def _mesh_problem(path: Path) -> str | None:
    if path.suffix.lower() not in _DECODABLE_MESHES:
        return f"a {path.suffix or 'extensionless'} file, which MuJoCo does not decode"
    if not path.is_file():
        return "not found"
    if path.suffix.lower() == ".stl":
        # A binary STL: an 80-byte header, the face count, 50 bytes per face.
        with path.open("rb") as stl:
            head = stl.read(84)
        faces = struct.unpack("<I", head[80:84])[0] if len(head) == 84 else 0
        if path.stat().st_size != 84 + 50 * faces:
            return "an ASCII STL, which MuJoCo does not decode"
        if not 1 <= faces <= _STL_MAX_FACES:
            return f"an STL of {faces} faces (MuJoCo takes 1 to {_STL_MAX_FACES})"
    return None


def _drop_unreadable_meshes(spec):
    changes = []
    for mesh in list(spec.meshes):
        problem = _mesh_problem(Path(mesh.file))
        if problem is None:
            continue
        geoms = [g for g in spec.geoms if g.type == mujoco.mjtGeom.mjGEOM_MESH and g.meshname == mesh.name]
        for geom in geoms:
            spec.delete(geom)
        spec.delete(mesh)
        changes.append(f"mesh '{Path(mesh.file).name}' left out ({problem}): {len(geoms)} geom(s) without shape")
    return changes


def _inertia_matrix(full):
    ixx, iyy, izz, ixy, ixz, iyz = full
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def _principal_inertia(body):
    """(moments, axes) of a body's rotational inertia, from its full matrix or,
    when the description gave it diagonal, its moments (axes None)."""
    full = np.asarray(body.fullinertia, dtype=float)
    if full.size == 6 and not np.isnan(full).any():
        return np.linalg.eigh(_inertia_matrix(full))
    return np.asarray(body.inertia, dtype=float), None


def _physical_moments(moments):
    """The principal moments if they are positive and satisfy the triangle
    inequality (each at most the sum of the others), else the nearest that do."""
    if moments.min() > 0.0 and (2.0 * moments <= moments.sum()).all():
        return moments
    margin = max(moments.max() * 1e-6, _TINY_INERTIA)  # what MuJoCo's own round-off needs
    fixed = np.maximum(moments, margin)
    for _ in range(3):
        for k in range(3):
            excess = fixed[k] - (fixed.sum() - fixed[k])
            if excess > -margin:
                fixed[(k + 1) % 3] += (excess + margin) / 2.0
                fixed[(k + 2) % 3] += (excess + margin) / 2.0
    return fixed


def _make_inertias_physical(spec):
    changes = []
    for body in spec.bodies:
        if body.name == "world" or body.mass <= 0.0:
            continue
        moments, axes = _principal_inertia(body)
        if not body.joints and not moments.any():
            continue  # a point mass welded to its parent, which MuJoCo fuses into it
        fixed = _physical_moments(moments)
        if np.array_equal(fixed, moments):
            continue
        if axes is None:
            body.inertia = fixed
        else:
            inertia = axes @ np.diag(fixed) @ axes.T
            body.fullinertia = [inertia[0, 0], inertia[1, 1], inertia[2, 2],
                                inertia[0, 1], inertia[0, 2], inertia[1, 2]]
        changes.append(
            f"body '{body.name}': principal inertia {np.array2string(moments, precision=3)} is not physical, "
            f"simulated as {np.array2string(fixed, precision=3)}")
    return changes


def _weigh_massless_moving_bodies(spec):
    changes = []
    for body in spec.bodies:
        if body.name == "world" or not body.joints or body.mass > mujoco.mjMINVAL:
            continue
        body.mass = _TINY_MASS
        body.fullinertia = [_TINY_INERTIA] * 3 + [0.0] * 3
        changes.append(f"body '{body.name}' moves but has no mass: simulated with {_TINY_MASS} kg")
    return changes
