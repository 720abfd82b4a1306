"""2D tooth-profile files a shop can cut from: the transverse outline of a toothed ring as DXF and SVG.

A drawing holds, in millimetres and in the part's own frame (centre at the origin, tooth k = 0 on
+y):

- the whole ring: the :class:`~hdcad.theory.outline.PitchOutline` turned by 2π·k/z for
  k = 0..z−1, one closed contour running counter-clockwise about the centre;
- a detail of one pitch (one FS tooth, one CS tooth space) at 1:1 beside the ring, with its
  construction lines: the tooth axis and arcs of the pitch, tip and root circles;
- the tooth data as text (tooth count, module, pressure angle, profile shift, tip and root
  diameters; for the FS also δ and λ);
- optionally the blank circle (FS bore or CS outer diameter) and, for a tooth that changes along
  the face width, one whole ring per design section labelled with its axial position z.

Curves. Arcs are written with their exact centre and radius (DXF ARC, SVG ``A``). A flank segment
is an ordered list of points on the flank; its curve is the cubic B-spline that interpolates those
points (``scipy.interpolate.make_interp_spline``, k = 3, not-a-knot ends, parameter = cumulative
chord length in mm, hence clamped knots with 4-fold ends and as many control points as points). A
flank whose polyline turns by more than :data:`CORNER_TURN` at a point is split there into
separate pieces (a smooth spline through a corner would overshoot). On the paper design (Jun & Oh,
Table 1) the solver's conjugate FS flank points lie within 4·10⁻⁸ mm of the FS flank spline and the
exact CS involute within 4·10⁻¹⁰ mm of the CS flank spline; ``tests/test_drawing_profiles.py``
fails above 1 µm. The SVG writes each B-spline as its cubic Bézier pieces, converted exactly by
knot insertion (The NURBS Book, algorithm A5.6, as implemented in ``ezdxf.math.BSpline``).

Joints. Each piece ends where the next one starts: a spline's end control points are the end
points of the neighbouring arcs as a reader computes them from centre, radius and angle (the shift
is below 10⁻⁹ mm); arc-to-arc joints meet within :data:`JOINT_TOLERANCE`. DXF arcs always run
counter-clockwise from their start angle; an arc that the contour runs clockwise is written with its
ends exchanged (``ArcCurve.sweep < 0``). Splines and lines run in the contour's direction.

Layers: FLANK, TIP, ROOT, FILLET (the contour, by segment role), CENTERLINE (construction), TEXT,
BLANK, DETAIL (the INSERT of the detail block) and ``SECTION_Z<z>`` (one per design section).
"""

from __future__ import annotations

import io
import math
import re
import time
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from itertools import pairwise
from pathlib import Path

import numpy as np
from scipy.interpolate import make_interp_spline

from ..errors import KernelError, SpecError
from ..fileio import write_text_atomic
from ..theory.outline import PitchOutline, Segment
from ..theory.parameters import ProfileParameters

LAYER_OF_ROLE = {
    "right_flank": "FLANK",
    "left_flank": "FLANK",
    "tip": "TIP",
    "root": "ROOT",
    "root_fillet": "FILLET",
}
"""Contour layer of each outline segment role; other roles use the role in capitals."""
CONTOUR_LAYERS = ("FLANK", "TIP", "ROOT", "FILLET")
CENTERLINE, TEXT, BLANK, DETAIL = "CENTERLINE", "TEXT", "BLANK", "DETAIL"
LAYER_COLOURS = {"FLANK": 1, "TIP": 5, "ROOT": 3, "FILLET": 6, CENTERLINE: 8, TEXT: 7, BLANK: 4, DETAIL: 7}
"""AutoCAD colour index of each layer (sections: 2)."""
SVG_COLOURS = {
    "FLANK": "#c00000",
    "TIP": "#0050c0",
    "ROOT": "#008000",
    "FILLET": "#a000a0",
    CENTERLINE: "#808080",
    TEXT: "#000000",
    BLANK: "#008080",
}

JOINT_TOLERANCE = 1e-7
"""[mm] largest allowed distance between the end of a contour piece and the start of the next
(0.1 nm: a root fillet's tangent point is solved to about 10⁻⁸ mm, so an arc end recomputed from
its centre, radius and angle can sit a few 10⁻⁹ mm off the neighbouring arc's; CAM chaining
tolerances are 10⁻⁴ mm and up)."""
CORNER_TURN = math.radians(20.0)
"""A flank polyline turning by more than this at a point is split there."""

REQUIRED_TOOTH_DATA = (
    "tooth_count",
    "module",
    "pressure_angle_deg",
    "profile_shift",
    "tip_diameter",
    "root_diameter",
    "pitch_diameter",
)
FS_TOOTH_DATA = ("radial_deformation", "deviation_coefficient")
_LABELS = {
    "part": ("Part", ""),
    "profile": ("Profile", ""),
    "tooth_count": ("Tooth count z", ""),
    "module": ("Module m", "mm"),
    "pressure_angle_deg": ("Pressure angle alpha", "deg"),
    "profile_shift": ("Profile shift x", ""),
    "pitch_diameter": ("Pitch diameter d", "mm"),
    "tip_diameter": ("Tip diameter da", "mm"),
    "root_diameter": ("Root diameter df", "mm"),
    "radial_deformation": ("Radial deformation delta", "mm"),
    "deviation_coefficient": ("Deviation coefficient lambda", ""),
}
"""Text label and unit of the known tooth-data keys (ASCII: old CAM readers choke on Unicode)."""
_DIAMETER_CHECK = 1e-6  # mm: tooth-data tip/root diameters must match the outline's arcs this closely


