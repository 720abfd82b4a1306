"""The self-contained HTML report of a drive: the assembly in 3D, its motion, charts and tables.

One file that opens offline from ``file://`` and makes no network request: the viewer library
(three.js, vendored under ``vendor/three`` with its MIT licence), the viewer script
(``viewer.js``), its style (``viewer.css``), the geometry and the report data are all inside it.

Layout of the file:

- ``<script type="application/json" id="hdcad-manifest">``: parts, animation, charts (JSON);
- ``<script type="application/octet-stream" id="hdcad-geometry">``: one binary buffer, gzip
  then base64, holding every part's vertices (Float32, mm) and triangles (Uint16 when the part
  has at most 65,536 vertices, else Uint32) and the animation frames, each array as byte planes
  (all first bytes, then all second bytes, …: it gzips better);
- ``<script type="application/json" id="hdcad-report">``: report.json as given;
- three.js as gzip + base64 blocks; ``viewer.js`` (a classic script) decodes them into ``blob:``
  modules (a page from ``file://`` may not import modules by path) and builds the scene;
- the tables and links are plain HTML written here; every value that comes from report.json
  carries ``data-key="<dotted path into report.json>"`` (list items by index: ``a.b.0``).

Animation frames are stored compactly: only the vertices that move and the coordinates that
change (the FS warp keeps z), as Int16 multiples of one step per animation,
``step = max |frame − rest| / 32767`` [mm] (0.08 µm for the paper design's full WG turn), so a
stored frame is within step/2 of the given one; each frame as its difference from the previous
one (small numbers, which gzip well). The viewer interpolates linearly between
frames; the play button runs φ over 0-360° and starts again at 0°. (After one WG turn the FS
teeth take the same places again, each moved on by Zr − Zf pitches, so the tooth ring loops
seamlessly; parts of the FS without tooth symmetry, such as the hub's bolt circle, step back by
the output's turn of 360°/ratio.)

A ``<meta>`` Content-Security-Policy allows only inline scripts and styles, ``blob:`` modules
and ``data:``/``blob:`` images, so the browser itself refuses any network request.
"""

from __future__ import annotations

import base64
import functools
import gzip
import html
import json
import math
import re
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from ..design.names import TOOTHED_PARTS
from ..design.names import WAVE_GENERATOR_PARTS as DRIVE_WG_PARTS
from ..errors import SpecError
from ..fileio import write_text_atomic

THREE_VERSION = "0.187.0"
"""three.js version in ``vendor/three`` (see vendor/README.md)."""

FORMAT = "hdcad-report-html-1"
"""Version of the embedded data layout (the manifest's ``format``)."""

INT16_MAX = 32767

GROUP_ORDER = ("flexspline", "circular_spline", "wave_generator")
"""Groups in the order the exploded view stacks them along +Z (others follow in order of appearance)."""

CSP = (
    "default-src 'none'; script-src 'unsafe-inline' blob:; style-src 'unsafe-inline'; "
    "img-src data: blob:; connect-src 'none'; base-uri 'none'; form-action 'none'"
)
"""Content-Security-Policy of the page: nothing may be loaded from anywhere but the file itself."""

_VENDOR_FILES = {
    "three-core": "vendor/three/three.core.js",
    "three-module": "vendor/three/three.module.js",
    "three-orbit": "vendor/three/addons/controls/OrbitControls.js",
}


# ---- inputs ----


@dataclass(frozen=True, eq=False)
class DisplayMesh:
    """One part as the viewer shows it.

    Args:
        name: identifier (``flexspline``, ``bearing_balls``, …): letters, digits, ``_`` and ``-``.
        label: what the part toggle says ("Flexspline").
        colour_rgb: (r, g, b), each 0-1 (sRGB), e.g. :data:`hdcad.cad.assembly.PART_COLOURS`.
        vertices: (n, 3) float [mm], in the CS frame at WG angle 0.
        faces: (m, 3) int, indices into ``vertices``, counter-clockwise seen from outside.
        group: parts of a group move together: ``flexspline``, ``circular_spline`` (static) and
            ``wave_generator`` (cam, races, balls, cage: turned by −φ about Z at WG angle φ).
        motion_vertices, motion_faces: optional coarser mesh of the same part, drawn while the
            view moves (play, orbit, sliders) and replaced by the full one when it stops; both or
            neither.
    Raises:
        SpecError: wrong shapes, non-finite vertices, face indices out of range, colour outside 0-1.
    """

    name: str
    label: str
    colour_rgb: tuple[float, float, float]
    vertices: np.ndarray
    faces: np.ndarray
    group: str
    motion_vertices: np.ndarray | None = None
    motion_faces: np.ndarray | None = None

    def __post_init__(self) -> None:
        where = f"meshes[{self.name}]"
        V, F = _checked_mesh(self.vertices, self.faces, where, "")
        object.__setattr__(self, "vertices", V)
        object.__setattr__(self, "faces", F)
        if (self.motion_vertices is None) != (self.motion_faces is None):
            raise SpecError(
                "give motion_vertices and motion_faces together, or neither",
                key=f"{where}.motion_faces" if self.motion_faces is None else f"{where}.motion_vertices",
                value=None,
            )
        if self.motion_vertices is not None:
            Vm, Fm = _checked_mesh(self.motion_vertices, self.motion_faces, where, "motion_")
            object.__setattr__(self, "motion_vertices", Vm)
            object.__setattr__(self, "motion_faces", Fm)
        if not re.fullmatch(r"[A-Za-z0-9_-]+", self.name or ""):
            raise SpecError(
                "a part name is letters, digits, '_' and '-'; rename the part", key=f"{where}.name", value=self.name
            )
        if not re.fullmatch(r"[A-Za-z0-9_-]+", self.group or ""):
            raise SpecError(
                "a group name is letters, digits, '_' and '-' (flexspline, circular_spline, wave_generator)",
                key=f"{where}.group",
                value=self.group,
            )
        rgb = tuple(float(c) for c in self.colour_rgb)
        if len(rgb) != 3 or not all(0.0 <= c <= 1.0 for c in rgb):
            raise SpecError("colour_rgb is three numbers in 0..1", key=f"{where}.colour_rgb", value=self.colour_rgb)
        object.__setattr__(self, "colour_rgb", rgb)


