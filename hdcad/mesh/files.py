"""Writing triangle meshes (V, F numpy arrays) as binary STL and as a 3MF of several objects.

The meshes come from :func:`hdcad.cad.tessellate.tessellate` (merged, outward-oriented); trimesh
only serialises them (``process=False``: nothing is merged or repaired behind our back).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh


def write_stl(path, V: np.ndarray, F: np.ndarray) -> Path:
    """Binary STL of one mesh."""
    path = Path(path)
    trimesh.Trimesh(vertices=V, faces=F, process=False).export(path, file_type="stl")
    return path


def write_3mf(path, meshes: dict[str, tuple[np.ndarray, np.ndarray]]) -> Path:
    """One 3MF holding every named mesh as its own object, in place (units: millimetres)."""
    path = Path(path)
    scene = trimesh.Scene()
    for name, (V, F) in meshes.items():
        scene.add_geometry(trimesh.Trimesh(vertices=V, faces=F, process=False), geom_name=name, node_name=name)
    data = trimesh.exchange.threemf.export_3MF(scene)
    path.write_bytes(data)
    return path


def read_3mf(path) -> dict[str, trimesh.Trimesh]:
    """The named meshes of a 3MF (as placed in the file)."""
    scene = trimesh.load(Path(path), file_type="3mf", force="scene")
    return dict(scene.geometry)