# --------------------------------------------------------------------------------------------
# Curves of the contour
# --------------------------------------------------------------------------------------------


def _rotation(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s], [s, c]])


@dataclass(frozen=True)
class FlankSpline:
    """A clamped, non-rational planar B-spline.

    Attributes:
        role: the outline role (``"left_flank"``, ...).
        knots: (n + degree + 1,) [mm of chord length], clamped (degree + 1 equal ends).
        control_points: (n, 2) [mm]; the first and last are the curve's ends.
        degree: 3 (2 for a three-point piece).
    """

    role: str
    knots: np.ndarray
    control_points: np.ndarray
    degree: int = 3

    @property
    def chain_start(self) -> np.ndarray:
        return self.control_points[0]

    @property
    def chain_end(self) -> np.ndarray:
        return self.control_points[-1]

    def transformed(self, angle: float, offset=(0.0, 0.0)) -> FlankSpline:
        """Turned by ``angle`` [rad] about the origin, then moved by ``offset`` [mm] (exact for B-splines)."""
        cps = self.control_points @ _rotation(angle).T + np.asarray(offset, dtype=float)
        return FlankSpline(self.role, self.knots, cps, self.degree)

    def with_ends(self, start=None, end=None) -> FlankSpline:
        cps = self.control_points.copy()
        if start is not None:
            cps[0] = start
        if end is not None:
            cps[-1] = end
        return FlankSpline(self.role, self.knots, cps, self.degree)

    def bezier_segments(self) -> np.ndarray:
        """The exact Bézier pieces, (m, degree + 1, 2) [mm], in order along the curve."""
        from ezdxf.math import BSpline

        spline = BSpline(
            [(x, y, 0.0) for x, y in self.control_points], order=self.degree + 1, knots=[float(k) for k in self.knots]
        )
        return np.array([[(p.x, p.y) for p in piece] for piece in spline.bezier_decomposition()])


@dataclass(frozen=True)
class ArcCurve:
    """A circular arc as the contour runs it.

    Attributes:
        role: the outline role.
        centre: (2,) [mm]; radius [mm].
        start_angle: [rad] polar angle of the contour's start point about the centre, from +x.
        sweep: [rad] signed; > 0 counter-clockwise.
    """

    role: str
    centre: np.ndarray
    radius: float
    start_angle: float
    sweep: float

    def point_at(self, angle: float) -> np.ndarray:
        return self.centre + self.radius * np.array([math.cos(angle), math.sin(angle)])

    @property
    def chain_start(self) -> np.ndarray:
        return self.point_at(self.start_angle)

    @property
    def chain_end(self) -> np.ndarray:
        return self.point_at(self.start_angle + self.sweep)

    def ccw_angles(self) -> tuple[float, float]:
        """(start, end) [rad] of the arc run counter-clockwise, as DXF ARC and SVG need it."""
        a0, a1 = self.start_angle, self.start_angle + self.sweep
        return (a0, a1) if self.sweep > 0 else (a1, a0)

    def transformed(self, angle: float, offset=(0.0, 0.0)) -> ArcCurve:
        centre = _rotation(angle) @ self.centre + np.asarray(offset, dtype=float)
        return ArcCurve(self.role, centre, self.radius, self.start_angle + angle, self.sweep)


@dataclass(frozen=True)
class LineCurve:
    """A straight piece from ``start`` to ``end`` [mm]."""

    role: str
    start: np.ndarray
    end: np.ndarray

    @property
    def chain_start(self) -> np.ndarray:
        return self.start

    @property
    def chain_end(self) -> np.ndarray:
        return self.end

    def transformed(self, angle: float, offset=(0.0, 0.0)) -> LineCurve:
        rot, off = _rotation(angle), np.asarray(offset, dtype=float)
        return LineCurve(self.role, rot @ self.start + off, rot @ self.end + off)


Curve = FlankSpline | ArcCurve | LineCurve


def layer_of(curve: Curve) -> str:
    return LAYER_OF_ROLE.get(curve.role, curve.role.upper())


def fit_flank_spline(points: np.ndarray, role: str = "flank") -> FlankSpline:
    """The clamped cubic B-spline through ``points`` (n ≥ 3, (n, 2) mm), chord-length parameter.

    Raises:
        SpecError: fewer than three points, or two equal consecutive points.
    """
    points = np.asarray(points, dtype=float)
    if points.ndim != 2 or points.shape[1] != 2 or len(points) < 3:
        raise SpecError(
            "a flank needs at least three (x, y) points; rebuild the teeth with more flank points",
            key="outline",
            value=role,
        )
    chord = np.hypot(*np.diff(points, axis=0).T)
    if not np.all(chord > 0.0):
        raise SpecError(
            "a flank has two equal consecutive points; rebuild the teeth from the theory", key="outline", value=role
        )
    s = np.concatenate([[0.0], np.cumsum(chord)])
    k = min(3, len(points) - 1)
    spline = make_interp_spline(s, points, k=k)
    return FlankSpline(role, np.asarray(spline.t, dtype=float), np.asarray(spline.c, dtype=float), k)


def _smooth_runs(points: np.ndarray) -> list[np.ndarray]:
    """The polyline cut at every point where it turns by more than CORNER_TURN."""
    d = np.diff(points, axis=0)
    heading = np.arctan2(d[:, 1], d[:, 0])
    turn = np.abs((np.diff(heading) + np.pi) % (2 * np.pi) - np.pi)
    cuts = [0, *(np.nonzero(turn > CORNER_TURN)[0] + 1).tolist(), len(points) - 1]
    return [points[a : b + 1] for a, b in pairwise(cuts)]