def _checked_mesh(vertices, faces, where: str, prefix: str) -> tuple[np.ndarray, np.ndarray]:
    """(V float, F int64) of a display mesh, or SpecError naming ``where.<prefix>vertices|faces``."""
    V = np.asarray(vertices, dtype=float)
    F = np.asarray(faces)
    vkey, fkey = f"{where}.{prefix}vertices", f"{where}.{prefix}faces"
    if V.ndim != 2 or V.shape[1] != 3 or V.shape[0] == 0:
        raise SpecError("vertices must be a non-empty (n, 3) array [mm]", key=vkey, value=V.shape)
    if not np.all(np.isfinite(V)):
        raise SpecError("vertices must be finite; mesh the part again", key=vkey, value="non-finite")
    if F.ndim != 2 or F.shape[1] != 3 or F.shape[0] == 0 or not np.issubdtype(F.dtype, np.integer):
        raise SpecError("faces must be a non-empty (m, 3) integer array", key=fkey, value=F.shape)
    if F.min() < 0 or F.max() >= V.shape[0]:
        raise SpecError(
            f"face indices must lie in 0..{V.shape[0] - 1}",
            key=fkey,
            value=(int(F.min()), int(F.max())),
        )
    return V, F.astype(np.int64, copy=False)


@dataclass(frozen=True, eq=False)
class Animation:
    """Precomputed positions of one part's vertices over WG angles.

    Args:
        part: the :class:`DisplayMesh` name the frames belong to (same vertices, same order).
        wg_angle_deg: (k,) WG angles φ [deg], strictly increasing, within 0..360, k ≥ 2.
        vertices: (k, n, 3) float [mm], the part's vertices at each φ in the CS frame (for the FS:
            :class:`hdcad.check.deform3d.FsVertexMap`, the warp of the 3D check).
        motion_vertices: (k, n_motion, 3), the same frames of the part's motion mesh
            (:class:`DisplayMesh` ``motion_vertices``); required when the part has one.
    Raises:
        SpecError: wrong shapes, angles not increasing or outside 0..360, non-finite values.
    """

    part: str
    wg_angle_deg: np.ndarray
    vertices: np.ndarray
    frames_note: str = field(default="")
    """Optional sentence the viewer shows under the WG slider (what the frames are)."""
    interpolation_error_mm: float | None = None
    """Largest distance [mm] of the linear interpolation halfway between frames from the true
    warp (:func:`animation_from_warp` measures it); shown under the WG slider."""
    motion_vertices: np.ndarray | None = None

    def __post_init__(self) -> None:
        a = np.asarray(self.wg_angle_deg, dtype=float).reshape(-1)
        where = f"animation[{self.part}]"
        if a.size < 2 or not np.all(np.isfinite(a)) or np.any(np.diff(a) <= 0.0):
            raise SpecError(
                "wg_angle_deg must hold at least 2 strictly increasing angles",
                key=f"{where}.wg_angle_deg",
                value=a.tolist()[:4],
            )
        if a[0] < -1e-9 or a[-1] > 360.0 + 1e-9:
            raise SpecError(
                "WG angles lie within one turn, 0..360 deg",
                key=f"{where}.wg_angle_deg",
                value=(float(a[0]), float(a[-1])),
            )
        object.__setattr__(self, "wg_angle_deg", a)
        object.__setattr__(self, "vertices", _checked_frames(self.vertices, a.size, f"{where}.vertices"))
        if self.motion_vertices is not None:
            M = _checked_frames(self.motion_vertices, a.size, f"{where}.motion_vertices")
            object.__setattr__(self, "motion_vertices", M)


def _checked_frames(frames, k: int, key: str) -> np.ndarray:
    """(k, n, 3) float frames, or SpecError naming ``key``."""
    V = np.asarray(frames, dtype=float)
    name = key.rsplit(".", 1)[-1]
    if V.ndim != 3 or V.shape[0] != k or V.shape[2] != 3:
        raise SpecError(f"{name} must be (k, n, 3) with k = {k} angles", key=key, value=V.shape)
    if not np.all(np.isfinite(V)):
        raise SpecError("frames must be finite", key=key, value="non-finite")
    return V


class Chart(NamedTuple):
    """A line chart: ``series`` is [(name, xs, ys)]; None/NaN in ys leaves a gap.

    ``wg_cursor``: draw the viewer's WG angle as a vertical line (None: when ``x_label`` starts
    with "WG angle" and is in degrees).
    """

    title: str
    x_label: str
    y_label: str
    series: Sequence[tuple[str, Sequence[float], Sequence[float | None]]]
    wg_cursor: bool | None = None


class TableRow(NamedTuple):
    """label, value, unit, report_key (dotted path into report.json, or "" for none).

    With a report_key the value must equal report.json's (None: take it from there).
    """

    label: str
    value: Any
    unit: str = ""
    report_key: str = ""


class FileLink(NamedTuple):
    """file name, relative link, what it is for."""

    name: str
    link: str
    purpose: str


# ---- building inputs ----


def animation_from_warp(
    part: str,
    warp: Callable[[float], np.ndarray],
    wg_angle_deg: Iterable[float],
    frames_note: str = "",
    motion_warp: Callable[[float], np.ndarray] | None = None,
) -> Animation:
    """Frames of a part from a warp ``φ [rad] → (n, 3) vertices [mm]`` (e.g. a FsVertexMap), and
    of its motion mesh from ``motion_warp`` (the same map of the motion mesh's vertices).

    The warp is also evaluated halfway between consecutive frames, to measure how far the
    viewer's linear interpolation strays from it (``interpolation_error_mm``).
    """
    angles = np.asarray(list(wg_angle_deg), dtype=float)
    frames = np.stack([np.asarray(warp(math.radians(a)), dtype=float) for a in angles])
    error = 0.0
    for j in range(angles.size - 1):
        mid = np.asarray(warp(math.radians(0.5 * (angles[j] + angles[j + 1]))), dtype=float)
        error = max(error, float(np.linalg.norm(0.5 * (frames[j] + frames[j + 1]) - mid, axis=1).max()))
    motion = None
    if motion_warp is not None:
        motion = np.stack([np.asarray(motion_warp(math.radians(a)), dtype=float) for a in angles])
    return Animation(part, angles, frames, frames_note, error, motion)


