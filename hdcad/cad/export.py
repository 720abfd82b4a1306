"""Files of the built parts: STEP per part, the assembly STEP, STL per part, one 3MF.

Atomic writing: everything is written into a fresh temporary directory next to the target and
only moved into place (``os.replace`` per file, or one rename when the target does not exist yet)
once every file has been written; a failure leaves no partial files in the target.

Meshes come from :func:`hdcad.cad.tessellate.tessellate` (absolute deflection). The toothed
parts are meshed at the requested deflection (they feed the interference checks); the other parts
at ``deflection × MESH_DEFLECTION_SCALE[name]``: the races, cam and cage 2× coarser (their
swept groove surfaces otherwise give 150k triangles per race; inner race +0.07 % at 2.5×) and
the balls 0.55× finer (a sphere's inscribed mesh loses volume: 0.13 % at 2 µm, 0.07 % at 1.1 µm).
"""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from pathlib import Path

import build123d as bd

from ..errors import KernelError
from ..mesh.files import write_3mf, write_stl
from .assembly import PRINTABLE_PARTS, assembly
from .tessellate import DEFAULT_ANGULAR_DEFLECTION, DEFAULT_DEFLECTION, mesh_volume, tessellate

MESH_DEFLECTION_SCALE = {
    "wave_generator_cam": 2.0,
    "bearing_outer_race": 2.0,
    "bearing_inner_race": 2.0,
    "bearing_cage": 2.0,
    "bearing_balls": 0.55,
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


def export_all(parts: dict[str, bd.Shape], out_dir, deflection: float = DEFAULT_DEFLECTION,
               angular_deflection: float = DEFAULT_ANGULAR_DEFLECTION, *, printable=PRINTABLE_PARTS,
               stl: bool = True, step: bool = True, report: dict | None = None) -> dict[str, Path]:
    """Write every file; return {file name: final path}.

    Files: ``<part>.step`` each, ``assembly.step`` (named coloured children), ``<part>.stl`` each
    (if ``stl``), ``printable.3mf`` (the ``printable`` parts present).

    Args:
        parts: from :func:`hdcad.cad.assembly.build_parts`.
        out_dir: target directory (created if missing).
        deflection: absolute linear mesh deflection [mm].
        angular_deflection: [rad].
        report: if a dict, receives seconds per step and per-part mesh facts
            (triangles, mesh volume, B-rep volume).
    Raises:
        KernelError: a writer failed; the target is left untouched.
    """
    out_dir = Path(out_dir)
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.tmp-", dir=out_dir.parent))
    seconds, meshes_info, written = {}, {}, {}
    try:
        t0 = time.perf_counter()
        if step:
            for name, shape in parts.items():
                written[f"{name}.step"] = write_step(shape, tmp / f"{name}.step")
            write_step(assembly(parts), tmp / "assembly.step")
            written["assembly.step"] = tmp / "assembly.step"
        seconds["step"] = time.perf_counter() - t0
        meshes = {}
        if stl or printable:
            t0 = time.perf_counter()
            for name, shape in parts.items():
                if not stl and name not in printable:
                    continue
                lin = part_deflection(name, deflection)
                V, F = tessellate(shape, lin, angular_deflection)
                meshes[name] = (V, F)
                meshes_info[name] = {"triangles": int(F.shape[0]), "deflection": lin,
                                     "mesh_volume": mesh_volume(V, F), "brep_volume": float(shape.volume)}
            seconds["tessellate"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        if stl:
            for name, (V, F) in meshes.items():
                written[f"{name}.stl"] = write_stl(tmp / f"{name}.stl", V, F)
        chosen = {name: meshes[name] for name in printable if name in meshes}
        if chosen:
            written["printable.3mf"] = write_3mf(tmp / "printable.3mf", chosen)
        seconds["mesh_files"] = time.perf_counter() - t0
        # everything is written: move into place
        if not out_dir.exists():
            os.replace(tmp, out_dir)
            final = {key: out_dir / path.name for key, path in written.items()}
        else:
            final = {}
            for key, path in written.items():
                os.replace(path, out_dir / path.name)
                final[key] = out_dir / path.name
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    if report is not None:
        report["seconds"] = seconds
        report["meshes"] = meshes_info
    return final