def _arc_of(seg: Segment) -> ArcCurve:
    if seg.centre is None or seg.radius is None:
        raise SpecError(
            "an arc segment has no centre or radius; rebuild the teeth from the theory", key="outline", value=seg.role
        )
    rel = seg.points - seg.centre
    ang = np.unwrap(np.arctan2(rel[:, 1], rel[:, 0]))
    return ArcCurve(
        seg.role, np.asarray(seg.centre, dtype=float), float(seg.radius), float(ang[0]), float(ang[-1] - ang[0])
    )


def _curves_of(seg: Segment) -> list[Curve]:
    if seg.kind == "arc":
        return [_arc_of(seg)]
    if seg.kind == "line" or len(seg.points) == 2:
        return [LineCurve(seg.role, seg.points[0].copy(), seg.points[-1].copy())]
    out: list[Curve] = []
    for run in _smooth_runs(np.asarray(seg.points, dtype=float)):
        out.append(LineCurve(seg.role, run[0], run[-1]) if len(run) == 2 else fit_flank_spline(run, seg.role))
    return out


def pitch_curves(outline: PitchOutline, report: dict | None = None) -> list[Curve]:
    """The curves of one pitch in contour order, splines' ends moved onto the neighbouring arcs.

    Args:
        report: if given, receives ``spline_end_shift_mm`` (the largest such move).
    Raises:
        SpecError: a segment cannot be drawn (an arc without centre, a flank of fewer than 3 points).
    """
    curves = [c for seg in outline.segments for c in _curves_of(seg)]
    back = _rotation(-outline.pitch_angle)
    shift = 0.0
    for i, cur in enumerate(curves):
        if not isinstance(cur, FlankSpline):
            continue
        prev = curves[i - 1] if i > 0 else None
        nxt = curves[i + 1] if i + 1 < len(curves) else None
        start = end = None
        if isinstance(prev, ArcCurve):
            start = prev.chain_end
        elif i == 0 and isinstance(curves[-1], ArcCurve):
            start = back @ curves[-1].chain_end
        if isinstance(nxt, ArcCurve):
            end = nxt.chain_start
        elif nxt is None and isinstance(curves[0], ArcCurve):
            end = _rotation(outline.pitch_angle) @ curves[0].chain_start
        for old, new in ((cur.chain_start, start), (cur.chain_end, end)):
            if new is not None:
                shift = max(shift, float(np.hypot(*(new - old))))
        curves[i] = cur.with_ends(start, end)
    if report is not None:
        report["spline_end_shift_mm"] = max(shift, report.get("spline_end_shift_mm", 0.0))
    return curves


def _mergeable(last: Curve, first: Curve) -> bool:
    """Arcs that continue each other across the pitch boundary (same circle about O, same sense)."""
    return (
        isinstance(last, ArcCurve)
        and isinstance(first, ArcCurve)
        and last.role == first.role
        and float(np.hypot(*last.centre)) < 1e-12
        and float(np.hypot(*first.centre)) < 1e-12
        and abs(last.radius - first.radius) < 1e-12
        and (last.sweep > 0) == (first.sweep > 0)
    )


def ring_curves(outline: PitchOutline, report: dict | None = None) -> list[Curve]:
    """The whole ring as one closed chain: z pitches, the arc halves at pitch boundaries joined.

    For the FS the root land between two teeth becomes one arc, for the CS the tip land of a CS
    tooth: a ring has exactly z tip arcs and z root arcs.
    """
    base = pitch_curves(outline, report)
    alpha = outline.pitch_angle
    merge = len(base) > 2 and _mergeable(base[-1], base[0])
    body = base[1:-1] if merge else base
    ring: list[Curve] = []
    for k in range(outline.tooth_count):
        ring.extend(c.transformed(k * alpha) for c in body)
        if merge:
            last, first = base[-1], base[0]
            assert isinstance(last, ArcCurve) and isinstance(first, ArcCurve)  # _mergeable said so
            ring.append(
                ArcCurve(last.role, np.zeros(2), last.radius, last.start_angle + k * alpha, last.sweep + first.sweep)
            )
    return ring


def contour_gap(curves: Sequence[Curve], closed: bool = True) -> float:
    """[mm] the largest distance from a curve's end to the next curve's start."""
    ends = np.array([c.chain_end for c in curves])
    starts = np.array([c.chain_start for c in curves])
    if closed:
        return float(np.max(np.hypot(*(np.roll(starts, -1, axis=0) - ends).T)))
    return float(np.max(np.hypot(*(starts[1:] - ends[:-1]).T), initial=0.0))


def _radius_of_role(outline: PitchOutline, role: str) -> float | None:
    arcs = [
        s
        for s in outline.segments_with_role(role)
        if s.kind == "arc" and s.radius is not None and s.centre is not None and float(np.hypot(*s.centre)) < 1e-9
    ]
    return float(arcs[0].radius) if arcs and arcs[0].radius is not None else None


# --------------------------------------------------------------------------------------------
# Tooth data
# --------------------------------------------------------------------------------------------


