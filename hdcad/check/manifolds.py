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
        vert_properties=np.require(V, dtype=np.float64, requirements=["C", "W"]),
        tri_verts=np.require(F, dtype=np.uint64, requirements=["C", "W"]),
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


def slab_manifold(solid: manifold3d.Manifold, z0: float, z1: float) -> manifold3d.Manifold:
    """The part of ``solid`` between the planes z = z0 and z = z1."""
    return solid.trim_by_plane((0.0, 0.0, 1.0), z0).trim_by_plane((0.0, 0.0, -1.0), -z1)


def overlap_depth(solid: manifold3d.Manifold) -> float:
    """The largest estimated depth [mm] of the connected pieces of an overlap: 3·V/A per piece.

    A thin lens of depth d, width w and length L (the overlap of two curved surfaces pushed d into
    each other) has V ≈ (2/3)·w·d·L and a surface area A ≈ 2·w·L, so 3·V/A ≈ d; a compact blob
    gives a smaller but still positive figure (a cube of side a: a/2). 0 for an empty overlap.
    """
    if solid.is_empty():
        return 0.0
    depths = [3.0 * p.volume() / p.surface_area() for p in solid.decompose() if p.surface_area() > 0.0]
    return float(max(depths, default=0.0))
