"""Writing triangle meshes (V, F numpy arrays) as binary STL and as a 3MF of several objects.

The meshes come from :func:`hdcad.cad.tessellate.tessellate` (merged, outward-oriented); they
are serialised as they are (nothing is merged or repaired behind our back). Both writers are
plain numpy / zipfile (formerly trimesh's exporters: about 3× slower on the 450k-triangle ball
compound and the 200k-triangle printable set); trimesh still reads the files back.
"""

from __future__ import annotations

import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np
import trimesh

_STL_RECORD = np.dtype([("normal", "<f4", (3,)), ("vertices", "<f4", (3, 3)), ("attr", "<u2")])

THREEMF_COMPRESSLEVEL = 1
"""Deflate level of the 3MF zip (1: about 20 % larger than trimesh's 5, several times faster)."""


def face_normals(V: np.ndarray, F: np.ndarray) -> np.ndarray:
    """Unit normals of the triangles (zero for degenerate ones), float32."""
    tri = np.asarray(V, dtype=np.float64)[F].astype(np.float32)
    return _unit_normals(tri)


def _unit_normals(tri: np.ndarray) -> np.ndarray:
    u = tri[:, 1] - tri[:, 0]
    v = tri[:, 2] - tri[:, 0]
    n = np.empty_like(u)
    n[:, 0] = u[:, 1] * v[:, 2] - u[:, 2] * v[:, 1]
    n[:, 1] = u[:, 2] * v[:, 0] - u[:, 0] * v[:, 2]
    n[:, 2] = u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]
    length = np.sqrt(np.einsum("ij,ij->i", n, n))[:, None]
    return np.divide(n, length, out=np.zeros_like(n), where=length > 0.0)


def write_stl(path, V: np.ndarray, F: np.ndarray) -> Path:
    """Binary STL of one mesh."""
    path = Path(path)
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F, dtype=np.int64)
    records = np.zeros(F.shape[0], dtype=_STL_RECORD)
    records["vertices"] = V[F]
    records["normal"] = _unit_normals(records["vertices"])
    header = b"hdcad binary STL".ljust(80, b" ")
    with open(path, "wb") as handle:
        handle.write(header)
        handle.write(np.uint32(F.shape[0]).tobytes())
        handle.write(records.tobytes())
    return path


_MODEL_NS = "http://schemas.microsoft.com/3dmanufacturing/core/2015/02"
_CONTENT_TYPES = (
    '<?xml version="1.0" encoding="UTF-8"?>\n'
    '<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">'
    '<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>'
    '<Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>'
    "</Types>"
)
_RELS = (
    '<?xml version="1.0" encoding="UTF-8"?>\n'
    '<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">'
    '<Relationship Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel" '
    'Target="/3D/3dmodel.model" Id="rel0"/></Relationships>'
)


def _write_batches(handle, template: str, values: np.ndarray, columns: int, batch: int = 8192) -> None:
    for i in range(0, values.shape[0], batch):
        chunk = values[i:i + batch]
        handle.write((template * chunk.shape[0]).format(*chunk.reshape(-1).tolist()).encode("ascii"))


def write_3mf(path, meshes: dict[str, tuple[np.ndarray, np.ndarray]]) -> Path:
    """One 3MF holding every named mesh as its own object, in place (units: millimetres)."""
    path = Path(path)
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED, compresslevel=THREEMF_COMPRESSLEVEL) as z:
        z.writestr("[Content_Types].xml", _CONTENT_TYPES)
        z.writestr("_rels/.rels", _RELS)
        with z.open("3D/3dmodel.model", "w", force_zip64=True) as f:
            f.write(f'<?xml version="1.0" encoding="UTF-8"?>\n<model unit="millimeter" xml:lang="en-US" '
                    f'xmlns="{_MODEL_NS}"><resources>'.encode())
            for k, (name, (V, F)) in enumerate(meshes.items(), start=1):
                V = np.asarray(V, dtype=np.float64)
                F = np.asarray(F, dtype=np.int64)
                f.write(f'<object id="{k}" name={quoteattr(str(name))} type="model"><mesh><vertices>'.encode())
                _write_batches(f, '<vertex x="{!r}" y="{!r}" z="{!r}"/>', V, 3)
                f.write(b"</vertices><triangles>")
                _write_batches(f, '<triangle v1="{}" v2="{}" v3="{}"/>', F, 3)
                f.write(b"</triangles></mesh></object>")
            f.write(b"</resources><build>")
            for k, name in enumerate(meshes, start=1):
                f.write(f'<item objectid="{k}" partnumber={quoteattr(str(name))}/>'.encode())
            f.write(b"</build></model>")
    return path


def read_3mf(path) -> dict[str, trimesh.Trimesh]:
    """The named meshes of a 3MF (as placed in the file)."""
    scene = trimesh.load(Path(path), file_type="3mf", force="scene")
    return dict(scene.geometry)