def tooth_data_for(params: ProfileParameters, outline: PitchOutline) -> dict:
    """The tooth data of the FS (external outline) or the CS (internal) of a design.

    Args:
        params: the design's :class:`~hdcad.theory.parameters.ProfileParameters`.
        outline: the part's outline (its facts give the FS tip and root diameters).
    Returns:
        {key: value}: the keys of :data:`REQUIRED_TOOTH_DATA` (+ :data:`FS_TOOTH_DATA` for the FS),
        ``part`` and ``profile``; mm and degrees. The FS ``pitch_diameter`` is its neutral line
        d_of and its pressure angle and module those of the mating CS involute; its
        ``profile_shift`` is None (the conjugate tooth has none). The CS pitch diameter is its
        reference diameter m·Zr.
    """
    common = {"module": params.module, "pressure_angle_deg": math.degrees(params.pressure_angle)}
    if outline.internal:
        return {
            "part": "circular spline",
            "profile": "involute",
            "tooth_count": params.cs_tooth_count,
            **common,
            "profile_shift": params.cs_profile_shift,
            "pitch_diameter": params.cs_reference_diameter,
            "tip_diameter": params.cs_tip_diameter,
            "root_diameter": 2.0 * params.cs_root_radius,
        }
    facts = outline.facts
    profile = "involute" if facts.get("profile") == "involute" else "conjugate to the CS involute (Jun & Oh)"
    return {
        "part": "flexspline",
        "profile": profile,
        "tooth_count": params.fs_tooth_count,
        **common,
        "profile_shift": None,
        "pitch_diameter": params.fs_pitch_diameter,
        "tip_diameter": facts["fs_tip_diameter"],
        "root_diameter": facts["fs_root_diameter"],
        "radial_deformation": params.radial_deformation,
        "deviation_coefficient": params.deviation_coefficient,
    }


def _check_tooth_data(outline: PitchOutline, data: dict) -> None:
    if not isinstance(data, dict):
        raise SpecError(
            "must be a dict of tooth data; try tooth_data_for(params, outline)",
            key="tooth_data",
            value=type(data).__name__,
        )
    if "tooth_count" in data and data["tooth_count"] != outline.tooth_count:
        raise SpecError(
            f"the outline has {outline.tooth_count} teeth; pass the tooth data of this part",
            key="tooth_data.tooth_count",
            value=data["tooth_count"],
        )
    needed = REQUIRED_TOOTH_DATA + (() if outline.internal else FS_TOOTH_DATA)
    for key in needed:
        if key not in data:
            raise SpecError(
                "missing from the tooth data; try tooth_data_for(params, outline)", key=f"tooth_data.{key}", value=None
            )
    if not (isinstance(data["pitch_diameter"], (int, float)) and data["pitch_diameter"] > 0):
        raise SpecError(
            "must be a positive length in mm; give the pitch diameter of this part",
            key="tooth_data.pitch_diameter",
            value=data["pitch_diameter"],
        )
    for key, role in (("tip_diameter", "tip"), ("root_diameter", "root")):
        radius = _radius_of_role(outline, role)
        value = data[key]
        if radius is not None and not (isinstance(value, (int, float)) and abs(value - 2 * radius) <= _DIAMETER_CHECK):
            raise SpecError(
                f"the outline's {role} circle has diameter {2 * radius:.6f} mm; pass the tooth data of this part",
                key=f"tooth_data.{key}",
                value=value,
            )


def tooth_data_lines(data: dict) -> list[str]:
    """The text lines of the tooth-data block (known keys first, in a fixed order)."""
    keys = [k for k in _LABELS if k in data] + [k for k in data if k not in _LABELS]
    lines = []
    for key in keys:
        label, unit = _LABELS.get(key, (key, ""))
        value = data[key]
        if value is None:
            shown = "-"
        elif isinstance(value, (bool, int)) or not isinstance(value, float):
            shown = str(value)
        else:
            shown = f"{value:.4f}".rstrip("0").rstrip(".") if unit == "mm" or not unit else f"{value:g}"
        lines.append(f"{label} = {shown}{' ' + unit if unit and value is not None else ''}")
    return lines


def _check_sections(outline: PitchOutline, sections) -> list[tuple[float, PitchOutline]]:
    if sections is None:
        return []
    out = []
    for i, item in enumerate(sections):
        try:
            z, sec = item
            z = float(z)
        except (TypeError, ValueError):
            raise SpecError(
                "must be a pair (z_mm, outline); e.g. (12.5, fs.outline)", key=f"sections[{i}]", value=item
            ) from None
        if not math.isfinite(z):
            raise SpecError("z must be a finite axial position; give it in mm", key=f"sections[{i}]", value=z)
        if (
            not isinstance(sec, PitchOutline)
            or sec.tooth_count != outline.tooth_count
            or sec.internal != outline.internal
        ):
            raise SpecError(
                "must be an outline of the same part (same tooth count, same side); pass the sections of this part",
                key=f"sections[{i}]",
                value=z,
            )
        out.append((z, sec))
    names = [_section_name(z) for z, _ in out]
    if len(set(names)) != len(names):
        raise SpecError(
            "two sections at the same z (to 0.001 mm); give each section once",
            key="sections",
            value=[z for z, _ in out],
        )
    return out


def _section_name(z: float) -> str:
    return f"SECTION_Z{z:.3f}"


# --------------------------------------------------------------------------------------------
# Layout (shared by DXF and SVG)
# --------------------------------------------------------------------------------------------


