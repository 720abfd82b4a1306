"""The report's display meshes: edge collapse within the tolerance, closed and oriented."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from hdcad.mesh.display import simplify_mesh
from hdcad.mesh.files import is_closed_oriented, mesh_volume


def fine_tube(sections: int = 512) -> tuple[np.ndarray, np.ndarray]:
    """A thick tube, r 20–24 mm, z −5…5 mm, with far more triangles than its shape needs."""
    ring = trimesh.creation.annulus(r_min=20.0, r_max=24.0, height=10.0, sections=sections)
    return np.asarray(ring.vertices, float), np.asarray(ring.faces, np.int64)


def surface_distance(P: np.ndarray) -> np.ndarray:
    """Distance of points in or on the tube (r 20–24, z −5…5) from its surface."""
    r = np.hypot(P[:, 0], P[:, 1])
    return np.min(np.abs(np.column_stack([r - 20.0, r - 24.0, P[:, 2] + 5.0, P[:, 2] - 5.0])), axis=1)


@pytest.mark.parametrize("tolerance", [0.01, 0.05])
def test_simplified_surface_stays_within_the_tolerance(tolerance):
    V, F = fine_tube()
    Vs, Fs = simplify_mesh(V, F, tolerance)
    assert Fs.shape[0] < 0.8 * F.shape[0]
    assert is_closed_oriented(Fs)
    # points all over the simplified triangles lie within the tolerance of the tube's surface (the
    # 512-gon's own chord error is 0.0015 mm) and no vertex moved off it
    rng = np.random.default_rng(1)
    w = rng.dirichlet(np.ones(3), size=(Fs.shape[0], 8))
    points = np.einsum("tkc,tcj->tkj", w, Vs[Fs]).reshape(-1, 3)
    assert surface_distance(points).max() <= tolerance + 0.0016
    assert surface_distance(Vs).max() < 0.0016
    assert mesh_volume(Vs, Fs) == pytest.approx(mesh_volume(V, F), rel=1e-3)


def test_a_mesh_that_is_not_closed_comes_back_unchanged():
    V, F = fine_tube(64)
    open_F = F[:-2]  # two triangles missing: a hole
    Vs, Fs = simplify_mesh(V, open_F, 0.05)
    assert Fs.shape == open_F.shape
    assert np.array_equal(Vs, V)


def test_zero_tolerance_is_the_identity():
    V, F = fine_tube(64)
    Vs, Fs = simplify_mesh(V, F, 0.0)
    assert np.array_equal(Vs, V) and np.array_equal(Fs, F)
