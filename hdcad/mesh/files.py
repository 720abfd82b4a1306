"""Writing triangle meshes (V, F numpy arrays) as binary STL and as 3MF packages.

The meshes come from :func:`hdcad.cad.tessellate.tessellate` (merged, outward-oriented); they
are serialised as they are (nothing is merged or repaired behind our back). Both writers are
plain numpy / zipfile (formerly trimesh's exporters: about 3× slower on the 450k-triangle ball
compound and the 200k-triangle printable set); trimesh still reads the files back.

PrusaSlicer's own files are here too: the settings text it keeps in a 3MF project
(``Metadata/Slic3r_PE.config``, the same ``; key = value`` comment lines as at the end of its
G-code), the per-object file ``Metadata/Slic3r_PE_model.config`` read back, and the summary block
at the end of its G-code (filament used, estimated time).

3MF follows the 3MF Core Specification (namespace ``.../core/2015/02``, unit millimetre): one
``<object>`` per mesh, one ``<build><item>`` per object with an optional affine ``transform``
(the spec's 4×3 row-vector matrix ``m00 m01 m02 m10 … m32``, i.e. ``x' = x·m00 + y·m10 + z·m20
+ m30``), optional ``<basematerials>`` referenced by ``pid``/``pindex`` and extra package files
(slicer metadata) stored next to the model.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
import zipfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import escape, quoteattr

import numpy as np
import trimesh

from ..errors import SpecError

_STL_RECORD = np.dtype([("normal", "<f4", (3,)), ("vertices", "<f4", (3, 3)), ("attr", "<u2")])

THREEMF_COMPRESSLEVEL = 1
"""Deflate level of the 3MF zip (1: about 20 % larger than trimesh's 5, several times faster)."""

MODEL_NAMESPACE = "http://schemas.microsoft.com/3dmanufacturing/core/2015/02"
"""XML namespace of the 3MF core model (3MF Core Specification, all 1.x versions)."""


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


def mesh_volume(V: np.ndarray, F: np.ndarray) -> float:
    """Signed volume [mm³] of a closed triangle mesh (divergence theorem)."""
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def is_closed_oriented(F: np.ndarray) -> bool:
    """Every directed edge once and its reverse once: a closed, consistently oriented mesh."""
    F = np.asarray(F, dtype=np.int64)
    a, b = F.reshape(-1), np.roll(F, -1, axis=1).reshape(-1)
    n = int(F.max()) + 1 if F.size else 1
    directed = np.sort(a * n + b)  # sorts, not np.unique: its hash path took 0.6 s on 2M edges
    if np.any(directed[1:] == directed[:-1]):  # an edge used twice in one direction
        return False
    return bool(np.array_equal(directed, np.sort(b * n + a)))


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


_RELS = (
    '<?xml version="1.0" encoding="UTF-8"?>\n'
    '<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">'
    '<Relationship Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel" '
    'Target="/3D/3dmodel.model" Id="rel0"/></Relationships>'
)
_ATTACHMENT_CONTENT_TYPES = {"config": "text/plain", "txt": "text/plain", "xml": "application/xml", "png": "image/png"}


def _content_types(extensions: set[str]) -> str:
    defaults = [
        ("rels", "application/vnd.openxmlformats-package.relationships+xml"),
        ("model", "application/vnd.ms-package.3dmanufacturing-3dmodel+xml"),
    ]
    defaults += [
        (ext, _ATTACHMENT_CONTENT_TYPES.get(ext, "application/octet-stream"))
        for ext in sorted(extensions - {"rels", "model"})
    ]
    body = "".join(f'<Default Extension="{ext}" ContentType="{kind}"/>' for ext, kind in defaults)
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f'<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">{body}</Types>'
    )


def _write_batches(handle, template: str, values: np.ndarray, batch: int = 8192) -> None:
    for i in range(0, values.shape[0], batch):
        chunk = values[i : i + batch]
        handle.write((template * chunk.shape[0]).format(*chunk.reshape(-1).tolist()).encode("ascii"))


