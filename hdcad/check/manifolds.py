"""numpy (V, F) meshes ↔ manifold3d Manifolds (float64), and small helpers."""

from __future__ import annotations

import manifold3d
import numpy as np

from ..errors import KernelError


def to_manifold(V: np.ndarray, F: np.ndarray, what: str) -> manifold3d.Manifold:
    """A Manifold from a merged, outward-oriented triangle mesh (float64 positions).

    Raises:
        KernelError: the mesh is not an oriented 2-manifold (manifold3d's status names why).
    """
    mesh = manifold3d.Mesh64(
        vert_properties=np.ascontiguousarray(V, dtype=np.float64),
        tri_verts=np.ascontiguousarray(F, dtype=np.uint64),
    )
    solid = manifold3d.Manifold(mesh)
    status = solid.status()
    if status != manifold3d.Error.NoError:
        raise KernelError(f"converting the {what} mesh for the 3D check", "try a finer deflection", str(status))
    return solid


def rotate_z(solid: manifold3d.Manifold, angle_rad: float) -> manifold3d.Manifold:
    """Turned counter-clockwise by ``angle_rad`` about Z."""
    return solid.rotate((0.0, 0.0, float(np.degrees(angle_rad))))


def z_extent(solid: manifold3d.Manifold) -> tuple[float, float] | None:
    """(z_min, z_max) of a non-empty manifold, else None."""
    if solid.is_empty():
        return None
    box = solid.bounding_box()
    return float(box[2]), float(box[5])