def report_value(report: Mapping, key: str) -> Any:
    """The value at a dotted path of report.json (``design.contact.phi_deg.0``).

    Raises:
        SpecError: the path does not exist.
    """
    node: Any = report
    for i, part in enumerate(key.split(".")):
        if isinstance(node, Mapping) and part in node:
            node = node[part]
        elif isinstance(node, (list, tuple)) and re.fullmatch(r"\d+", part) and int(part) < len(node):
            node = node[int(part)]
        else:
            raise SpecError(
                f"report.json has no '{'.'.join(key.split('.')[: i + 1])}'; use a key the report has",
                key="report_key",
                value=key,
            )
    return node


# ---- display meshes ----

PART_LABELS = {
    "flexspline": "Flexspline",
    "circular_spline": "Circular spline",
    "wave_generator_cam": "WG cam",
    "wave_generator_retainer": "WG retaining plate",
    "bearing_outer_race": "Bearing outer race",
    "bearing_inner_race": "Bearing inner race",
    "bearing_balls": "Bearing balls",
    "bearing_cage": "Bearing cage",
}
"""What the part toggles say for hdcad's part names."""

DISPLAY_TOOTH_DEFLECTION_MODULES = 0.05
"""Chord deflection of the toothed parts' display meshes, in modules (0.02 mm at m 0.4)."""
DISPLAY_SMOOTH_DEFLECTION = (0.1, 0.8)
"""(linear [mm], angular [rad]) deflection of the smooth parts (cam, races, balls, cage)."""
DISPLAY_SIMPLIFY_MODULES = 0.025
"""Edge-collapse tolerance of the still display meshes, in modules (0.01 mm at m 0.4): about half
the triangles of OCCT's tessellation go, the surface moves by less than half its deflection."""
MOTION_SIMPLIFY_MODULES = 0.25
"""Edge-collapse tolerance of the motion meshes drawn while the view moves, in modules (0.1 mm at
m 0.4, under a pixel of the whole-drive view at the resolution the viewer draws while moving):
an eighth of the FS tessellation's triangles."""
MOTION_SMOOTH_DEFLECTION = (0.3, 1.2)
"""(linear [mm], angular [rad]) deflection of the smooth parts' motion meshes (re-meshed: edge
collapse cannot thin a sphere's triangles)."""


def display_simplify_tolerance(module: float) -> tuple[float, float]:
    """(still, motion) edge-collapse tolerances [mm] of the report's display meshes."""
    return DISPLAY_SIMPLIFY_MODULES * module, MOTION_SIMPLIFY_MODULES * module


REPORT_WG_ANGLES_DEG = tuple(float(a) for a in range(0, 361, 5))
"""WG angles of the FS frames (5° apart: halfway between frames the linear interpolation is
within about Δφ²·δ/4 = 3.3 µm of the warp for the paper design)."""


def display_deflection(part: str, module: float) -> tuple[float, float]:
    """(linear [mm], angular [rad]) mesh deflection for a part of the report's 3D view.

    The teeth get module/20 and 0.3 rad; the smooth wave-generator parts 0.1 mm and 0.8 rad: the
    page must animate on software WebGL, where every triangle costs (benchmarks/report_frames.py).
    """
    if part in TOOTHED_PARTS:
        return DISPLAY_TOOTH_DEFLECTION_MODULES * module, 0.3
    return DISPLAY_SMOOTH_DEFLECTION


def motion_deflection(part: str) -> tuple[float, float] | None:
    """(linear [mm], angular [rad]) deflection a part's motion mesh is tessellated at, or None when
    it is its still display mesh simplified further (the toothed parts: OCCT's grid on the lofted
    flanks does not get coarser with the deflection)."""
    return None if part in TOOTHED_PARTS else MOTION_SMOOTH_DEFLECTION


WAVE_GENERATOR_PARTS = frozenset(DRIVE_WG_PARTS) | {"coupling"}
"""The parts that turn with the WG input (the kit's coupling is on the input shaft)."""


def part_group(part: str) -> str:
    """The viewer group of a part: the WG's parts turn together, every other part on its own
    (the FS and CS, the kit's housing, motor mount and output parts)."""
    return "wave_generator" if part in WAVE_GENERATOR_PARTS else part


# ---- the usual charts and tables of a build ----

UNIT_SUFFIXES = (
    ("_mm3", "mm³"),
    ("_mm2", "mm²"),
    ("_mm", "mm"),
    ("_deg", "°"),
    ("_arcsec", "″"),
    ("_mpa", "MPa"),
    ("_nm", "N·m"),
    ("_kg", "kg"),
    ("_kg_m2", "kg·m²"),
    ("_s", "s"),
    ("_n", "N"),
    ("_percent", "%"),
)
"""Key suffixes of report.json and the unit each means (hdcad.report.document.UNITS)."""


def unit_of_key(key: str, plain: str = "") -> str:
    """The unit a report.json key names by its suffix (``max_overlap_area_mm2`` → mm²), else ``plain``."""
    for part in reversed(key.split(".")):  # the key's own suffix, else its nearest parent's (limits_nm.fatigue)
        if part.isdigit():
            continue
        for suffix, unit in sorted(UNIT_SUFFIXES, key=lambda su: -len(su[0])):
            if part.endswith(suffix):
                return unit
    return plain


def _label_of(path: str) -> str:
    """A table label from a dotted key path: the unit suffixes dropped (the unit has its column)."""
    words = []
    for part in path.split("."):
        for suffix, _ in sorted(UNIT_SUFFIXES, key=lambda su: -len(su[0])):
            if part.endswith(suffix) and len(part) > len(suffix):
                part = part[: -len(suffix)]
                break
        words.append(part.replace("_", " "))
    return " · ".join(words)