@dataclass(frozen=True)
class MeshObject:
    """One 3MF ``<object>``: a named triangle mesh in its own frame.

    Attributes:
        name: object name shown by slicers.
        vertices: (n, 3) float [mm].
        faces: (m, 3) int, counter-clockwise seen from outside.
        transform: (3, 4) or (4, 4) affine map object → build frame (column vectors,
            ``p' = R p + t``), or None for the identity.
        material: index into the package's base materials, or None.
    """

    name: str
    vertices: np.ndarray
    faces: np.ndarray
    transform: np.ndarray | None = None
    material: int | None = None


@dataclass(frozen=True)
class BaseMaterial:
    """A ``<base>`` of the core spec's ``<basematerials>``: a material name and an sRGB colour."""

    name: str
    display_color: str = "#B0B0B0"


def transform_attribute(matrix: np.ndarray) -> str:
    """The 3MF ``transform`` string of an affine map ``p' = R p + t`` given as (3, 4) or (4, 4).

    The core spec stores the 4×3 matrix that multiplies row vectors, so its 12 numbers are R's
    columns followed by t.
    """
    m = np.asarray(matrix, dtype=np.float64)
    R, t = m[:3, :3], m[:3, 3]
    return " ".join(repr(float(x)) for x in (*R.T.reshape(-1), *t))


def write_3mf_package(
    path,
    objects: Sequence[MeshObject],
    *,
    base_materials: Sequence[BaseMaterial] = (),
    metadata: Mapping[str, str] | None = None,
    namespaces: Mapping[str, str] | None = None,
    attachments: Mapping[str, str | bytes] | None = None,
) -> Path:
    """Write a 3MF package: one object and one build item per mesh, plus extra files.

    Args:
        path: target file.
        objects: the meshes; object ids follow their order (after the base materials' id 1).
        base_materials: materials the objects may reference by index.
        metadata: model ``<metadata name=...>`` entries (names other than the spec's Title,
            Designer, ... need a prefix declared in ``namespaces``).
        namespaces: prefix → URI declared on ``<model>``.
        attachments: archive path (``Metadata/...``) → text or bytes, stored as they are.
    Returns:
        the path written.
    """
    path = Path(path)
    metadata = dict(metadata or {})
    namespaces = dict(namespaces or {})
    attachments = dict(attachments or {})
    first_id = 2 if base_materials else 1
    extensions = {name.rsplit(".", 1)[-1].lower() for name in attachments if "." in name}
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED, compresslevel=THREEMF_COMPRESSLEVEL) as z:
        z.writestr("[Content_Types].xml", _content_types(extensions))
        z.writestr("_rels/.rels", _RELS)
        with z.open("3D/3dmodel.model", "w", force_zip64=True) as f:
            declared = "".join(f" xmlns:{prefix}={quoteattr(uri)}" for prefix, uri in namespaces.items())
            f.write(
                f'<?xml version="1.0" encoding="UTF-8"?>\n<model unit="millimeter" xml:lang="en-US" '
                f'xmlns="{MODEL_NAMESPACE}"{declared}>'.encode()
            )
            for key, value in metadata.items():
                f.write(f"<metadata name={quoteattr(key)}>{escape(str(value))}</metadata>".encode())
            f.write(b"<resources>")
            if base_materials:
                f.write(b'<basematerials id="1">')
                for material in base_materials:
                    f.write(
                        f"<base name={quoteattr(material.name)} "
                        f"displaycolor={quoteattr(material.display_color)}/>".encode()
                    )
                f.write(b"</basematerials>")
            for k, obj in enumerate(objects, start=first_id):
                V = np.asarray(obj.vertices, dtype=np.float64)
                F = np.asarray(obj.faces, dtype=np.int64)
                prop = f' pid="1" pindex="{int(obj.material)}"' if obj.material is not None else ""
                f.write(
                    f'<object id="{k}" name={quoteattr(str(obj.name))} type="model"{prop}><mesh><vertices>'.encode()
                )
                _write_batches(f, '<vertex x="{!r}" y="{!r}" z="{!r}"/>', V)
                f.write(b"</vertices><triangles>")
                _write_batches(f, '<triangle v1="{}" v2="{}" v3="{}"/>', F)
                f.write(b"</triangles></mesh></object>")
            f.write(b"</resources><build>")
            for k, obj in enumerate(objects, start=first_id):
                placed = f' transform="{transform_attribute(obj.transform)}"' if obj.transform is not None else ""
                f.write(f'<item objectid="{k}" partnumber={quoteattr(str(obj.name))}{placed}/>'.encode())
            f.write(b"</build></model>")
        for name, content in attachments.items():
            z.writestr(name, content)
    return path


