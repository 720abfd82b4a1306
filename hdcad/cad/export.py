"""Files of the built parts: STEP per part, the assembly STEP, STL per part, one 3MF.

The writers write into the folder they are given; the pipeline gives them a staging folder that
replaces the output folder only when every file is written (:func:`hdcad.fileio.staged_folder`).

Meshes come from :func:`hdcad.cad.tessellate.tessellate` (absolute deflection). The toothed
parts are meshed at the requested deflection (they feed the interference checks); the other parts
at ``deflection × MESH_DEFLECTION_SCALE[name]``: the races, cam and cage 2× coarser (their
swept groove surfaces otherwise give 150k triangles per race; inner race +0.07 % at 2.5×); the
pipeline meshes bought parts (the balls) at a deflection fit for their own size.
"""

from __future__ import annotations

from pathlib import Path

import build123d as bd
import numpy as np

from ..errors import KernelError
from .assembly import assembly
from .tessellate import DEFAULT_ANGULAR_DEFLECTION, mesh_volume, tessellate

MESH_DEFLECTION_SCALE = {
    "wave_generator_cam": 2.0,
    "wave_generator_retainer": 2.0,
    "bearing_outer_race": 2.0,
    "bearing_inner_race": 2.0,
    "bearing_cage": 2.0,
}
"""Linear deflection of a part / the requested deflection (1 for parts not listed)."""


def part_deflection(name: str, deflection: float) -> float:
    return deflection * MESH_DEFLECTION_SCALE.get(name, 1.0)


def write_step(shape: bd.Shape, path) -> Path:
    path = Path(path)
    ok = bd.export_step(shape, str(path), write_pcurves=False)
    if not ok or not path.exists():
        raise KernelError(f"writing {path.name}", "check disk space and permissions", "STEPControl_Writer failed")
    return path


def write_step_files(
    parts: dict[str, bd.Shape],
    folder,
    assembly_parts: dict[str, bd.Shape] | None = None,
) -> dict[str, Path]:
    """One ``<part>.step`` per part and ``assembly.step`` (named, coloured children) in ``folder``.

    Args:
        parts: the parts as manufactured.
        assembly_parts: the parts for ``assembly.step`` (default: ``parts``).
    Returns:
        {file name: path}.
    Raises:
        KernelError: a writer failed.
    """
    folder = Path(folder)
    written = {}
    for name, shape in parts.items():
        written[f"{name}.step"] = write_step(shape, folder / f"{name}.step")
    written["assembly.step"] = write_step(assembly(assembly_parts or parts), folder / "assembly.step")
    return written


def _deflection_of(name: str, deflection: float | dict[str, float]) -> float:
    return deflection[name] if isinstance(deflection, dict) else part_deflection(name, deflection)


def mesh_parts(
    parts: dict[str, bd.Shape],
    deflection: float | dict[str, float],
    angular_deflection: float = DEFAULT_ANGULAR_DEFLECTION,
    lofted=frozenset(),
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Meshes of the parts at an absolute deflection (one value, or one per part name).

    ``lofted``: names of parts with lofted tooth faces (see :func:`hdcad.cad.tessellate.tessellate`).

    Returns:
        {part: (V, F)}.
    """
    meshes = {}
    for name, shape in parts.items():
        meshes[name] = tessellate(shape, _deflection_of(name, deflection), angular_deflection, lofted=name in lofted)
    return meshes


def tessellate_parts(
    parts: dict[str, bd.Shape],
    deflection: float | dict[str, float],
    angular_deflection: float = DEFAULT_ANGULAR_DEFLECTION,
    lofted=frozenset(),
) -> tuple[dict[str, tuple[np.ndarray, np.ndarray]], dict[str, dict]]:
    """:func:`mesh_parts` and the facts of each mesh for the report (the B-rep volume costs up to
    half a second on a lofted flexspline: callers that only need the meshes call :func:`mesh_parts`).

    Returns:
        ({part: (V, F)}, {part: facts}) with triangles, deflection, mesh and B-rep volume per part.
    """
    meshes = mesh_parts(parts, deflection, angular_deflection, lofted)
    info = {}
    for name, (V, F) in meshes.items():
        info[name] = {
            "triangles": int(F.shape[0]),
            "deflection_mm": _deflection_of(name, deflection),
            "mesh_volume_mm3": mesh_volume(V, F),
            "brep_volume_mm3": float(parts[name].volume),
        }
    return meshes, info