@dataclass
class _Layout:
    """What goes where [mm]: ring at the origin, detail to its right, text under the detail."""

    ring: list[Curve]
    pitch: list[Curve]
    construction: list[Curve]
    ring_radius: float
    detail_box: tuple[float, float, float, float]
    """(xmin, ymin, xmax, ymax) of the detail in its own (pitch) frame."""
    detail_label: str
    title: str
    lines: list[str]
    sections: list[tuple[float, list[Curve]]] = field(default_factory=list)
    blank_radius: float | None = None
    pitch_radius: float = 0.0

    def detail_origin(self, scale: float) -> np.ndarray:
        """Where the detail frame's origin goes so that the detail sits right of the ring."""
        xmin, ymin, _, ymax = self.detail_box
        gap = 0.15 * self.outer
        return np.array([self.outer + gap - scale * xmin, 0.35 * self.outer - scale * 0.5 * (ymin + ymax)])

    @property
    def outer(self) -> float:
        return max(self.ring_radius, self.blank_radius or 0.0)

    @property
    def text_height(self) -> float:
        return 0.03 * self.outer


def _bbox(curves: Iterable[Curve]) -> tuple[float, float, float, float]:
    pts = []
    for c in curves:
        if isinstance(c, FlankSpline):
            pts.append(c.control_points)
        elif isinstance(c, ArcCurve):
            a = np.linspace(c.start_angle, c.start_angle + c.sweep, 33)
            pts.append(c.centre + c.radius * np.column_stack([np.cos(a), np.sin(a)]))
        else:
            pts.append(np.array([c.start, c.end]))
    allp = np.vstack(pts)
    return float(allp[:, 0].min()), float(allp[:, 1].min()), float(allp[:, 0].max()), float(allp[:, 1].max())


def _layout(outline: PitchOutline, name: str, tooth_data: dict, sections, blank_diameter, report: dict) -> _Layout:
    if not isinstance(outline, PitchOutline):
        raise SpecError(
            "must be a PitchOutline; pass fs.outline or cs.outline of the teeth",
            key="outline",
            value=type(outline).__name__,
        )
    if not isinstance(name, str) or not name.strip():
        raise SpecError("must be a non-empty text; give the design's name", key="name", value=name)
    _check_tooth_data(outline, tooth_data)
    checked = _check_sections(outline, sections)
    ring = ring_curves(outline, report)
    pitch = pitch_curves(outline)
    for what, curves, closed in (("ring", ring, True), ("detail", pitch, False)):
        gap = contour_gap(curves, closed)
        report[f"{what}_max_gap_mm"] = gap
        if gap > JOINT_TOLERANCE:
            raise KernelError(
                f"chaining the {what} contour of {name}",
                "the outline's segments do not meet; rebuild the teeth from the theory",
                f"gap {gap:.3g} mm > {JOINT_TOLERANCE:g} mm",
            )
    radius = np.hypot(*outline.polyline().T)
    ring_radius = float(radius.max())
    if blank_diameter is not None:
        inner = float(radius.min())
        if not (isinstance(blank_diameter, (int, float)) and math.isfinite(blank_diameter)):
            raise SpecError("must be a finite diameter; give it in mm", key="blank_diameter", value=blank_diameter)
        if outline.internal and not blank_diameter / 2 > ring_radius:
            raise SpecError(
                f"the CS blank must be larger than its root circle ({2 * ring_radius:.4f} mm); "
                "give the ring's outer diameter",
                key="blank_diameter",
                value=blank_diameter,
            )
        if not outline.internal and not 0 < blank_diameter / 2 < inner:
            raise SpecError(
                f"the FS bore must be smaller than its root circle ({2 * inner:.4f} mm); give the rim's bore diameter",
                key="blank_diameter",
                value=blank_diameter,
            )
    radii = [r for r in (_radius_of_role(outline, "tip"), _radius_of_role(outline, "root")) if r is not None]
    r_pitch = 0.5 * float(tooth_data["pitch_diameter"])
    lo, hi = min(radii + [r_pitch]), max(radii + [r_pitch])
    span = 0.75 * outline.pitch_angle
    construction: list[Curve] = [
        LineCurve("axis", np.array([0.0, lo - 0.3 * (hi - lo)]), np.array([0.0, hi + 0.3 * (hi - lo)]))
    ]
    for r in sorted({r_pitch, *radii}):
        construction.append(ArcCurve("circle", np.zeros(2), r, math.pi / 2 - span, 2 * span))
    what = "one CS tooth space" if outline.internal else "one FS tooth"
    part = tooth_data.get("part", "circular spline" if outline.internal else "flexspline")
    return _Layout(
        ring=ring,
        pitch=pitch,
        construction=construction,
        ring_radius=ring_radius,
        detail_box=_bbox(pitch + construction),
        detail_label=f"DETAIL: {what}",
        title=f"{name}: {part} teeth, transverse section",
        lines=tooth_data_lines(tooth_data),
        sections=[(z, ring_curves(sec, report)) for z, sec in checked],
        blank_radius=None if blank_diameter is None else 0.5 * float(blank_diameter),
        pitch_radius=r_pitch,
    )


# --------------------------------------------------------------------------------------------
# DXF
# --------------------------------------------------------------------------------------------


def _add_dxf_curve(space, curve: Curve, layer: str | None = None, **attribs) -> None:
    attr = {"layer": layer or layer_of(curve), **attribs}
    if isinstance(curve, FlankSpline):
        spline = space.add_open_spline(
            [(float(x), float(y), 0.0) for x, y in curve.control_points],
            degree=curve.degree,
            knots=[float(k) for k in curve.knots],
            dxfattribs=attr,
        )
        spline.dxf.flags = spline.PLANAR
    elif isinstance(curve, ArcCurve):
        a0, a1 = curve.ccw_angles()
        start = math.degrees(a0) % 360.0
        space.add_arc(
            (float(curve.centre[0]), float(curve.centre[1])),
            curve.radius,
            start,
            start + math.degrees(a1 - a0),
            dxfattribs=attr,
        )
    else:
        space.add_line(tuple(map(float, curve.start)), tuple(map(float, curve.end)), dxfattribs=attr)