def write_3mf(path, meshes: dict[str, tuple[np.ndarray, np.ndarray]]) -> Path:
    """One 3MF holding every named mesh as its own object, in place (units: millimetres)."""
    return write_3mf_package(path, [MeshObject(str(name), V, F) for name, (V, F) in meshes.items()])


def read_3mf(path) -> dict[str, trimesh.Trimesh]:
    """The named meshes of a 3MF (as placed in the file)."""
    scene = trimesh.load_scene(Path(path), file_type="3mf")
    return dict(scene.geometry)


# ---- PrusaSlicer settings text ----

SettingValue = str | int | float | bool | Sequence[float]
"""A slicer setting as written: numbers, booleans (1/0), strings ("10%"), lists of numbers."""

PRINT_CONFIG_FILE = "Metadata/Slic3r_PE.config"
MODEL_CONFIG_FILE = "Metadata/Slic3r_PE_model.config"
MATERIAL_HINT_KEY = "hdcad_material_hint"
"""Object metadata key of the material hint in Slic3r_PE_model.config (PrusaSlicer skips it)."""

_KEY = re.compile(r"[A-Za-z][A-Za-z0-9_]{2,}\Z")


def format_setting(value: SettingValue) -> str:
    """A setting value as PrusaSlicer writes it: 1/0, integers, shortest floats, lists with commas."""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        v = float(value)
        return str(int(v)) if v.is_integer() else repr(v)
    if isinstance(value, str):
        return value
    return ",".join(format_setting(v) for v in value)


def config_line(key: str, value: SettingValue, where: str = "") -> str:
    """One ``; key = value`` line, checked to be one PrusaSlicer reads back.

    PrusaSlicer reads Slic3r_PE.config from the last line backwards and stops, silently, at the
    first line shorter than 10 characters, whose key is not a letter followed by ≥ 2 letters,
    digits or ``_``, or that is broken by a line feed; everything above it would be lost.

    Args:
        where: the key path named in errors (default ``print.settings.<key>``).
    Raises:
        SpecError: the line would not be read back.
    """
    where = where or f"print.settings.{key}"
    if not isinstance(key, str) or not _KEY.match(key):
        raise SpecError(
            "a setting key is a PrusaSlicer option name: a letter, then ≥ 2 letters, digits or '_'",
            key=where,
            value=key,
        )
    if isinstance(value, (float, np.floating)) and not math.isfinite(float(value)):
        raise SpecError("must be a finite number", key=where, value=value)
    text = format_setting(value)
    if "\n" in text or "\r" in text:
        raise SpecError(
            "a value must fit on one line (PrusaSlicer stops reading the 3MF settings at a line "
            "break); write line breaks as \\n",
            key=where,
            value=value,
        )
    line = f"; {key} = {text}"
    if len(line) < 10:
        raise SpecError(
            f"the line {line!r} is shorter than the 10 characters PrusaSlicer needs to read it", key=where, value=value
        )
    return line


def print_config_text(settings: Mapping[str, SettingValue], generator: str) -> str:
    """``Metadata/Slic3r_PE.config``: a header line, a blank line, ``; key = value`` sorted by key.

    The header is never read as a setting (PrusaSlicer's reader skips the first line).
    """
    lines = [config_line(k, settings[k]) for k in sorted(settings)]
    return f"; generated by {generator}\n\n" + "\n".join(lines) + "\n"