def check_charts(check_2d: Mapping | None = None, check_3d: Mapping | None = None) -> list[Chart]:
    """The charts of the check reports (the full reports, not only their summaries).

    2D check (:func:`hdcad.pipeline.check_2d`): FS ∩ CS overlap area, smallest FS-CS clearance and
    the play of the FS both ways per WG angle. 3D check (:func:`hdcad.pipeline.check_3d`): FS ∩ CS
    and bearing ∩ FS volumes per WG angle, and along the face width (``face_width_profile``) the
    play and the tip clearance of each section, with the penetration.
    """
    charts: list[Chart] = []
    x_phi = "WG angle φ [deg]"
    if check_2d:
        phi = list(check_2d["wg_angle_deg"])
        charts.append(
            Chart(
                "FS ∩ CS overlap area (2D check)",
                x_phi,
                "overlap area [mm²]",
                [("overlap", phi, list(check_2d["overlap_area_mm2"]))],
            )
        )
        if "min_clearance_mm" in check_2d:
            charts.append(
                Chart(
                    "Smallest FS–CS clearance (2D check)",
                    x_phi,
                    "clearance [mm]",
                    [("clearance", phi, list(check_2d["min_clearance_mm"]))],
                )
            )
        if "backlash_arcsec" in check_2d:
            play = [row if row is not None else (None, None) for row in check_2d["backlash_arcsec"]]
            charts.append(
                Chart(
                    "Play of the FS (2D check)",
                    x_phi,
                    "backlash [arcsec]",
                    [("counter-clockwise", phi, [r[0] for r in play]), ("clockwise", phi, [r[1] for r in play])],
                )
            )
    if check_3d:
        phi = list(check_3d.get("wg_angle_deg") or [])
        series = [
            (label, phi, list(check_3d[key]))
            for key, label in (
                ("fs_cs_volume_mm3", "FS ∩ CS"),
                ("race_fs_volume_mm3", "bearing race ∩ FS bore (press fit)"),
            )
            if check_3d.get(key)
        ]
        if phi and series:
            charts.append(Chart("Interference volumes (3D check)", x_phi, "volume [mm³]", series))
        profile = check_3d.get("face_width_profile") or []
        if profile:
            z = [row["z_mm"] for row in profile]
            charts.append(
                Chart(
                    "Play along the face width (3D check sections)",
                    "z [mm]",
                    "largest play [arcsec]",
                    [("play", z, [row["max_backlash_arcsec"] for row in profile])],
                    wg_cursor=False,
                )
            )
            charts.append(
                Chart(
                    "Tip clearance along the face width (3D check sections)",
                    "z [mm]",
                    "[mm]",
                    [
                        ("FS tip to CS root", z, [row["tip_clearance_mm"] for row in profile]),
                        ("penetration", z, [row["penetration_mm"] for row in profile]),
                    ],
                    wg_cursor=False,
                )
            )
    return charts


_DESIGN_ROWS = (
    ("Reduction ratio (CS fixed)", "design.reduction_ratio", ""),
    ("Module", "spec.module", "mm"),
    ("Pressure angle", "spec.pressure_angle_deg", "°"),
    ("FS teeth", "spec.flexspline.tooth_count", ""),
    ("CS teeth", "spec.circular_spline.tooth_count", ""),
    ("FS pitch diameter d_of", "design.flexspline_pitch_diameter", "mm"),
    ("Radial deformation δ (design section)", "design.radial_deformation", "mm"),
    ("Deviation coefficient λ", "design.deviation_coefficient", ""),
    ("Major axis diameter", "design.major_axis_diameter", "mm"),
    ("CS reference diameter", "design.cs_reference_diameter", "mm"),
    ("CS tip diameter", "design.cs_tip_diameter", "mm"),
    ("CS root diameter", "design.cs_root_diameter", "mm"),
    ("FS tip diameter", "design.teeth.fs_tip_diameter", "mm"),
    ("FS root diameter", "design.teeth.fs_root_diameter", "mm"),
    ("FS tooth thickness at the tip", "design.teeth.fs_tooth_thickness_tip", "mm"),
    ("FS tooth thickness at the root", "design.teeth.fs_tooth_thickness_root", "mm"),
    ("CS tip land", "design.teeth.cs_tip_land", "mm"),
    ("Contact: WG angle range φ", "design.contact.phi_deg", "°"),
    ("Teeth in contact, fewest", "design.contact.teeth_in_contact.min", ""),
    ("Teeth in contact, most", "design.contact.teeth_in_contact.max", ""),
    ("Design section of the profile", "spec.check.design_section", ""),
)

_PART_ROWS = (
    ("Face width", "dimensions.cup.face_width", "mm"),
    ("Cup length", "dimensions.cup.cup_length", "mm"),
    ("FS rim thickness under the root", "dimensions.cup.rim_thickness", "mm"),
    ("FS wall thickness", "dimensions.cup.wall_thickness", "mm"),
    ("FS diaphragm thickness", "dimensions.cup.diaphragm_thickness", "mm"),
    ("CS outer diameter", "dimensions.ring.outer_diameter", "mm"),
    ("WG δ at its centre plane", "dimensions.wg_radial_deformation_mm", "mm"),
    ("Cam smallest radius", "dimensions.cam_minimum_radius_mm", "mm"),
)

_BOM_ROWS = (
    ("Flexspline (cup)", "", "made"),
    ("Circular spline", "", "made"),
    ("Wave generator cam", "", "made"),
    ("Flexible bearing (bought)", "dimensions.bearing.designation", ""),
    ("  bore diameter", "dimensions.bearing.bore_diameter", "mm"),
    ("  outer diameter", "dimensions.bearing.outer_diameter", "mm"),
    ("  width", "dimensions.bearing.width", "mm"),
    ("  balls", "dimensions.bearing.ball_count", ""),
    ("  ball diameter", "dimensions.bearing.ball_diameter", "mm"),
    ("Output (FS hub) bolts", "dimensions.cup.bolt_count", ""),
    ("  hole diameter", "dimensions.cup.bolt_hole_diameter", "mm"),
    ("  bolt circle", "dimensions.cup.bolt_circle_diameter", "mm"),
    ("CS fixing bolts", "dimensions.ring.bolt_count", ""),
    ("  hole diameter", "dimensions.ring.bolt_hole_diameter", "mm"),
    ("  bolt circle", "dimensions.ring.bolt_circle_diameter", "mm"),
)