def write_profile_dxf(
    path,
    outline: PitchOutline,
    *,
    name: str,
    tooth_data: dict,
    sections=None,
    blank_diameter: float | None = None,
    report: dict | None = None,
) -> Path:
    """Write the ring, a 1:1 detail of one pitch and the tooth data as a DXF R2010 file in mm.

    Model space holds the ring contour (SPLINE flanks, ARC tips, roots and fillets on FLANK, TIP,
    ROOT, FILLET), a centre cross and the pitch circle (CENTERLINE), the optional blank circle
    (BLANK), the tooth data (TEXT), an INSERT (layer DETAIL, scale 1) of the block
    ``FS_TOOTH_DETAIL`` / ``CS_SPACE_DETAIL`` with one pitch and its construction lines, and one
    INSERT per section (layer ``SECTION_Z<z>``, block of the same name) in a row under the ring.

    The flank splines and their accuracy are described in the module docstring.

    Args:
        path: the file to write (its folder must exist); written atomically.
        outline: the FS (external) or CS (internal) pitch outline.
        name: the design's name, for the title.
        tooth_data: see :data:`REQUIRED_TOOTH_DATA`; :func:`tooth_data_for` makes it.
        sections: [(z [mm], outline)] for a tooth that changes along the face width.
        blank_diameter: [mm] the FS bore or CS outer diameter, drawn on BLANK; None: not drawn.
        report: if given, receives entity counts per layer, joint gaps and seconds.
    Returns:
        the path written.
    Raises:
        SpecError: bad tooth data, sections or blank diameter; the folder does not exist.
        KernelError: the contour does not close, or ezdxf's audit finds errors.
    """
    import ezdxf

    t0 = time.perf_counter()
    info: dict = {}
    lay = _layout(outline, name, tooth_data, sections, blank_diameter, info)
    doc = ezdxf.new("R2010", setup=["linetypes"], units=4)
    doc.header["$MEASUREMENT"] = 1
    doc.header["$LUNITS"] = 2
    for layer, colour in LAYER_COLOURS.items():
        doc.layers.add(layer, color=colour, linetype="CENTER" if layer == CENTERLINE else "Continuous")
    msp = doc.modelspace()
    for curve in lay.ring:
        _add_dxf_curve(msp, curve)
    # construction of the ring: centre cross and pitch circle
    reach = 1.08 * lay.outer
    ring_lt = {"ltscale": 0.01 * lay.outer}
    msp.add_line((-reach, 0.0), (reach, 0.0), dxfattribs={"layer": CENTERLINE, **ring_lt})
    msp.add_line((0.0, -reach), (0.0, reach), dxfattribs={"layer": CENTERLINE, **ring_lt})
    msp.add_circle((0.0, 0.0), lay.pitch_radius, dxfattribs={"layer": CENTERLINE, **ring_lt})
    if lay.blank_radius is not None:
        msp.add_circle((0.0, 0.0), lay.blank_radius, dxfattribs={"layer": BLANK})
    # the detail block (1:1, the pitch frame)
    block_name = "CS_SPACE_DETAIL" if outline.internal else "FS_TOOTH_DETAIL"
    block = doc.blocks.new(block_name)
    for curve in lay.pitch:
        _add_dxf_curve(block, curve)
    xmin, ymin, xmax, ymax = lay.detail_box
    size = max(xmax - xmin, ymax - ymin)
    for curve in lay.construction:
        _add_dxf_curve(block, curve, CENTERLINE, ltscale=0.01 * size)
    block.add_text(
        f"{lay.detail_label} (1:1)",
        height=0.04 * size,
        dxfattribs={"layer": TEXT, "insert": (xmin, ymax + 0.03 * size)},
    )
    origin = lay.detail_origin(1.0)
    msp.add_blockref(block_name, (float(origin[0]), float(origin[1])), dxfattribs={"layer": DETAIL})
    # tooth data
    h = lay.text_height
    x_text, y_text = float(origin[0] + xmin), float(origin[1] + ymin - 2.5 * h)
    for i, line in enumerate([lay.title, *lay.lines]):
        msp.add_text(line, height=h, dxfattribs={"layer": TEXT, "insert": (x_text, y_text - 1.6 * h * i)})
    # sections
    step = 2.3 * lay.outer
    for i, (z, curves) in enumerate(lay.sections):
        sname = _section_name(z)
        doc.layers.add(sname, color=2)
        sblock = doc.blocks.new(sname)
        for curve in curves:
            _add_dxf_curve(sblock, curve)
        at = (i * step, -step)
        msp.add_blockref(sname, at, dxfattribs={"layer": sname})
        msp.add_text(
            f"SECTION z = {z:.3f} mm",
            height=h,
            dxfattribs={"layer": sname, "insert": (at[0] - lay.outer, at[1] - 1.15 * lay.outer)},
        )
    left, top = -1.1 * lay.outer, 1.1 * lay.outer
    right = max(
        float(origin[0] + xmax),
        x_text + 0.6 * h * max(len(s) for s in [lay.title, *lay.lines]),
        (len(lay.sections) - 1) * step + lay.outer,
    )
    bottom = min(y_text - 1.6 * h * len(lay.lines), -step - 1.3 * lay.outer if lay.sections else -1.1 * lay.outer)
    msp.dxf.extmin, msp.dxf.extmax = (left, bottom, 0.0), (right, top, 0.0)  # ezdxf writes $EXTMIN/$EXTMAX
    doc.set_modelspace_vport(
        height=1.05 * max(top - bottom, 0.6 * (right - left)), center=(0.5 * (left + right), 0.5 * (top + bottom))
    )
    auditor = doc.audit()
    if auditor.has_errors:
        raise KernelError(
            f"writing the DXF of {name}",
            "report this design; the drawing is not valid DXF",
            "; ".join(str(e.message) for e in auditor.errors[:3]),
        )
    stream = io.StringIO()
    doc.write(stream)
    path = Path(path)
    write_text_atomic(path, stream.getvalue())
    if report is not None:
        counts: dict[str, int] = {}
        for entity in msp:
            key = f"{entity.dxf.layer}:{entity.dxftype()}"
            counts[key] = counts.get(key, 0) + 1
        report.update(info, entities=counts, seconds=time.perf_counter() - t0)
    return path


