"""Meshes from the B-rep are closed: vertex merging, bitwise and within a femtometre-scale distance."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from hdcad.cad.tessellate import MERGE_DISTANCE, is_closed_oriented, merge_close, merge_exact, tessellate

TEMPLATES = Path(__file__).parent.parent / "templates"


def split_tetrahedron(noise: float) -> tuple[np.ndarray, np.ndarray]:
    """A tetrahedron whose four faces carry their own vertex copies, one copy moved by ``noise``
    (as a located face's nodes can miss the shared edge's)."""
    corners = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    faces = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
    V = np.concatenate([corners[list(f)] for f in faces])
    V[4] += noise  # face 1's copy of corner 0
    F = np.arange(12).reshape(4, 3)
    return V, F


def test_nearly_equal_vertices_are_merged_and_close_the_mesh():
    V, F = split_tetrahedron(3.6e-15)
    _, F1 = merge_exact(V, F)
    assert not is_closed_oriented(F1)  # bitwise merging leaves face 1 apart at one corner
    V2, F2 = merge_close(*merge_exact(V, F), MERGE_DISTANCE)
    assert is_closed_oriented(F2)
    assert np.unique(F2).size == 4


def test_vertices_a_micrometre_apart_stay_apart():
    V, F = split_tetrahedron(1e-6)
    _, F2 = merge_close(*merge_exact(V, F), MERGE_DISTANCE)
    assert not is_closed_oriented(F2)
    assert np.unique(F2).size == 5


@pytest.mark.cad
def test_the_elliptical_inner_race_of_a_template_meshes_closed():
    """cup-17-120's mounted inner race at its export deflection: its end face's nodes missed the
    shared edges by 3.6e-15 mm, and ``hdcad build --check`` stopped at the 3D check."""
    from hdcad.cad.wave_generator import bearing_parts
    from hdcad.pipeline import design_drive, export_deflections

    design = design_drive(TEMPLATES / "cup-17-120.yaml")
    dims = design.dimensions
    z_mid = dims.cup.cup_length - 0.5 * dims.cup.face_width  # as hdcad build places the bearing
    race = bearing_parts(design.wg_curve, dims.bearing.outer_diameter, dims.bearing, z_mid, balls=False)[
        "bearing_inner_race"
    ]
    lin = export_deflections(design, ["bearing_inner_race"])["bearing_inner_race"]
    V, F = tessellate(race, lin, math.radians(design.spec.mesh.angular_deflection_deg))
    assert is_closed_oriented(F)
    from hdcad.check.manifolds import to_manifold

    solid = to_manifold(V, F, "inner race")
    assert solid.volume() == pytest.approx(race.volume, rel=1e-3)
