"""Lighter display meshes for the HTML report's 3D view.

OCCT's tessellation at a fine deflection puts many more triangles on the flat and cylindrical
faces than their shape needs (a grid on every B-spline flank, fans on every plane).
:func:`simplify_mesh` collapses the edges whose removal moves the surface by at most a tolerance,
with manifold3d's ``Manifold.simplify`` (edge collapse, manifold and orientation kept). The exact
part files (STL, 3MF, STEP) never pass through here.
"""

from __future__ import annotations

import manifold3d
import numpy as np


def simplify_mesh(V: np.ndarray, F: np.ndarray, tolerance_mm: float) -> tuple[np.ndarray, np.ndarray]:
    """(V, F) with the edges collapsed that move the surface by at most ``tolerance_mm``.

    A mesh manifold3d does not take as a closed 2-manifold comes back as it went in (the view
    shows it unsimplified rather than torn).
    """
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F, dtype=np.int64)
    if tolerance_mm <= 0.0 or F.shape[0] == 0:
        return V, F
    solid = manifold3d.Manifold(manifold3d.Mesh(vert_properties=V.astype(np.float32), tri_verts=F.astype(np.uint32)))
    if solid.status() != manifold3d.Error.NoError or solid.is_empty():
        return V, F
    out = solid.simplify(float(tolerance_mm)).to_mesh()
    tris = np.asarray(out.tri_verts, dtype=np.int64)
    if tris.shape[0] == 0:
        return V, F
    return np.asarray(out.vert_properties, dtype=np.float64)[:, :3], tris