# --------------------------------------------------------------------------------------------
# SVG
# --------------------------------------------------------------------------------------------


def _num(x: float) -> str:
    text = f"{x:.7f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


_TRAILING_ZEROS = re.compile(r"\.?0+(?= |$)")
_NEGATIVE_ZERO = re.compile(r"(?<![0-9.])-0(?= |$)")


def _nums(values: np.ndarray) -> list[str]:
    """:func:`_num` of many numbers at once (one C-level format and two regular expressions
    instead of a Python call per number: the SVG profiles hold about 800 000 numbers)."""
    if values.size == 0:
        return []
    text = " ".join(["%.7f"] * values.size) % tuple(values.tolist())
    text = _NEGATIVE_ZERO.sub("0", _TRAILING_ZEROS.sub("", text))
    return text.split(" ")


def svg_path_data(curve: Curve) -> str:
    """SVG path data of one curve, in model coordinates (y up; the drawing flips the y axis)."""
    p0 = curve.chain_start
    out = [f"M {_num(p0[0])} {_num(p0[1])}"]
    if isinstance(curve, FlankSpline):
        pieces = curve.bezier_segments()
        if curve.degree == 2:  # exact degree elevation to cubic
            q0, q1, q2 = pieces[:, 0], pieces[:, 1], pieces[:, 2]
            pieces = np.stack([q0, q0 + 2 / 3 * (q1 - q0), q2 + 2 / 3 * (q1 - q2), q2], axis=1)
        pieces[0, 0], pieces[-1, -1] = curve.chain_start, curve.chain_end
        nums = _nums(pieces[:, 1:].reshape(-1))
        out.extend("C " + " ".join(nums[i : i + 6]) for i in range(0, len(nums), 6))
    elif isinstance(curve, ArcCurve):
        end = curve.chain_end
        large = 1 if abs(curve.sweep) > math.pi else 0
        sweep = 1 if curve.sweep > 0 else 0
        r = _num(curve.radius)
        out.append(f"A {r} {r} 0 {large} {sweep} {_num(end[0])} {_num(end[1])}")
    else:
        out.append(f"L {_num(curve.end[0])} {_num(curve.end[1])}")
    return " ".join(out)