def parse_print_config(text: str) -> dict[str, str]:
    """``; key = value`` lines (Slic3r_PE.config or a G-code's settings block) → {key: value text}."""
    out = {}
    for line in text.splitlines():
        if not line.startswith("; "):
            continue
        if " = " in line:
            key, value = line[2:].split(" = ", 1)
        elif line.endswith(" ="):
            key, value = line[2:-2], ""
        else:
            continue
        if _KEY.match(key):
            out[key] = value
    return out


def bed_size(bed_shape: str) -> tuple[float, float]:
    """(x, y) extent [mm] of a PrusaSlicer ``bed_shape`` such as ``0x0,250x0,250x210,0x210``."""
    points = np.array([[float(c) for c in p.split("x")] for p in bed_shape.split(",")])
    return float(np.ptp(points[:, 0])), float(np.ptp(points[:, 1]))


# ---- a 3MF read back with its placements ----


@dataclass(frozen=True)
class PlacedObject:
    """A 3MF object as its build item places it.

    Attributes:
        name: object name.
        vertices: (n, 3) [mm], placed (the item's transform applied).
        faces: (m, 3).
        bounds: (2, 3) [mm], lowest and highest corner of the placed mesh.
        material_hint: the name of its base material in the core model, or "".
        settings: per-object overrides from Slic3r_PE_model.config (values as text).
    """

    name: str
    vertices: np.ndarray
    faces: np.ndarray
    bounds: np.ndarray
    material_hint: str
    settings: dict[str, str]

    @property
    def volume(self) -> float:
        """Enclosed volume [mm³] (divergence theorem)."""
        return mesh_volume(self.vertices, self.faces)


@dataclass(frozen=True)
class Plate:
    """A plate 3MF read back: objects by name, global PrusaSlicer settings, bed size [mm]."""

    objects: dict[str, PlacedObject]
    print_settings: dict[str, str]
    bed: tuple[float, float] | None


def _transform_matrix(text: str | None) -> np.ndarray:
    m = np.eye(4)
    if text:
        values = [float(v) for v in text.split()]
        m[:3, :3] = np.array(values[:9]).reshape(3, 3).T
        m[:3, 3] = values[9:12]
    return m


def read_plate_3mf(path) -> Plate:
    """Read a 3MF with its build placements and PrusaSlicer metadata (plain XML, no trimesh).

    Raises:
        SpecError: the file is not a 3MF with a ``3D/3dmodel.model``.
    """
    path = Path(path)
    ns = {"m": MODEL_NAMESPACE}
    try:
        with zipfile.ZipFile(path) as z:
            root = ET.fromstring(z.read("3D/3dmodel.model"))
            names = set(z.namelist())
            config = z.read(PRINT_CONFIG_FILE).decode() if PRINT_CONFIG_FILE in names else ""
            model_config = z.read(MODEL_CONFIG_FILE).decode() if MODEL_CONFIG_FILE in names else ""
    except (OSError, zipfile.BadZipFile, KeyError, ET.ParseError) as err:
        raise SpecError(
            f"not a readable 3MF ({err}); write it with hdcad.mesh.plate.write_plate_3mf", source=str(path)
        ) from None
    bases = {
        group.get("id", ""): [b.get("name", "") for b in group.iterfind("m:base", ns)]
        for group in root.iterfind("m:resources/m:basematerials", ns)
    }
    meshes = {}
    for obj in root.iterfind("m:resources/m:object", ns):
        V = np.array(
            [[float(v.get(c, "nan")) for c in "xyz"] for v in obj.iterfind("m:mesh/m:vertices/m:vertex", ns)],
            dtype=np.float64,
        )
        F = np.array(
            [
                [int(t.get(c, "-1")) for c in ("v1", "v2", "v3")]
                for t in obj.iterfind("m:mesh/m:triangles/m:triangle", ns)
            ],
            dtype=np.int64,
        )
        pid = obj.get("pid", "")
        hint = bases[pid][int(obj.get("pindex", "0"))] if pid in bases else ""
        meshes[obj.get("id", "")] = (obj.get("name", ""), V, F, hint)
    per_object: dict[str, dict[str, str]] = {}
    if model_config:
        for obj in ET.fromstring(model_config).iterfind("object"):
            per_object[obj.get("id", "")] = {
                m.get("key", ""): m.get("value", "")
                for m in obj.iterfind("metadata")
                if m.get("type") == "object" and m.get("key") not in ("name", MATERIAL_HINT_KEY)
            }
    objects = {}
    for item in root.iterfind("m:build/m:item", ns):
        oid = item.get("objectid", "")
        name, V, F, hint = meshes[oid]
        m = _transform_matrix(item.get("transform"))
        placed = V @ m[:3, :3].T + m[:3, 3]
        objects[name] = PlacedObject(
            name, placed, F, np.array([placed.min(axis=0), placed.max(axis=0)]), hint, per_object.get(oid, {})
        )
    settings = parse_print_config(config)
    return Plate(objects, settings, bed_size(settings["bed_shape"]) if "bed_shape" in settings else None)