_CHECK_ROWS = {
    "check_2d": (
        ("passed", "passed", ""),
        ("max_overlap_area_mm2", "largest FS ∩ CS overlap area", "mm²"),
        ("max_penetration_mm", "deepest tooth penetration", "mm"),
        ("min_clearance_mm", "smallest FS–CS clearance", "mm"),
        ("max_backlash_arcsec", "largest play of the FS", "″"),
        ("angles", "WG angles checked", ""),
    ),
    "check_3d": (
        ("passed", "passed", ""),
        ("design_section", "design section", ""),
        ("max_fs_cs_volume_mm3", "largest FS ∩ CS volume", "mm³"),
        ("volume_tolerance_mm3", "volume tolerance", "mm³"),
        ("max_wg_cs_volume_mm3", "largest WG ∩ CS volume", "mm³"),
        ("wg_cs_radial_gap_mm", "radial gap WG to CS", "mm"),
        ("press_fit.max_depth_mm", "bearing press fit in the FS bore, deepest", "mm"),
        ("press_fit.depth_at_wg_centre_mm", "press fit at the WG centre plane", "mm"),
        ("angles", "WG angles checked", ""),
    ),
}


def _has(report: Mapping, key: str) -> bool:
    try:
        report_value(report, key)
    except SpecError:
        return False
    return True


def _leaf_rows(report: Mapping, prefix: str, plain_unit: str = "") -> list[TableRow]:
    """Rows for every number, text and flag under ``prefix`` (nested keys joined with dots)."""
    rows: list[TableRow] = []

    def walk(node: Any, key: str) -> None:
        if isinstance(node, Mapping):
            for k, v in node.items():
                walk(v, f"{key}.{k}")
        elif isinstance(node, (list, tuple)):
            if all(isinstance(v, (int, float, str, bool)) or v is None for v in node) and len(node) <= 8:
                rows.append(TableRow(_label_of(key[len(prefix) + 1 :]), None, unit_of_key(key, plain_unit), key))
        else:
            rows.append(TableRow(_label_of(key[len(prefix) + 1 :]), None, unit_of_key(key, plain_unit), key))

    walk(report_value(report, prefix), prefix)
    return rows


def report_tables(report: Mapping) -> list[tuple[str, list[TableRow]]]:
    """The tables of a report.json (as :mod:`hdcad.report.document` writes it): design summary,
    part dimensions, bill of materials, checks, strength (every entry of ``strength``, units
    from the key suffixes) and warnings. Rows whose key the report lacks are left out."""
    tables: list[tuple[str, list[TableRow]]] = []
    design = [TableRow(label, None, unit, key) for label, key, unit in _DESIGN_ROWS if _has(report, key)]
    if design:
        tables.append(("Design summary", design))
    parts = [TableRow(label, None, unit, key) for label, key, unit in _PART_ROWS if _has(report, key)]
    if parts:
        tables.append(("Part dimensions", parts))
    bom: list[TableRow] = []
    lines = report.get("bill_of_materials")
    if isinstance(lines, list) and lines:  # the build's own bill of materials, line by line
        for i, line in enumerate(lines):
            if not isinstance(line, Mapping):
                continue
            kind = "made" if line.get("kind") == "made" else "bought"
            bom.append(TableRow(f"{line.get('item', '')} ({kind})", None, "", f"bill_of_materials.{i}.designation"))
            bom.append(TableRow("  count", None, "", f"bill_of_materials.{i}.count"))
            for dim in line.get("dimensions") or {}:
                bom.append(
                    TableRow(
                        f"  {dim.replace('_', ' ')}",
                        None,
                        "" if dim == "thread" else "mm",
                        f"bill_of_materials.{i}.dimensions.{dim}",
                    )
                )
    else:
        for label, key, unit in _BOM_ROWS:
            if key == "":
                bom.append(TableRow(label, unit, "", ""))
            elif _has(report, key):
                bom.append(TableRow(label, None, unit, key))
    if len(bom) > 3:
        tables.append(("Bill of materials", bom))
    parts_found = report.get("parts")
    if isinstance(parts_found, Mapping) and parts_found:
        mass = []
        for name, props in parts_found.items():
            if isinstance(props, Mapping) and "mass_kg" in props:
                mass.append(
                    TableRow(
                        f"{PART_LABELS.get(name, name)}: mass ({props.get('material', '')})",
                        None,
                        "kg",
                        f"parts.{name}.mass_kg",
                    )
                )
                mass.append(TableRow("  centre of mass", None, "mm", f"parts.{name}.centre_of_mass_mm"))
                mass.append(TableRow("  principal moments", None, "kg·mm²", f"parts.{name}.principal_moments_kg_mm2"))
        if mass:
            tables.append(("Mass properties (B-rep × density)", mass))
    found_checks = report.get("checks")
    checks: Mapping = found_checks if isinstance(found_checks, Mapping) else {}
    for name, rows in _CHECK_ROWS.items():
        if isinstance(checks.get(name), Mapping):
            found = [
                TableRow(label, None, unit, f"checks.{name}.{k}")
                for k, label, unit in rows
                if _has(report, f"checks.{name}.{k}")
            ]
            if _has(report, f"checks.{name}.reason") and report_value(report, f"checks.{name}.reason"):
                found.append(TableRow("reason", None, "", f"checks.{name}.reason"))
            title = {"check_2d": "2D meshing check", "check_3d": "3D check of the assembly"}[name]
            tables.append((title, found))
    for where in ("strength", "design.strength"):
        if _has(report, where) and isinstance(report_value(report, where), Mapping):
            tables.append(("Strength and rating", _leaf_rows(report, where)))
            break
    warnings = [TableRow(f"{i + 1}", None, "", f"warnings.{i}") for i in range(len(report.get("warnings") or []))]
    for name in ("check_3d",):
        if _has(report, f"checks.{name}.warnings"):
            n = len(report_value(report, f"checks.{name}.warnings") or [])
            warnings += [TableRow(f"3D {i + 1}", None, "", f"checks.{name}.warnings.{i}") for i in range(n)]
    if warnings:
        tables.append(("Warnings", warnings))
    return tables