def write_profile_svg(
    path,
    outline: PitchOutline,
    *,
    name: str,
    tooth_data: dict,
    sections=None,
    blank_diameter: float | None = None,
    detail_scale: float = 10.0,
    report: dict | None = None,
) -> Path:
    """Write the same drawing as :func:`write_profile_dxf` as SVG (1 user unit = 1 mm).

    Path coordinates are model coordinates in mm (y up) inside ``<g id="model"
    transform="scale(1,-1)">``; under it one ``<g id=LAYER class="layer LAYER">`` per contour or
    construction layer holds the ring's paths (one per curve: flanks as exact cubic Béziers, arcs as
    ``A``) and a ``<g class="detail">`` whose transform places the detail, magnified
    ``detail_scale`` times (its path coordinates are the true pitch-frame mm). Sections are
    ``<g id="SECTION_Z<z>" class="section">``; the text is ``<g id="TEXT">`` outside the flip.

    Args:
        detail_scale: magnification of the detail (10: a 1 mm tooth shows 10 mm tall).
        others: as :func:`write_profile_dxf`.
    Returns:
        the path written.
    Raises:
        SpecError: as :func:`write_profile_dxf`, or a detail scale that is not positive.
    """
    t0 = time.perf_counter()
    if not (isinstance(detail_scale, (int, float)) and math.isfinite(detail_scale) and detail_scale > 0):
        raise SpecError(
            "must be a positive magnification; 10 shows a 1 mm tooth 10 mm tall", key="detail_scale", value=detail_scale
        )
    info: dict = {}
    lay = _layout(outline, name, tooth_data, sections, blank_diameter, info)
    ns = "http://www.w3.org/2000/svg"
    ET.register_namespace("", ns)
    origin = lay.detail_origin(detail_scale)
    xmin, ymin, xmax, ymax = lay.detail_box
    h = lay.text_height
    step = 2.3 * lay.outer
    n_lines = len(lay.lines) + 1
    text_top = float(origin[1] + detail_scale * ymin - 2.5 * h)
    left, right = (
        -1.1 * lay.outer,
        float(
            max(
                origin[0] + detail_scale * xmax,
                origin[0] + detail_scale * xmin + 0.62 * h * max(len(s) for s in [lay.title, *lay.lines]),
            )
        ),
    )
    top = max(1.1 * lay.outer, float(origin[1] + detail_scale * ymax + 3 * h))
    bottom = min(-1.1 * lay.outer, text_top - 1.6 * h * n_lines)
    if lay.sections:
        bottom = min(bottom, -step - 1.3 * lay.outer)
        right = max(right, (len(lay.sections) - 1) * step + 1.1 * lay.outer)
    w, hgt = right - left, top - bottom
    svg = ET.Element(
        f"{{{ns}}}svg",
        {
            "version": "1.1",
            "width": f"{_num(w)}mm",
            "height": f"{_num(hgt)}mm",
            "viewBox": f"{_num(left)} {_num(-top)} {_num(w)} {_num(hgt)}",
        },
    )
    ET.SubElement(svg, f"{{{ns}}}title").text = lay.title
    model = ET.SubElement(
        svg,
        f"{{{ns}}}g",
        {
            "id": "model",
            "transform": "scale(1,-1)",
            "fill": "none",
            "stroke-linecap": "round",
            "stroke-linejoin": "round",
        },
    )
    stroke = 0.25 * lay.ring_radius * outline.pitch_angle / 20.0

    def group(parent, layer, **extra):
        attrs = {
            "id": layer,
            "class": f"layer {layer}",
            "stroke": SVG_COLOURS.get(layer, "#000000"),
            "stroke-width": _num(stroke),
        }
        if layer == CENTERLINE:
            attrs["stroke-dasharray"] = f"{_num(12 * stroke)} {_num(3 * stroke)} {_num(3 * stroke)} {_num(3 * stroke)}"
        attrs.update(extra)
        return ET.SubElement(parent, f"{{{ns}}}g", attrs)

    detail_transform = f"translate({_num(origin[0])},{_num(origin[1])}) scale({_num(detail_scale)})"
    layers: dict[str, ET.Element] = {}
    details: dict[str, ET.Element] = {}
    for layer in (*CONTOUR_LAYERS, *sorted({layer_of(c) for c in lay.ring} - set(CONTOUR_LAYERS)), CENTERLINE):
        layers[layer] = group(model, layer)
        details[layer] = ET.SubElement(
            layers[layer],
            f"{{{ns}}}g",
            {"class": "detail", "transform": detail_transform, "stroke-width": _num(stroke / detail_scale)},
        )
    for curve in lay.ring:
        ET.SubElement(layers[layer_of(curve)], f"{{{ns}}}path", {"class": curve.role, "d": svg_path_data(curve)})
    for curve in lay.pitch:
        ET.SubElement(details[layer_of(curve)], f"{{{ns}}}path", {"class": curve.role, "d": svg_path_data(curve)})
    for curve in lay.construction:
        ET.SubElement(details[CENTERLINE], f"{{{ns}}}path", {"class": curve.role, "d": svg_path_data(curve)})
    reach = _num(1.08 * lay.outer)
    ET.SubElement(
        layers[CENTERLINE],
        f"{{{ns}}}path",
        {"class": "axis", "d": f"M -{reach} 0 L {reach} 0 M 0 -{reach} L 0 {reach}"},
    )
    ET.SubElement(
        layers[CENTERLINE], f"{{{ns}}}circle", {"class": "circle", "cx": "0", "cy": "0", "r": _num(lay.pitch_radius)}
    )
    if lay.blank_radius is not None:
        blank = group(model, BLANK)
        ET.SubElement(blank, f"{{{ns}}}circle", {"cx": "0", "cy": "0", "r": _num(lay.blank_radius)})
    for i, (z, curves) in enumerate(lay.sections):
        sec = ET.SubElement(
            model,
            f"{{{ns}}}g",
            {
                "id": _section_name(z),
                "class": "section",
                "stroke": "#806000",
                "stroke-width": _num(stroke),
                "transform": f"translate({_num(i * step)},{_num(-step)})",
            },
        )
        for curve in curves:
            ET.SubElement(sec, f"{{{ns}}}path", {"class": layer_of(curve), "d": svg_path_data(curve)})
    text = ET.SubElement(
        svg,
        f"{{{ns}}}g",
        {"id": TEXT, "class": f"layer {TEXT}", "font-family": "sans-serif", "fill": "#000000", "font-size": _num(h)},
    )
    label = ET.SubElement(
        text,
        f"{{{ns}}}text",
        {"x": _num(origin[0] + detail_scale * xmin), "y": _num(-(origin[1] + detail_scale * ymax + h))},
    )
    label.text = f"{lay.detail_label} ({_num(detail_scale)}:1)"
    for i, line in enumerate([lay.title, *lay.lines]):
        node = ET.SubElement(
            text, f"{{{ns}}}text", {"x": _num(origin[0] + detail_scale * xmin), "y": _num(-(text_top - 1.6 * h * i))}
        )
        node.text = line
    for i, (z, _) in enumerate(lay.sections):
        node = ET.SubElement(
            text, f"{{{ns}}}text", {"x": _num(i * step - lay.outer), "y": _num(step + 1.2 * lay.outer)}
        )
        node.text = f"SECTION z = {z:.3f} mm"
    ET.indent(svg, space=" ")
    body = ET.tostring(svg, encoding="unicode", xml_declaration=False)
    path = Path(path)
    write_text_atomic(path, '<?xml version="1.0" encoding="UTF-8"?>\n' + body + "\n")
    if report is not None:
        report.update(info, paths=len(lay.ring), seconds=time.perf_counter() - t0)
    return path