# ---- PrusaSlicer's G-code summary ----

_TIME_PART = re.compile(r"(\d+)\s*([dhms])")
_SECONDS = {"d": 86400, "h": 3600, "m": 60, "s": 1}
GCODE_TAIL_BYTES = 400_000
"""The summary and settings block are read from this many bytes at the end of the G-code."""


def _duration_s(text: str) -> float:
    """``1d 2h 3m 4s`` → seconds."""
    parts = _TIME_PART.findall(text)
    if not parts:
        raise ValueError(f"no duration in {text!r}")
    return float(sum(int(n) * _SECONDS[unit] for n, unit in parts))


def _total(text: str) -> float:
    """A number, or the sum of a comma list (one value per extruder)."""
    return float(sum(float(v) for v in text.split(",") if v.strip()))


def gcode_summary(path) -> dict:
    """The summary PrusaSlicer writes at the end of a G-code, as numbers.

    Returns:
        ``filament_used_mm`` [mm], ``filament_used_cm3`` [cm³], ``filament_used_g`` [g] (None
        when the G-code has no such line), ``estimated_time_normal_s`` [s],
        ``estimated_time_silent_s`` [s] or None, ``layer_count`` (the ``total layers count``
        comment if present, else the number of ``;LAYER_CHANGE`` markers, else None) and
        ``config`` (its settings block, key → text).
    Raises:
        SpecError: the file has no PrusaSlicer summary (filament used, estimated time).
    """
    path = Path(path)
    data = path.read_bytes()
    tail = data[-GCODE_TAIL_BYTES:].decode("utf-8", errors="replace")
    fields: dict[str, str] = {}
    for line in tail.splitlines():
        if line.startswith("; ") and " = " in line:
            key, value = line[2:].split(" = ", 1)
            fields.setdefault(key.strip(), value.strip())
    try:
        summary: dict = {
            "filament_used_mm": _total(fields["filament used [mm]"]),
            "filament_used_cm3": _total(fields["filament used [cm3]"]),
            "filament_used_g": _total(fields["filament used [g]"]) if "filament used [g]" in fields else None,
            "estimated_time_normal_s": _duration_s(fields["estimated printing time (normal mode)"]),
        }
        silent = fields.get("estimated printing time (silent mode)")
        summary["estimated_time_silent_s"] = _duration_s(silent) if silent else None
    except (KeyError, ValueError) as err:
        raise SpecError(
            f"no PrusaSlicer G-code summary here (missing or unreadable: {err}); slice with PrusaSlicer ≥ 2.4",
            source=str(path),
        ) from None
    if "total layers count" in fields:
        summary["layer_count"] = int(fields["total layers count"])
    else:
        summary["layer_count"] = data.count(b"\n;LAYER_CHANGE") or None
    start, stop = "; prusaslicer_config = begin", "; prusaslicer_config = end"
    begin, end = tail.rfind(start), tail.rfind(stop)
    summary["config"] = parse_print_config(tail[begin + len(start) : end]) if 0 <= begin < end else {}
    return summary