def report_files(files: Iterable[str]) -> list[FileLink]:
    """Links to the files of a build folder, each with what it is for (by its name)."""
    out = []
    for name in files:
        lower = name.lower()
        if lower.endswith(".step") or lower.endswith(".stp"):
            what = (
                "the assembly in STEP (CAD exchange, every part, coloured)"
                if "assembly" in lower
                else "STEP solid for CAD and machining"
            )
        elif lower.endswith(".stl"):
            what = "triangle mesh (STL) for slicers and mesh tools"
        elif lower.endswith(".3mf"):
            what = "the printable parts in one 3MF (open in a slicer)"
        elif lower.endswith(".json"):
            what = "every number of this report, machine-readable"
        elif lower.endswith(".dxf"):
            what = "2D drawing (DXF)"
        else:
            what = ""
        out.append(FileLink(name, name, what))
    return out


# ---- encoding ----


class _Buffer:
    """Concatenated arrays, each 4-byte aligned and stored as byte planes; ``add`` returns its
    descriptor (offset and length in bytes and elements, element type).

    Byte planes: the first bytes (little-endian) of all elements, then all second bytes, …; the
    high bytes of coordinates and indices vary slowly, so gzip shrinks the buffer by a further
    20-40 %. ``viewer.js`` puts the bytes back in order (``decodeArray``).
    """

    def __init__(self) -> None:
        self.parts: list[bytes] = []
        self.size = 0

    def add(self, array: np.ndarray, kind: str, **extra: Any) -> dict:
        dtype = np.dtype({"f32": "<f4", "u16": "<u2", "u32": "<u4", "i16": "<i2"}[kind])
        values = np.ascontiguousarray(array, dtype=dtype).reshape(-1)
        data = np.ascontiguousarray(values.view(np.uint8).reshape(-1, dtype.itemsize).T).tobytes()
        desc = {"offset": self.size, "length": int(values.size), "type": kind, "planes": True, **extra}
        pad = (-len(data)) % 4
        self.parts.append(data + b"\0" * pad)
        self.size += len(data) + pad
        return desc

    def encoded(self) -> str:
        return base64.b64encode(gzip.compress(b"".join(self.parts), compresslevel=6, mtime=0)).decode("ascii")


def _mesh_json(V: np.ndarray, F: np.ndarray, buf: _Buffer) -> dict:
    """A mesh's counts and its arrays in the buffer (Float32 vertices, Uint16 or Uint32 indices)."""
    n = V.shape[0]
    return {
        "vertex_count": n,
        "triangle_count": int(F.shape[0]),
        "vertices": buf.add(V, "f32"),
        "faces": buf.add(F, "u16" if n <= 65536 else "u32"),
    }


def _encode_animation(part: str, angles: np.ndarray, frames: np.ndarray, rest: np.ndarray, buf: _Buffer) -> dict:
    """Frames as Int16 multiples of one step, of the moving vertices and changing coordinates only,
    each frame stored as its difference from the one before (modulo 2¹⁶: the viewer's running sum
    in an Int16Array gives the values back exactly)."""
    D = frames - rest[None]
    peak = float(np.abs(D).max())
    step = peak / INT16_MAX if peak > 0.0 else 1.0
    moving = np.nonzero(np.abs(D).max(axis=(0, 2)) > 0.5 * step)[0]
    comps = [c for c in range(3) if float(np.abs(D[:, :, c]).max()) > 0.5 * step]
    Q = np.rint(D[:, moving][:, :, comps] / step).astype(np.int32)
    T = np.diff(Q, axis=0, prepend=np.zeros_like(Q[:1])) & 0xFFFF
    index_kind = "u16" if rest.shape[0] <= 65536 else "u32"
    return {
        "part": part,
        "wg_angle_deg": [float(x) for x in angles],
        "step_mm": step,
        "max_displacement_mm": peak,
        "components": [int(c) for c in comps],
        "moving": buf.add(moving, index_kind),
        "frames": buf.add(T.astype(np.uint16).view(np.int16), "i16", delta_of=int(moving.size * len(comps))),
    }


def _finite_or_none(x: Any) -> float | None:
    if x is None:
        return None
    v = float(x)
    return v if math.isfinite(v) else None


def _chart_json(chart: Chart | Sequence, i: int) -> dict:
    c = chart if isinstance(chart, Chart) else Chart(*chart)
    series = []
    for j, s in enumerate(c.series):
        name, xs, ys = s
        xs_ = [_finite_or_none(x) for x in xs]
        ys_ = [_finite_or_none(y) for y in ys]
        if len(xs_) != len(ys_):
            raise SpecError(
                f"x and y of a series have the same length ({len(xs_)} ≠ {len(ys_)})",
                key=f"charts[{i}].series[{j}]",
                value=name,
            )
        series.append({"name": str(name), "x": xs_, "y": ys_})
    cursor = c.wg_cursor
    if cursor is None:
        cursor = c.x_label.lower().startswith("wg angle") and ("deg" in c.x_label or "°" in c.x_label)
    return {"title": c.title, "x_label": c.x_label, "y_label": c.y_label, "series": series, "wg_cursor": bool(cursor)}


def _jsonable(x: Any) -> Any:
    """report.json as strict JSON for JSON.parse: non-finite floats become None."""
    if isinstance(x, Mapping):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x) if math.isfinite(x) else None
    if x is None or isinstance(x, str):
        return x
    return str(x)


def _script_json(data: Any) -> str:
    """JSON safe inside a <script> element."""
    text = json.dumps(data, separators=(",", ":"), ensure_ascii=False, allow_nan=False)
    return text.replace("<", "\\u003c").replace("\u2028", "\\u2028").replace("\u2029", "\\u2029")


@functools.cache
def _resource_text(name: str) -> str:
    return resources.files(__package__).joinpath(name).read_text(encoding="utf-8")


@functools.cache
def _vendor_block(name: str) -> str:
    data = resources.files(__package__).joinpath(_VENDOR_FILES[name]).read_bytes()
    return base64.b64encode(gzip.compress(data, compresslevel=9, mtime=0)).decode("ascii")


# ---- values in tables ----


def format_value(value: Any) -> str:
    """How a table shows a value: 6 significant digits, ``yes``/``no``, ``—`` for none."""
    if value is None:
        return "—"
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        v = float(value)
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        text = f"{v:.6g}"
        return re.sub(r"e([+-])0*(\d)", lambda m: "e" + ("-" if m.group(1) == "-" else "") + m.group(2), text)
    return str(value)


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    numeric = (int, float, np.integer, np.floating)
    if isinstance(a, numeric) and isinstance(b, numeric) and not isinstance(a, bool) and not isinstance(b, bool):
        fa, fb = float(a), float(b)
        return fa == fb or (math.isnan(fa) and math.isnan(fb)) or math.isclose(fa, fb, rel_tol=1e-12, abs_tol=0.0)
    return a == b


def _value_html(value: Any, key: str) -> str:
    if isinstance(value, (list, tuple)):
        items = [_value_html(v, f"{key}.{j}" if key else "") for j, v in enumerate(value)]
        return '<span class="list">' + '<span class="sep">, </span>'.join(items) + "</span>"
    if isinstance(value, Mapping):
        raise SpecError(
            "a table value is a number, text or a list; give each entry its own row", key="report_key", value=key
        )
    numeric = isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, (bool, np.bool_))
    cls = "num" if numeric else ("bool" if isinstance(value, (bool, np.bool_)) else "text")
    attr = f' data-key="{html.escape(key)}"' if key else ""
    return f'<span class="v {cls}"{attr}>{html.escape(format_value(value))}</span>'


def _table_html(title: str, rows: Sequence, report: Mapping, t: int) -> str:
    out = [f'<div class="card table-card"><h3>{html.escape(str(title))}</h3><table class="kv">']
    for i, row in enumerate(rows):
        r = row if isinstance(row, TableRow) else TableRow(*row)
        value = r.value
        if r.report_key:
            stored = report_value(report, r.report_key)
            if value is None:
                value = stored
            elif not _same(value, stored):
                raise SpecError(
                    f"the table shows {value!r} but report.json has {stored!r} there; show the report's value",
                    key=f"tables[{t}].rows[{i}]",
                    value=r.report_key,
                )
        kind = "text" if isinstance(value, str) else "value"
        out.append(
            f'<tr><th scope="row">{html.escape(str(r.label))}</th>'
            f'<td class="{kind}">{_value_html(value, r.report_key)}</td>'
            f'<td class="unit">{html.escape(str(r.unit))}</td></tr>'
        )
    out.append("</table></div>")
    return "".join(out)


def _files_html(files: Sequence) -> str:
    if not files:
        return ""
    out = ['<div class="card"><h3>Files</h3><table class="files">']
    for i, f in enumerate(files):
        name, link, purpose = f
        if re.match(r"^[A-Za-z][A-Za-z0-9+.-]*:", link) or link.startswith(("/", "\\")):
            raise SpecError(
                "links are relative to the report's folder (the report must work offline)",
                key=f"files[{i}].link",
                value=link,
            )
        out.append(
            f'<tr><td><a href="{html.escape(link)}">{html.escape(name)}</a></td><td>{html.escape(purpose)}</td></tr>'
        )
    out.append("</table></div>")
    return "".join(out)


def _badges_html(report: Mapping) -> str:
    found = report.get("checks")
    checks: Mapping = found if isinstance(found, Mapping) else {}
    out = []
    for name, value in checks.items():
        if isinstance(value, Mapping) and isinstance(value.get("passed"), bool):
            state = "passed" if value["passed"] else "failed"
            label = name.replace("check_", "").replace("_", " ").upper() if name.startswith("check_") else name
            out.append(
                f'<span class="badge {state}">{html.escape(label)} check '
                f'<span data-key="checks.{html.escape(name)}.passed">{state}</span></span>'
            )
    return "".join(out)


def _subtitle_html(report: Mapping) -> str:
    bits = []
    for key, label in (("name", "design"), ("versions.hdcad", "hdcad"), ("created", "built")):
        try:
            value = report_value(report, key)
        except SpecError:
            continue
        if isinstance(value, str) and value:
            bits.append(f'{label} <span class="v text" data-key="{key}">{html.escape(value)}</span>')
    return " · ".join(bits)


# ---- the page ----


def write_report_html(
    path: str | Path,
    *,
    title: str,
    meshes: Sequence[DisplayMesh],
    animation: Animation | Sequence[Animation] | None = None,
    report: Mapping | None = None,
    charts: Sequence[Chart | Sequence] = (),
    tables: Sequence[tuple[str, Sequence]] = (),
    files: Sequence[FileLink | Sequence[str]] = (),
) -> tuple[Path, int]:
    """Write the self-contained HTML report.

    Args:
        path: the file to write (``DIR/<name>/report.html``); its folder must exist.
        title: page title.
        meshes: the parts (:class:`DisplayMesh`), in the CS frame at WG angle 0.
        animation: frames of one part (or several), see :class:`Animation`.
        report: report.json as written next to the page (embedded; table keys point into it).
        charts: [(title, x label with unit, y label with unit, [(series name, xs, ys)])].
        tables: [(title, [(label, value, unit, report_key)])]; a row with a report_key shows
            report.json's value (value None) and must agree with it.
        files: [(file name, relative link, what it is for)].
    Returns:
        (path, size of the file [bytes]).
    Raises:
        SpecError: inconsistent input (duplicate part names, an animation of an unknown part or
            with another vertex count, a table key missing from or disagreeing with the report,
            an absolute link).
    """
    path = Path(path)
    report = dict(report or {})
    if not meshes:
        raise SpecError("the report needs at least one part", key="meshes", value=0)
    names = [m.name for m in meshes]
    if len(set(names)) != len(names):
        twice = sorted({n for n in names if names.count(n) > 1})
        raise SpecError("part names must be unique", key="meshes", value=twice)
    by_name = {m.name: m for m in meshes}
    anims: list[Animation] = (
        [] if animation is None else ([animation] if isinstance(animation, Animation) else list(animation))
    )
    buf = _Buffer()
    parts_json = []
    for m in meshes:
        part = {"name": m.name, "label": m.label, "group": m.group, "colour": list(m.colour_rgb)}
        parts_json.append({**part, **_mesh_json(m.vertices, m.faces, buf)})
        if m.motion_vertices is not None and m.motion_faces is not None:
            parts_json[-1]["motion"] = _mesh_json(m.motion_vertices, m.motion_faces, buf)
    anim_json = []
    for a in anims:
        if a.part not in by_name:
            raise SpecError(f"no part of that name among {names}", key="animation.part", value=a.part)
        shown = by_name[a.part]
        for frames, rest, key in (
            (a.vertices, shown.vertices, "vertices"),
            (a.motion_vertices, shown.motion_vertices, "motion_vertices"),
        ):
            if (frames is None) != (rest is None):
                raise SpecError(
                    "an animated part with a motion mesh needs the frames of both meshes (and only then)",
                    key=f"animation.{key}",
                    value=a.part,
                )
            if frames is not None and rest is not None and frames.shape[1] != rest.shape[0]:
                raise SpecError(
                    f"frames have {frames.shape[1]} vertices, the part {rest.shape[0]}; "
                    "warp the display mesh's own vertices",
                    key=f"animation.{key}",
                    value=a.part,
                )
        encoded = _encode_animation(a.part, a.wg_angle_deg, a.vertices, shown.vertices, buf)
        encoded["note"] = a.frames_note
        encoded["interpolation_error_mm"] = a.interpolation_error_mm
        if a.motion_vertices is not None and shown.motion_vertices is not None:
            encoded["motion"] = _encode_animation(a.part, a.wg_angle_deg, a.motion_vertices, shown.motion_vertices, buf)
        anim_json.append(encoded)
    groups = [g for g in GROUP_ORDER if g in {m.group for m in meshes}]
    groups += [g for g in dict.fromkeys(m.group for m in meshes) if g not in groups]
    manifest = {
        "format": FORMAT,
        "three": THREE_VERSION,
        "title": title,
        "groups": groups,
        "parts": parts_json,
        "animations": anim_json,
        "charts": [_chart_json(c, i) for i, c in enumerate(charts)],
        "binary_bytes": buf.size,
    }
    tables_html = "".join(_table_html(t[0], t[1], report, i) for i, t in enumerate(tables))
    viewer = _resource_text("viewer.js")
    if "</script" in viewer.lower():
        raise RuntimeError("viewer.js must not contain a closing script tag")
    page = _PAGE.format(
        title=html.escape(title),
        csp=html.escape(CSP, quote=False),
        css=_resource_text("viewer.css"),
        subtitle=_subtitle_html(report),
        badges=_badges_html(report),
        tables=tables_html,
        files=_files_html(files),
        manifest=_script_json(manifest),
        report=_script_json(_jsonable(report)),
        geometry=buf.encoded(),
        three_core=_vendor_block("three-core"),
        three_module=_vendor_block("three-module"),
        three_orbit=_vendor_block("three-orbit"),
        three_version=THREE_VERSION,
        viewer=viewer,
    )
    write_text_atomic(path, page)
    return path, path.stat().st_size


_PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="{csp}">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="generator" content="hdcad">
<title>{title}</title>
<style>
{css}
</style>
</head>
<body>
<header class="top">
  <div class="heading"><h1>{title}</h1><div class="subtitle">{subtitle}</div></div>
  <div class="badges">{badges}</div>
</header>
<main>
<section class="viewer-section" aria-label="3D view">
  <div class="viewport" id="viewport">
    <div class="overlay" id="overlay">Loading the 3D view…</div>
    <div class="readout" id="readout"></div>
    <div class="legend-axes" id="axes-note"></div>
  </div>
  <aside class="panel" id="panel">
    <fieldset><legend>Wave generator</legend>
      <div class="slider-row">
        <input type="range" id="wg-angle" min="0" max="360" step="0.1" value="0" aria-label="WG angle">
        <output id="wg-angle-value">0.0°</output></div>
      <div class="buttons">
        <button type="button" id="play" aria-pressed="false">▶ Play</button>
        <label>speed <select id="speed"><option value="10">10°/s</option><option value="45" selected>45°/s</option>
          <option value="120">120°/s</option></select></label>
      </div>
      <div class="note" id="frames-note"></div>
    </fieldset>
    <fieldset><legend>Sections</legend>
      <label class="check"><input type="checkbox" id="cut-axial"> Axial, through the WG major axis</label>
      <label class="check"><input type="checkbox" id="cut-transverse"> Transverse at z</label>
      <div class="slider-row">
        <input type="range" id="cut-z" min="0" max="1" step="0.01" value="0" aria-label="transverse section z">
        <output id="cut-z-value">–</output></div>
    </fieldset>
    <fieldset><legend>View</legend>
      <div class="buttons">
        <button type="button" id="view-iso" title="Isometric view of the whole drive">Iso</button>
        <button type="button" id="view-top" title="Look along −Z onto the open end">Open end</button>
        <button type="button" id="view-side" title="Look across the axis">Side</button>
        <button type="button" id="view-mesh" title="Close-up of the teeth at the WG major axis">Major axis</button>
      </div>
      <label class="check"><input type="checkbox" id="explode"> Exploded view</label>
      <label class="check"><input type="checkbox" id="edges" checked> Feature edges</label>
      <div class="buttons">
        <button type="button" id="save-png" title="Save the current view as a PNG image">Save image</button>
      </div>
    </fieldset>
    <fieldset><legend>Parts</legend><div id="part-toggles"></div></fieldset>
  </aside>
</section>
<section class="charts" id="charts" aria-label="Charts"></section>
<section class="tables">{tables}{files}</section>
<section class="card raw">
  <details id="raw-report"><summary>report.json (embedded copy)</summary><pre id="raw-report-text"></pre></details>
</section>
</main>
<footer>Written by hdcad. 3D view: three.js {three_version} (MIT licence), embedded.
Units: mm, degrees, arc-seconds (″) as labelled.</footer>
<script type="application/json" id="hdcad-manifest">{manifest}</script>
<script type="application/json" id="hdcad-report">{report}</script>
<script type="application/octet-stream" id="hdcad-geometry" data-encoding="gzip+base64">{geometry}</script>
<script type="application/octet-stream" id="three-core" data-encoding="gzip+base64">{three_core}</script>
<script type="application/octet-stream" id="three-module" data-encoding="gzip+base64">{three_module}</script>
<script type="application/octet-stream" id="three-orbit" data-encoding="gzip+base64">{three_orbit}</script>
<script>
{viewer}
</script>
</body>
</html>
"""
