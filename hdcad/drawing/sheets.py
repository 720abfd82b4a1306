"""Shop drawings of the machined parts: views, dimensions with ISO 286 fits, tables, title block.

One landscape sheet per machined part (flexspline, circular spline, wave-generator cam), written
by matplotlib as SVG (``svg.fonttype = "none"``: the texts stay text) and as PDF from the same
figure. The figure's one axes spans the sheet in paper millimetres; every view is placed at one
standard scale (ISO 5455). What a sheet holds, and the standards it follows:

- the frame (ISO 5457: 20 mm filing margin on the left, 10 mm elsewhere) and the title block
  (ISO 7200, bottom right, 180 mm wide: part, design, material, scale, date, hdcad version,
  sheet size, the first-angle projection symbol of ISO 5456-2);
- the views of :mod:`hdcad.cad.views` (numpy polylines): the front view along −Z and the full
  section A–A through the axis, with the cutting plane marked in the front view (ISO 128-50).
  Visible edges are wide continuous lines, hidden edges narrow dashed lines, centre and pitch
  lines narrow chain lines, tangent edges narrow continuous lines; cut faces are hatched with
  narrow lines at 45° (ISO 128-20, line group 0.5: 0.5 mm and 0.25 mm);
- dimensions (ISO 129-1): narrow dimension and extension lines, filled arrowheads, the text above
  the line (left of a vertical line, read from the right), e.g. ``Ø60 K7 (+0.009/−0.021)``: the
  nominal size, the ISO 286 tolerance class and its limit deviations in mm (ISO 286-1 allows the
  class and the deviations together). Auxiliary (reference) dimensions are in parentheses;
- the fits table: for every fit of the part, the size, the class, its deviations and limits, the
  mating part with its tolerance, and the kind of fit (:mod:`hdcad.design.fits`);
- for toothed parts the tooth data table (the keys of
  :func:`hdcad.drawing.profiles.tooth_data_for`; for the FS also δ and λ) and the ISO 2203
  conventions: the pitch circle as a chain line, no tooth edges beyond the section plane;
- general notes (dimensions in mm, general tolerances, the tooth profile drawing, fillets, the
  material's condition).

Every dimension text is a ``<g id="dim-<id>">`` in the SVG (matplotlib ``gid``), every tooth data
value ``tooth-<key>``, every fits table row ``fit-<feature>-<column>``, every title block field
``title-<field>``, so a reader (or a test) finds them.

Text heights (ISO 3098-0): 2.5 mm for dimensions and tables, 3.5 mm for view labels, 5 mm for the
part's name. Fonts are the viewer's sans-serif (SVG) and DejaVu Sans embedded as TrueType (PDF).
"""

from __future__ import annotations

import datetime as _dt
import io
import math
import os
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import matplotlib
import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.patches import PathPatch, Polygon
from matplotlib.path import Path as MplPath

from .. import __version__
from ..design.fits import (
    FitSpec,
    GeometricTolerance,
    corner_radius_max,
    drive_fits,
    keyway_depth_tolerance,
    retention_tolerances,
    thread_minor_limits,
)
from ..design.materials import (
    CIRCULAR_SPLINE_MATERIAL,
    FLEXSPLINE_MATERIAL,
    WAVE_GENERATOR_MATERIAL,
    material,
)
from ..design.names import MACHINED_PARTS, TOOTHED_PARTS
from ..errors import SpecError
from ..fileio import write_text_atomic
from ..theory.wave import offset_outline, offset_pitch_curve

SHEET_SIZES = {"A3": (420.0, 297.0), "A4": (297.0, 210.0)}
"""Landscape sheet sizes [mm] (ISO 5457)."""
FILING_MARGIN, MARGIN = 20.0, 10.0
"""Frame margins [mm] (ISO 5457): left (filing) and the other three sides."""
TITLE_BLOCK = (180.0, 36.0)
"""Title block width and height [mm] (ISO 7200: 180 mm wide)."""
STANDARD_SCALES = (5.0, 2.0, 1.0, 0.5, 0.2, 0.1)
"""Scales tried, largest first (ISO 5455: 5:1, 2:1, 1:1, 1:2, 1:5, 1:10)."""
WIDE, NARROW, FRAME = 0.5, 0.25, 0.7
"""Line widths [mm] (ISO 128-20 line group 0.5; the frame 0.7 mm, ISO 5457)."""
TEXT, LABEL, TITLE = 2.5, 3.5, 5.0
"""Text heights [mm] (ISO 3098-0): dimensions and tables, view labels, the part's name."""
ARROW = (3.0, 1.0)
"""Arrowhead length and width [mm] (ISO 129-1: filled, about 15°)."""
HATCH_SPACING = 1.5
"""Distance between hatching lines [mm on paper] (ISO 128-50)."""
# MACHINED_PARTS get a sheet (the retaining plate only when the cam has one: drive_sheet_parts);
# TOOTHED_PARTS get tooth data and ISO 2203 sections without tooth lines beyond the cut.
PART_TITLES = {
    "flexspline": "Flexspline",
    "circular_spline": "Circular spline",
    "wave_generator_cam": "Wave generator cam",
    "wave_generator_retainer": "Wave generator retaining plate",
}
PART_MATERIALS = {
    "flexspline": FLEXSPLINE_MATERIAL,
    "circular_spline": CIRCULAR_SPLINE_MATERIAL,
    "wave_generator_cam": WAVE_GENERATOR_MATERIAL,
    "wave_generator_retainer": WAVE_GENERATOR_MATERIAL,
}
"""Default material of each machined part (:mod:`hdcad.design.materials`); the plate is the wave generator's."""
DRAWING_NUMBERS = {
    "flexspline": "FS",
    "circular_spline": "CS",
    "wave_generator_cam": "CAM",
    "wave_generator_retainer": "RET",
}
"""The drawing number of a part's sheet is ``<design>-<this>``."""
FEATURE_LABELS = {
    "fs_bore": "Rim bore",
    "fs_hub_pilot": "Hub pilot",
    "fs_hub_bore": "Hub bore",
    "fs_bolt_holes": "Hub holes",
    "cs_register": "Register",
    "cs_bolt_holes": "Bolt holes",
    "cam_outline": "Cam outline",
    "cam_shaft_bore": "Shaft bore",
    "cam_keyway": "Keyway width",
    "cam_seat_width": "Seat width",
    "retainer_bore": "Centre hole",
    "retainer_holes": "Screw holes",
}
"""Row labels of the fits table (the SVG ids keep the feature keys)."""
WIDTHS = frozenset({"cam_keyway", "cam_seat_width"})
"""Features whose size is a width, not a diameter."""
FRAME_HEIGHT = 5.0
"""Height [mm] of an ISO 1101 tolerance frame and of an ISO 5459 datum box (twice the text height)."""
CHARACTERISTICS = ("flatness", "parallelism", "total axial run-out")
"""The ISO 1101 characteristics a tolerance frame draws (its symbol as lines, so no font needs it)."""
GENERAL_TOLERANCES = "ISO 2768-f"
"""General tolerances for sizes without their own tolerance (ISO 2768-1, fine)."""

_PT = 72.0 / 25.4  # points per mm
_CAP = 0.72  # cap height / em of DejaVu Sans: a text height h [mm] needs a font size h/_CAP
_CHAR = 0.62  # mean advance / em (estimate for layout)
_LINESPACING = 1.3 * _CAP / 0.95  # matplotlib's line pitch is linespacing × the "lp" height (0.95 em): 1.3 cap heights
_MINUS = "\u2212"

TOOTH_LABELS: dict[str, tuple[str, str, str]] = {
    "profile": ("Tooth profile", "", ""),
    "tooth_count": ("Number of teeth", "z", ""),
    "module": ("Module", "m", "mm"),
    "pressure_angle_deg": ("Pressure angle", "α", "°"),
    "profile_shift": ("Profile shift coefficient", "x", ""),
    "pitch_diameter": ("Pitch diameter", "d", "mm"),
    "tip_diameter": ("Tip diameter", "da", "mm"),
    "root_diameter": ("Root diameter", "df", "mm"),
    "radial_deformation": ("Radial deformation", "δ", "mm"),
    "deviation_coefficient": ("Deviation coefficient", "λ", ""),
    "mating_tooth_count": ("Mating gear: number of teeth", "", ""),
}
"""Tooth data table rows: key → (label, symbol, unit). Keys outside this dict are listed after."""


class ViewLike(Protocol):
    """What the sheet reads of a view (:class:`hdcad.cad.views.View`): polylines in the view frame.

    Read-only members, so that a frozen dataclass satisfies it.
    """

    @property
    def visible(self) -> tuple[np.ndarray, ...]: ...

    @property
    def hidden(self) -> tuple[np.ndarray, ...]: ...

    @property
    def tangent(self) -> tuple[np.ndarray, ...]: ...

    @property
    def section(self) -> tuple[np.ndarray, ...]: ...

    @property
    def cut_angle(self) -> float | None: ...

    @property
    def bounds(self) -> tuple[float, float, float, float]: ...


# --------------------------------------------------------------------------------------------
# What goes on a sheet
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Dimension:
    """A dimension to draw: two measured points of one view and where the dimension line goes.

    The measured points are in the view frame [mm of the model]; the dimension measures their
    distance along the view's y (vertical) or x (horizontal), whichever is larger. The dimension
    line runs across that direction at
    ``base`` (the view-frame x of a vertical, y of a horizontal dimension; default: through the
    points) moved by ``offset`` [mm on paper, along +x or +y]; extension lines join the points to
    it. ``kind="leader"``: a leader from ``start`` (on the feature) to ``end`` (the knee), the text
    on a horizontal shoulder.

    Attributes:
        id: the key; the SVG group of the text is ``dim-<id>``.
        view: ``"front"`` or ``"section"``.
        start, end: the points [mm, view frame].
        nominal: the size [mm]; default the distance of the points.
        prefix, suffix: texts before and after the size (``"Ø"``, ``"8× Ø"``, ``" on PCD Ø17.34"``).
        fit: the ISO 286 fit: its class and deviations follow the size.
        deviations: (upper, lower) [mm] of a tolerance that is not an ISO 286 class.
        reference: an auxiliary dimension, shown in parentheses (no tolerance).
        kind: ``"linear"`` or ``"leader"``.
        text_at: where along the dimension line the text sits (0 to 1, from the lower or left end).
    """

    id: str
    view: str
    start: tuple[float, float]
    end: tuple[float, float]
    base: float | None = None
    offset: float = 0.0
    nominal: float | None = None
    prefix: str = ""
    suffix: str = ""
    fit: FitSpec | None = None
    deviations: tuple[float, float] | None = None
    reference: bool = False
    kind: str = "linear"
    text_at: float = 0.5

    @property
    def vertical(self) -> bool:
        """A vertical dimension (it measures along the view's y), else horizontal."""
        return abs(self.end[1] - self.start[1]) > abs(self.end[0] - self.start[0])

    @property
    def size(self) -> float:
        """The nominal size [mm]: given, else the distance of the points along the measured axis."""
        if self.nominal is not None:
            return float(self.nominal)
        if self.kind == "leader":
            return float(math.hypot(self.end[0] - self.start[0], self.end[1] - self.start[1]))
        return abs(self.end[1] - self.start[1]) if self.vertical else abs(self.end[0] - self.start[0])

    @property
    def text(self) -> str:
        """The dimension text, e.g. ``Ø60 K7 (+0.009/−0.021)``."""
        size = f"{self.prefix}{format_size(self.size)}"
        if self.reference:
            return f"({size}){self.suffix}"
        if self.fit is not None:
            devs = format_deviations(self.fit.upper_deviation_mm, self.fit.lower_deviation_mm)
            return f"{size} {self.fit.code} ({devs}){self.suffix}"
        if self.deviations is not None:
            return f"{size} ({format_deviations(*self.deviations)}){self.suffix}"
        return f"{size}{self.suffix}"


@dataclass(frozen=True)
class Construction:
    """A narrow line in one view [mm, view frame]: ``kind="chain"`` (centre line, pitch circle,
    bolt circle) or ``"thin"``, continuous (the roots of a thread, ISO 6410-1)."""

    view: str
    points: np.ndarray
    kind: str = "chain"


@dataclass(frozen=True)
class ToleranceFrame:
    """An ISO 1101 tolerance frame and its leader, the arrow on the toleranced face.

    Attributes:
        id: the key; the SVG groups are ``gtol-<id>`` (the value), ``gtol-<id>-datum`` (the
            datum letter) and ``gtol-<id>-symbol`` (the symbol's lines).
        view: ``"front"`` or ``"section"``.
        start: the arrow's tip on the face [mm, view frame]; offset: from there to the leader's end
            at the frame [mm on paper], so that the frame keeps its place at any scale. The frame lies
            right of the leader's end when the offset points right, else left of it.
        characteristic: one of :data:`CHARACTERISTICS`.
        value: the tolerance t [mm]; datum: its datum letter, "" for a form tolerance.
    """

    id: str
    view: str
    start: tuple[float, float]
    offset: tuple[float, float]
    characteristic: str
    value: float
    datum: str = ""

    @property
    def text(self) -> str:
        """The frame read as text: ``"flatness 0.011"``, ``"parallelism 0.016 A"``."""
        return " ".join(x for x in (self.characteristic, format_size(self.value), self.datum) if x)

    @property
    def width(self) -> float:
        """The frame's width [mm on paper]: the symbol cell, the value cell, the datum cell."""
        return FRAME_HEIGHT + text_width(format_size(self.value)) + 2.0 + (FRAME_HEIGHT if self.datum else 0.0)


@dataclass(frozen=True)
class DatumMark:
    """An ISO 5459 datum feature symbol: a filled triangle on the face, a line to a boxed letter.

    Attributes:
        letter: the datum (``"A"``); the SVG group of the letter is ``datum-<letter>``.
        view: the view; start: the triangle's base centre on the face [mm, view frame]; offset:
            from there to the box centre [mm on paper], the triangle pointing that way.
    """

    letter: str
    view: str
    start: tuple[float, float]
    offset: tuple[float, float]


@dataclass(frozen=True)
class TitleBlock:
    """The title block's fields.

    Attributes:
        design: the design's name; title: the part's name; number: the drawing number.
        date: ISO 8601 date; version: hdcad's version.
    """

    design: str
    title: str
    number: str
    date: str = field(default_factory=lambda: _dt.date.today().isoformat())
    version: str = __version__


def format_size(value: float) -> str:
    """A size in mm with up to 3 decimals and no trailing zeros (``60``, ``9.91``, ``46.554``)."""
    text = f"{value:.3f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text.replace("-", _MINUS)


def format_deviations(upper: float, lower: float) -> str:
    """Limit deviations in mm, 3 decimals, signed, zero as ``0``: ``+0.009/−0.021``, ``±0.008``."""

    def one(x: float) -> str:
        if abs(x) < 5e-7:
            return "0"
        return f"{'+' if x > 0 else _MINUS}{abs(x):.3f}"

    if abs(upper + lower) < 5e-7 and abs(upper) >= 5e-7:
        return f"±{abs(upper):.3f}"
    return f"{one(upper)}/{one(lower)}"


def parse_dimension_text(text: str) -> dict[str, Any]:
    """Read a dimension text back: {"count", "prefix", "nominal", "code", "upper", "lower",
    "reference", "rest"} (sizes in mm; count None for one feature).

    The inverse of :attr:`Dimension.text` for the forms it writes (``Ø60 K7 (+0.009/−0.021)``,
    ``46.554 (±0.008)``, ``(Ø63.525)``, ``8× Ø2.9 H13 (+0.140/0)`` and a second line
    ``PCD Ø17.34``, returned in ``rest``).

    Raises:
        SpecError: not a dimension text of this module.
    """
    import re

    first, _, more = text.replace(_MINUS, "-").partition("\n")
    pattern = (
        r"^(?P<ref>\()?(?:(?P<count>\d+)× )?(?P<prefix>[^0-9(]*?)(?P<nominal>-?\d+(?:\.\d+)?)\)?"
        r"(?: (?P<code>[A-Za-z]{1,2}\d{1,2}))?(?: \((?P<dev>[^)]*)\))?(?P<rest>.*)$"
    )
    match = re.match(pattern, first)
    if match is None:
        raise SpecError("is not a dimension text (size, ISO class, deviations)", key="text", value=text)
    out: dict[str, Any] = {
        "count": int(match["count"]) if match["count"] else None,
        "prefix": match["prefix"],
        "nominal": float(match["nominal"]),
        "code": match["code"],
        "upper": None,
        "lower": None,
        "reference": bool(match["ref"]),
        "rest": (match["rest"] + ("\n" + more if more else "")),
    }
    dev = match["dev"]
    if dev:
        if dev.startswith("±"):
            out["upper"], out["lower"] = float(dev[1:]), -float(dev[1:])
        else:
            up, lo = dev.split("/")
            out["upper"], out["lower"] = float(up), float(lo)
    return out


# --------------------------------------------------------------------------------------------
# Drawing primitives (paper millimetres)
# --------------------------------------------------------------------------------------------

_DASHED = (0, (12 * NARROW * _PT, 3 * NARROW * _PT))
_CHAIN = (0, (24 * NARROW * _PT, 3 * NARROW * _PT, 0.5 * NARROW * _PT, 3 * NARROW * _PT))


class _Paper:
    """The sheet's axes in paper mm, and the mapping of each view onto it."""

    def __init__(self, fig: Figure, size: tuple[float, float]):
        self.width, self.height = size
        self.ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
        self.ax.set_xlim(0.0, self.width)
        self.ax.set_ylim(0.0, self.height)
        self.ax.set_aspect("equal")
        self.ax.set_axis_off()
        self.scale = 1.0
        self.origins: dict[str, np.ndarray] = {}

    def to_paper(self, view: str, points) -> np.ndarray:
        pts = np.atleast_2d(np.asarray(points, dtype=float))
        return self.origins[view] + self.scale * pts

    def lines(self, lines, width: float, style="solid", gid: str | None = None, clip=None) -> None:
        if not lines:
            return
        coll = LineCollection(
            [np.asarray(line) for line in lines],
            colors="black",
            linewidths=width * _PT,
            linestyles=style,
            capstyle="round",
            joinstyle="round",
        )
        if gid:
            coll.set_gid(gid)
        if clip is not None:
            coll.set_clip_path(clip)
        self.ax.add_collection(coll)

    def text(
        self,
        xy,
        text: str,
        height: float = TEXT,
        *,
        gid: str | None = None,
        rotation: float = 0.0,
        ha: str = "left",
        va: str = "baseline",
        weight: str = "normal",
        linespacing: float = 1.2,
    ) -> None:
        self.ax.text(
            float(xy[0]),
            float(xy[1]),
            text,
            fontsize=height / _CAP * _PT,
            rotation=rotation,
            ha=ha,
            va=va,
            gid=gid,
            family="sans-serif",
            weight=weight,
            rotation_mode="anchor",
            linespacing=linespacing,
        )

    def arrow(self, tip, direction) -> None:
        """A filled arrowhead with its tip at ``tip`` pointing along ``direction``."""
        d = np.asarray(direction, dtype=float)
        d = d / float(np.hypot(*d))
        n = np.array([-d[1], d[0]])
        tip = np.asarray(tip, dtype=float)
        back = tip - ARROW[0] * d
        self.ax.add_patch(
            Polygon(
                [tip, back + 0.5 * ARROW[1] * n, back - 0.5 * ARROW[1] * n],
                closed=True,
                facecolor="black",
                edgecolor="none",
            )
        )


def text_width(text: str, height: float = TEXT) -> float:
    """Estimated width [mm] of a text of cap height ``height`` (its longest line)."""
    return max(len(line) for line in text.split("\n")) * _CHAR * height / _CAP


def _draw_dimension(paper: _Paper, dim: Dimension) -> None:
    p1, p2 = paper.to_paper(dim.view, [dim.start, dim.end])
    if dim.kind == "leader":
        side = 1.0 if p2[0] >= p1[0] else -1.0
        width = text_width(dim.text)
        knee_end = p2 + np.array([side * (width + 1.0), 0.0])
        paper.lines([[p1, p2, knee_end]], NARROW)
        paper.arrow(p1, p1 - p2)
        anchor = p2 + np.array([0.5 * side, 0.8])
        paper.text(
            anchor, dim.text, gid=f"dim-{dim.id}", ha="left" if side > 0 else "right", va="bottom", linespacing=1.5
        )
        return
    vertical = dim.vertical
    axis = 0 if vertical else 1  # the paper coordinate that places the dimension line
    base = p1[axis] if dim.base is None else float(paper.to_paper(dim.view, [(dim.base, dim.base)])[0][axis])
    at = base + dim.offset
    a, b = p1.copy(), p2.copy()
    a[axis] = b[axis] = at
    if (b - a)[1 - axis] < 0:
        a, b, p1, p2 = b, a, p2, p1
    extension = []
    for p, q in ((p1, a), (p2, b)):
        gap = q[axis] - p[axis]
        if abs(gap) > 1.0:
            sign = math.copysign(1.0, gap)
            start, end = p.copy(), q.copy()
            start[axis] += sign * 1.0
            end[axis] += sign * 2.0
            extension.append([start, end])
    paper.lines(extension, NARROW)
    length = float(np.hypot(*(b - a)))
    d = (b - a) / length
    words = dim.text
    room = length - 2.0 * ARROW[0] - 1.0
    inside = text_width(words) <= room
    up = np.array([-d[1], d[0]])  # left of a vertical line, above a horizontal one
    if inside or length >= 2.0 * ARROW[0] + 2.0:
        paper.lines([[a, b]], NARROW)
        paper.arrow(a, -d)
        paper.arrow(b, d)
    else:  # arrows outside, pointing in
        paper.lines([[a - 2.0 * ARROW[0] * d, b + 2.0 * ARROW[0] * d]], NARROW)
        paper.arrow(a, d)
        paper.arrow(b, -d)
    if inside:
        anchor = a + dim.text_at * (b - a) + 0.8 * up
        paper.text(anchor, words, gid=f"dim-{dim.id}", rotation=90.0 if vertical else 0.0, ha="center")
    elif dim.text_at >= 0.5:  # the text beyond the upper or right end of the line
        anchor = b + (2.0 * ARROW[0] + 1.0) * d + 0.8 * up
        paper.lines([[b, b + (2.0 * ARROW[0] + 1.5 + text_width(words)) * d]], NARROW)
        paper.text(anchor, words, gid=f"dim-{dim.id}", rotation=90.0 if vertical else 0.0, ha="left")
    else:  # beyond the lower or left end
        anchor = a - (2.0 * ARROW[0] + 1.0) * d + 0.8 * up
        paper.lines([[a, a - (2.0 * ARROW[0] + 1.5 + text_width(words)) * d]], NARROW)
        paper.text(anchor, words, gid=f"dim-{dim.id}", rotation=90.0 if vertical else 0.0, ha="right")


def _symbol_lines(characteristic: str, centre: np.ndarray) -> list[np.ndarray]:
    """The ISO 1101 symbol of a characteristic as line strings [paper mm], about 3 mm high."""
    c = np.asarray(centre, dtype=float)
    if characteristic == "flatness":  # a parallelogram
        pts = [(-1.7, -0.8), (0.8, -0.8), (1.7, 0.8), (-0.8, 0.8), (-1.7, -0.8)]
        return [c + np.array(pts)]
    if characteristic == "parallelism":  # two parallel lines at 60°
        return [c + np.array([(-1.3, -1.3), (0.2, 1.3)]), c + np.array([(-0.2, -1.3), (1.3, 1.3)])]
    if characteristic == "total axial run-out":  # two arrows at 45° on a common base line
        lines = [c + np.array([(-1.6, -1.3), (0.4, -1.3)])]
        for x in (-1.6, -0.2):
            tip = c + np.array([x + 1.9, 1.3])
            lines.append(np.array([c + np.array([x, -1.3]), tip]))
            lines.append(np.array([tip + np.array([-0.9, 0.0]), tip, tip + np.array([0.0, -0.9])]))
        return lines
    raise SpecError(f"tolerance frames draw {', '.join(CHARACTERISTICS)}", key="characteristic", value=characteristic)


def _draw_frame(paper: _Paper, frame: ToleranceFrame) -> None:
    """The leader (arrow on the face) and the frame beside its end, on the side away from the face."""
    p1 = paper.to_paper(frame.view, [frame.start])[0]
    p2 = p1 + np.asarray(frame.offset, dtype=float)
    paper.lines([[p1, p2]], NARROW)
    paper.arrow(p1, p1 - p2)
    side = 1.0 if frame.offset[0] >= 0.0 else -1.0
    h, w = FRAME_HEIGHT, frame.width
    x0 = p2[0] if side > 0 else p2[0] - w
    y0 = p2[1] - 0.5 * h
    cells = [x0, x0 + h, x0 + h + text_width(format_size(frame.value)) + 2.0]
    if frame.datum:
        cells.append(x0 + w)
    rules = [[(x0, y0), (x0 + w, y0), (x0 + w, y0 + h), (x0, y0 + h), (x0, y0)]]
    rules += [[(x, y0), (x, y0 + h)] for x in cells[1:-1]]
    paper.lines(rules, NARROW)
    paper.lines(
        _symbol_lines(frame.characteristic, np.array([x0 + 0.5 * h, y0 + 0.5 * h])),
        NARROW,
        gid=f"gtol-{frame.id}-symbol",
    )
    paper.text((cells[1] + 1.0, y0 + 0.5 * (h - TEXT)), format_size(frame.value), gid=f"gtol-{frame.id}")
    if frame.datum:
        paper.text((cells[2] + 0.5 * h, y0 + 0.5 * (h - TEXT)), frame.datum, gid=f"gtol-{frame.id}-datum", ha="center")


def _draw_datum(paper: _Paper, mark: DatumMark) -> None:
    """The filled datum triangle with its base on the face, the line to the box, the letter."""
    p1 = paper.to_paper(mark.view, [mark.start])[0]
    p2 = p1 + np.asarray(mark.offset, dtype=float)
    d = (p2 - p1) / float(np.hypot(*(p2 - p1)))
    n = np.array([-d[1], d[0]])
    apex = p1 + 2.6 * d
    paper.ax.add_patch(Polygon([p1 + 1.5 * n, p1 - 1.5 * n, apex], closed=True, facecolor="black", edgecolor="none"))
    h = FRAME_HEIGHT
    box_edge = p2 - 0.5 * h * d / max(abs(d[0]), abs(d[1]))
    paper.lines([[apex, box_edge]], NARROW)
    x0, y0 = p2[0] - 0.5 * h, p2[1] - 0.5 * h
    paper.lines([[(x0, y0), (x0 + h, y0), (x0 + h, y0 + h), (x0, y0 + h), (x0, y0)]], NARROW)
    paper.text((p2[0], y0 + 0.5 * (h - TEXT)), mark.letter, gid=f"datum-{mark.letter}", ha="center")


def _hatch(paper: _Paper, loops: Sequence[np.ndarray]) -> None:
    """Cut faces: an outline and narrow lines at 45°, clipped to the faces (even-odd)."""
    if not loops:
        return
    verts, codes = [], []
    for loop in loops:
        verts.extend(loop.tolist() + [loop[0].tolist()])
        codes.extend([MplPath.MOVETO] + [MplPath.LINETO] * (len(loop) - 1) + [MplPath.CLOSEPOLY])
    path = MplPath(np.asarray(verts), codes)
    patch = PathPatch(path, facecolor="none", edgecolor="none")
    paper.ax.add_patch(patch)
    pts = np.vstack(loops)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    span = float((hi - lo).sum())
    count = int(span / HATCH_SPACING * math.sqrt(0.5)) + 2
    c0 = float(lo[0] - hi[1])
    lines = []
    for k in range(count + 1):
        c = c0 + k * HATCH_SPACING * math.sqrt(2.0)
        # the line y = x − c across the box
        lines.append([(lo[0], lo[0] - c), (hi[0], hi[0] - c)])
    paper.lines(lines, NARROW, clip=patch)
    paper.lines([np.vstack([loop, loop[:1]]) for loop in loops], WIDE)


def _draw_view(paper: _Paper, name: str, view: ViewLike) -> None:
    def conv(lines):
        return [paper.to_paper(name, line) for line in lines]

    _hatch(paper, conv(view.section))
    paper.lines(conv(view.visible), WIDE, gid=f"view-{name}-visible")
    paper.lines(conv(view.hidden), NARROW, _DASHED, gid=f"view-{name}-hidden")
    if name == "front":
        paper.lines(conv(view.tangent), NARROW, gid=f"view-{name}-tangent")


def _table(
    paper: _Paper,
    x: float,
    y_top: float,
    widths: Sequence[float],
    rows: Sequence[Sequence[str]],
    gids: Sequence[Sequence[str | None]] | None = None,
    title: str | None = None,
    height: float = TEXT,
    header: bool = True,
) -> float:
    """A ruled table with its top-left corner at (x, y_top), cells wrapped to their column; returns
    its bottom y."""
    line = 1.3 * height
    y = y_top
    total = float(sum(widths))
    if title:
        paper.text((x + 1.2, y - 1.4 * line + 1.0), title, 1.2 * height, weight="bold")
        y -= 1.4 * line
    rules = [[(x, y), (x + total, y)]]
    for r, row in enumerate(rows):
        cells = [_wrap(cell, max(4, int((w - 2.0) / text_width("x", height)))) for w, cell in zip(widths, row)]
        n = max(len(c) for c in cells)
        row_h = n * line + 0.5 * height
        cx = x
        for c, (w, lines) in enumerate(zip(widths, cells)):
            gid = gids[r][c] if gids is not None else None
            paper.text(
                (cx + 1.0, y - 0.2 * height),
                "\n".join(lines),
                height,
                gid=gid,
                va="top",
                weight="bold" if header and r == 0 else "normal",
                linespacing=_LINESPACING,
            )
            cx += w
        y -= row_h
        rules.append([(x, y), (x + total, y)])
    cx = x
    top = y_top - (1.4 * line if title else 0.0)
    for w in [0.0, *widths]:
        cx += w
        rules.append([(cx, top), (cx, y)])
    paper.lines(rules, NARROW)
    return y


def _table_height(widths: Sequence[float], rows: Sequence[Sequence[str]], title: bool, height: float = TEXT) -> float:
    line = 1.3 * height
    total = 1.4 * line if title else 0.0
    for row in rows:
        n = max(len(_wrap(cell, max(4, int((w - 2.0) / text_width("x", height))))) for w, cell in zip(widths, row))
        total += n * line + 0.5 * height
    return total


def _projection_symbol(paper: _Paper, x: float, y: float, size: float = 8.0) -> None:
    """The first-angle projection symbol (ISO 5456-2): a truncated cone seen from the side (left)
    and from its small end (right)."""
    h = size
    d_big, d_small, length = h, 0.5 * h, 0.9 * h
    side = [
        (x, y + 0.5 * (h - d_big)),
        (x, y + 0.5 * (h + d_big)),
        (x + length, y + 0.5 * (h + d_small)),
        (x + length, y + 0.5 * (h - d_small)),
        (x, y + 0.5 * (h - d_big)),
    ]
    paper.lines([side], NARROW)
    cx, cy = x + length + 0.9 * h, y + 0.5 * h
    t = np.linspace(0.0, 2.0 * math.pi, 73)
    circles = [np.column_stack([cx + 0.5 * d * np.cos(t), cy + 0.5 * d * np.sin(t)]) for d in (d_big, d_small)]
    paper.lines(circles, NARROW)
    paper.lines(
        [
            [(cx - 0.65 * h, cy), (cx + 0.65 * h, cy)],
            [(cx, cy - 0.65 * h), (cx, cy + 0.65 * h)],
            [(x - 0.15 * h, cy), (x + length + 0.15 * h, cy)],
        ],
        NARROW,
        _CHAIN,
    )


def _title_block(
    paper: _Paper, tb: TitleBlock, part_title: str, material_text: str, scale_text: str, sheet: str
) -> None:
    """ISO 7200 fields: title, design and drawing number on top; material, scale, sheet; date,
    generator and the projection symbol at the bottom."""
    w, h = TITLE_BLOCK
    x0, y0 = paper.width - MARGIN - w, MARGIN
    low, mid = 8.0, 8.0
    top = h - low - mid
    xs = (x0 + 60.0, x0 + 120.0, x0 + 150.0)
    rules = [
        [(x0, y0 + h), (x0 + w, y0 + h)],
        [(x0, y0), (x0, y0 + h)],
        [(x0, y0 + low), (x0 + w, y0 + low)],
        [(x0, y0 + low + mid), (x0 + w, y0 + low + mid)],
        [(xs[0], y0), (xs[0], y0 + low)],
        [(xs[1], y0), (xs[1], y0 + low + mid)],
        [(xs[2], y0 + low), (xs[2], y0 + low + mid)],
        [(x0 + 110.0, y0 + low + mid), (x0 + 110.0, y0 + h)],
        [(x0 + 110.0, y0 + low + mid + 0.5 * top), (x0 + w, y0 + low + mid + 0.5 * top)],
    ]
    paper.lines(rules, NARROW)

    def field(x, y, cell_h, label, value, gid, height=TEXT):
        paper.text((x + 1.0, y + cell_h - 2.3), label, 1.6)
        paper.text((x + 1.0, y + 1.4), value, height, gid=f"title-{gid}")

    title_h = TITLE if text_width(part_title, TITLE) <= 108.0 else LABEL  # ISO 3098 heights: 5, else 3.5
    field(x0, y0 + low + mid, top, "Title", part_title, "part", title_h)
    field(x0 + 110.0, y0 + low + mid + 0.5 * top, 0.5 * top, "Design", tb.design, "design")
    field(x0 + 110.0, y0 + low + mid, 0.5 * top, "Drawing number", tb.number, "number")
    field(x0, y0 + low, mid, "Material", material_text, "material", 2.2)
    field(xs[1], y0 + low, mid, "Scale", scale_text, "scale")
    field(xs[2], y0 + low, mid, "Sheet", sheet, "sheet")
    field(x0, y0, low, "Date", tb.date, "date")
    field(xs[0], y0, low, "Generated by", f"hdcad {tb.version}", "version")
    paper.text((xs[1] + 1.0, y0 + low - 2.3), "Projection (ISO 5456-2, first angle)", 1.6)
    _projection_symbol(paper, xs[1] + 34.0, y0 + 0.8, 4.6)


def scale_text(scale: float) -> str:
    """``2:1``, ``1:1``, ``1:2``."""
    return f"{scale:g}:1" if scale >= 1.0 else f"1:{1.0 / scale:g}"


def _extents(
    dimensions: Sequence[Dimension],
    view: str,
    box: tuple[float, float, float, float],
    scale: float,
    least: float = 9.0,
    marks: Sequence[ToleranceFrame | DatumMark] = (),
) -> tuple[float, float, float, float]:
    """How far [paper mm] the view's dimensions (and tolerance frames and datum marks) reach beyond
    its box, (left, right, bottom, top), at least ``least`` (centre lines, arrows) on every side;
    above the section also its label (A–A) over them."""
    x0, y0, x1, y1 = (scale * v for v in box)
    left = right = bottom = top = least
    items_top = 0.0
    for mark in marks:
        if mark.view != view:
            continue
        ex, ey = scale * mark.start[0] + mark.offset[0], scale * mark.start[1] + mark.offset[1]
        if isinstance(mark, ToleranceFrame):
            lo_x, hi_x = (ex, ex + mark.width) if mark.offset[0] >= 0.0 else (ex - mark.width, ex)
        else:
            lo_x, hi_x = ex - 0.5 * FRAME_HEIGHT, ex + 0.5 * FRAME_HEIGHT
        left, right = max(left, x0 - lo_x), max(right, hi_x - x1)
        bottom, items_top = max(bottom, y0 - (ey - 0.5 * FRAME_HEIGHT)), max(items_top, ey + 0.5 * FRAME_HEIGHT - y1)
    reach = TEXT + 2.5  # the text beside a dimension line, and the extension lines' overshoot
    for dim in dimensions:
        if dim.view != view:
            continue
        if dim.kind == "leader":
            kx, ky = scale * dim.end[0], scale * dim.end[1]
            width = text_width(dim.text) + 2.0
            tx0, tx1 = (kx - width, kx) if dim.end[0] < dim.start[0] else (kx, kx + width)
            left, right = max(left, x0 - tx0), max(right, tx1 - x1)
            lines = dim.text.count("\n") + 1
            bottom, items_top = max(bottom, y0 - ky), max(items_top, ky + 1.5 * TEXT * lines + 2.0 - y1)
            continue
        axis = 0 if dim.vertical else 1
        lo, hi = sorted((scale * dim.start[1 - axis], scale * dim.end[1 - axis]))
        beyond = 2.0 * ARROW[0] + 1.5 + text_width(dim.text)
        outside = text_width(dim.text) > hi - lo - 2.0 * ARROW[0] - 1.0
        if dim.vertical:
            at = scale * (dim.start[0] if dim.base is None else dim.base) + dim.offset
            left, right = max(left, x0 - (at - reach)), max(right, at + 2.0 - x1)
            if outside:
                bottom, items_top = (
                    (max(bottom, y0 - (lo - beyond)), items_top)
                    if dim.text_at < 0.5
                    else (bottom, max(items_top, hi + beyond - y1))
                )
        else:
            at = scale * (dim.start[1] if dim.base is None else dim.base) + dim.offset
            bottom, items_top = max(bottom, y0 - (at - 2.0)), max(items_top, at + reach - y1)
            if outside:
                left, right = (
                    (max(left, x0 - (lo - beyond)), right)
                    if dim.text_at < 0.5
                    else (left, max(right, hi + beyond - x1))
                )
    top = max(top, items_top)
    if view == "section":
        top = max(top, items_top + LABEL + 4.0)
    return left + 2.0, right + 2.0, bottom + 2.0, top + 2.0


def _items_top(
    dimensions: Sequence[Dimension],
    marks: Sequence[ToleranceFrame | DatumMark],
    view: str,
    box: tuple[float, float, float, float],
    scale: float,
) -> float:
    """How far [paper mm] the view's dimensions and marks reach above its box (0 if none)."""
    top = _extents(dimensions, view, box, scale, least=0.0, marks=marks)[3] - 2.0
    return max(0.0, top - (LABEL + 4.0 if view == "section" else 0.0))


def _layout(
    views: Mapping[str, ViewLike],
    dimensions: Sequence[Dimension],
    region: tuple[float, float, float, float],
    gap: float,
    scale: float | None,
    marks: Sequence[ToleranceFrame | DatumMark] = (),
) -> tuple[float, dict[str, np.ndarray]]:
    """The largest standard scale at which the front view and the section fit side by side in
    ``region`` (x0, y0, x1, y1) [paper mm] with their dimensions; the views' origins.

    Raises:
        SpecError: no standard scale fits.
    """
    x0, y0, x1, y1 = region
    names = ("front", "section")
    boxes = {n: views[n].bounds for n in names}
    for s in [scale] if scale is not None else list(STANDARD_SCALES):
        ext = {n: _extents(dimensions, n, boxes[n], s, marks=marks) for n in names}
        widths = [(boxes[n][2] - boxes[n][0]) * s + ext[n][0] + ext[n][1] for n in names]
        below = max(ext[n][2] + (0.5 * (boxes[n][1] + boxes[n][3]) - boxes[n][1]) * s for n in names)
        above = max(ext[n][3] + (boxes[n][3] - 0.5 * (boxes[n][1] + boxes[n][3])) * s for n in names)
        if sum(widths) + gap <= x1 - x0 and below + above <= y1 - y0:
            break
    else:
        raise SpecError(
            "the part does not fit the sheet at any standard scale down to 1:10; use a larger sheet",
            key="sheet",
            value=None,
        )
    x = x0 + 0.5 * (x1 - x0 - sum(widths) - gap)
    cy = y0 + below + 0.5 * (y1 - y0 - below - above)
    origins = {}
    for n, width in zip(names, widths):
        bx0, by0, bx1, by1 = boxes[n]
        origins[n] = np.array([x + ext[n][0] - bx0 * s, cy - 0.5 * (by0 + by1) * s])
        x += width + gap
    return s, origins


def _cutting_plane(paper: _Paper, angle: float | None, radius: float) -> None:
    """The cutting plane A–A in the front view: chain line with wide ends, arrows, letters."""
    if angle is None:
        return
    u = np.array([math.cos(angle), math.sin(angle)])
    look = np.array([math.sin(angle), -math.cos(angle)])  # the viewing direction of the section
    reach = radius + 6.0 / paper.scale
    ends = paper.to_paper("front", [-reach * u, reach * u])
    paper.lines([ends], NARROW, _CHAIN)
    for end, sign in ((ends[0], -1.0), (ends[1], 1.0)):
        inner = end - sign * 5.0 * u
        paper.lines([[end, inner]], WIDE)
        tip = end + 7.0 * look
        paper.lines([[end, tip]], NARROW)
        paper.arrow(tip, look)
        paper.text(tip + 2.0 * look + 1.5 * sign * u, "A", LABEL, ha="center", va="center")


def write_part_sheet(
    path_svg,
    path_pdf,
    *,
    part: str,
    views: Mapping[str, ViewLike],
    dimensions: Sequence[Dimension],
    fits: Mapping[str, FitSpec],
    material: str,
    tooth_table: Mapping[str, Any] | None,
    title_block: TitleBlock,
    notes: Sequence[str] = (),
    construction: Sequence[Construction] = (),
    profile_table: Sequence[tuple[float, ...]] | None = None,
    section_table: Sequence[tuple[float, float, float]] | None = None,
    sheet: str = "A3",
    scale: float | None = None,
    frames: Sequence[ToleranceFrame] = (),
    datums: Sequence[DatumMark] = (),
    profile_columns: Sequence[tuple[str, str]] = (("Radius r", "outline"),),
    profile_title: str = "Cam outline (φ from the major axis)",
) -> dict[str, Any]:
    """Write one part's sheet as SVG and PDF (the same figure).

    Args:
        path_svg, path_pdf: the files (their folders must exist); written atomically.
        part: ``"flexspline"``, ``"circular_spline"`` or ``"wave_generator_cam"`` (or any name).
        views: ``{"front": view, "section": view}`` (:func:`hdcad.cad.views.standard_views`).
        dimensions: what to dimension (:func:`part_dimensions` makes them for the drive's parts).
        fits: the part's fits, for the fits table (:func:`hdcad.design.fits.drive_fits`).
        material: the material text of the title block.
        tooth_table: tooth data (:func:`hdcad.drawing.profiles.tooth_data_for`) or None.
        title_block: the title block's fields.
        notes: general notes, one sentence each.
        construction: centre, pitch and bolt-circle lines, thread roots.
        profile_table: (polar angle [°], radius [mm], …) rows of a non-circular outline (the cam),
            one radius per entry of ``profile_columns`` ((column title, SVG id prefix): the cell of
            angle a is ``<prefix>-<a>``), under ``profile_title``.
        section_table: (z, tip diameter, root diameter) [mm] rows of a tooth that changes along the
            face width (the coning-compensated flexspline), z as in the section view.
        sheet: ``"A3"`` or ``"A4"`` (landscape).
        scale: a scale to use; default the largest standard scale that fits.
        frames: ISO 1101 tolerance frames; datums: ISO 5459 datum feature symbols.
    Returns:
        {"svg": Path, "pdf": Path, "scale": float, "sheet": str, "layout": str, "dimensions": {id: text},
        "tolerances": {frame id: text}}.
    Raises:
        SpecError: unknown sheet, a view missing, a dimension or mark naming no view of the sheet,
            or the part does not fit the sheet.
    """
    if sheet not in SHEET_SIZES:
        raise SpecError(f"sheet sizes are {', '.join(SHEET_SIZES)} (landscape)", key="sheet", value=sheet)
    if "front" not in views or "section" not in views:
        raise SpecError(
            "needs the views 'front' and 'section' (hdcad.cad.views.standard_views)", key="views", value=sorted(views)
        )
    for dim in dimensions:
        if dim.view not in ("front", "section"):
            raise SpecError(
                "a dimension must name a view of the sheet ('front' or 'section')",
                key=f"dimension.{dim.id}",
                value=dim.view,
            )
    marks: list[ToleranceFrame | DatumMark] = [*frames, *datums]
    for mark in marks:
        name = mark.id if isinstance(mark, ToleranceFrame) else mark.letter
        if mark.view not in ("front", "section"):
            raise SpecError(
                "a tolerance frame or datum must name a view of the sheet ('front' or 'section')",
                key=f"mark.{name}",
                value=mark.view,
            )
        if isinstance(mark, ToleranceFrame) and mark.characteristic not in CHARACTERISTICS:
            raise SpecError(
                f"tolerance frames draw {', '.join(CHARACTERISTICS)}", key=f"mark.{name}", value=mark.characteristic
            )
    size = SHEET_SIZES[sheet]
    w, h = size
    fig = Figure(figsize=(w / 25.4, h / 25.4))
    paper = _Paper(fig, size)
    paper.lines(
        [
            [
                (FILING_MARGIN, MARGIN),
                (w - MARGIN, MARGIN),
                (w - MARGIN, h - MARGIN),
                (FILING_MARGIN, h - MARGIN),
                (FILING_MARGIN, MARGIN),
            ]
        ],
        FRAME,
    )
    # the blocks: tooth data and outline tables (right), notes, fits table (bottom left), title block
    tables: list[tuple[str, list[float], list[list[str]], list[list[str | None]], bool]] = []
    if tooth_table:
        keys = [k for k in TOOTH_LABELS if k in tooth_table] + [
            k for k in tooth_table if k not in TOOTH_LABELS and k != "part"
        ]
        rows = [
            [
                TOOTH_LABELS.get(k, (k.replace("_", " "), "", ""))[0],
                TOOTH_LABELS.get(k, ("", "", ""))[1],
                format_tooth_value(tooth_table[k], TOOTH_LABELS.get(k, ("", "", ""))[2]),
            ]
            for k in keys
        ]
        tooth_gids: list[list[str | None]] = [[None, None, f"tooth-{k}"] for k in keys]
        tables.append(("Tooth data", [44.0, 8.0, 46.0], rows, tooth_gids, False))
    if section_table:
        rows = [["z [mm]", "da [mm]", "df [mm]"]]
        rows += [[f"{z:.3f}", f"{da:.4f}", f"{df:.4f}"] for z, da, df in section_table]
        head: list[str | None] = [None, None, None]
        sec_gids = [head] + [
            [f"section-{i}-z", f"section-{i}-da", f"section-{i}-df"] for i in range(len(section_table))
        ]
        tables.append(("Teeth along the face width", [32.0, 33.0, 33.0], rows, sec_gids, True))
    if profile_table:
        titles = [title for title, _ in profile_columns]
        rows = [["Polar angle φ", *titles]] + [
            [f"{row[0]:g}°", *(f"{r:.3f} mm" for r in row[1:])] for row in profile_table
        ]
        none_row: list[str | None] = [None] * (1 + len(titles))
        gids = [none_row] + [
            [None, *(f"{prefix}-{row[0]:g}" for _, prefix in profile_columns)] for row in profile_table
        ]
        cell = 98.0 / (1 + len(titles))
        tables.append((profile_title, [cell] * (1 + len(titles)), rows, gids, True))
    fit_rows, fit_gids = _fit_rows(fits)
    fit_widths = _column_widths(fit_rows, TEXT, w - MARGIN - TITLE_BLOCK[0] - FILING_MARGIN - 6.0)
    fits_h = _table_height(fit_widths, fit_rows, True, TEXT)
    bottom = MARGIN + max(TITLE_BLOCK[1], fits_h + 3.0) + 4.0
    column_w = 98.0
    note_lines = [f"{i}. {note}" for i, note in enumerate(notes, 1)]
    layouts = []
    # A: a column on the right holds the tables and the notes; the views left of it
    col_x = w - MARGIN - column_w - 2.0
    col_h = sum(_table_height(t[1], t[2], True) + 4.0 for t in tables) + _notes_height(note_lines, column_w)
    if col_h <= h - MARGIN - bottom:
        layouts.append(("column", (FILING_MARGIN + 4.0, bottom, col_x - 4.0, h - MARGIN - 4.0)))
    # B: a band at the top holds the tables, their rows in two halves side by side (right), and the
    # notes (left); the views below it
    band_tables = [_two_up(*t) for t in tables]
    band_w = max([sum(t[1]) for t in band_tables], default=0.0)
    band_notes_w = w - MARGIN - FILING_MARGIN - 8.0 - band_w
    band_h = (
        max(sum(_table_height(t[1], t[2], True) + 3.0 for t in band_tables), _notes_height(note_lines, band_notes_w))
        + 4.0
    )
    layouts.append(("band", (FILING_MARGIN + 4.0, bottom, w - MARGIN - 4.0, h - MARGIN - band_h - 2.0)))
    best = None
    for name, region in layouts:
        try:
            found = _layout(views, dimensions, region, 12.0, scale, marks)
        except SpecError:
            continue
        if best is None or found[0] > best[1][0]:
            best = (name, found)
    if best is None:
        raise SpecError(
            "the part does not fit the sheet at any standard scale down to 1:10; use a larger sheet",
            key="sheet",
            value=sheet,
        )
    arrangement, (s, origins) = best
    paper.scale, paper.origins = s, origins
    y_top = h - MARGIN - 3.0
    if arrangement == "column":
        for title, widths, rows, gids, header in tables:
            y_top = _table(paper, col_x, y_top, widths, rows, gids, title=title, header=header) - 4.0
        _notes(paper, col_x, y_top, note_lines, column_w)
    else:
        x = w - MARGIN - 2.0 - band_w
        for title, widths, rows, gids, header in band_tables:
            y_top = _table(paper, x, y_top, widths, rows, gids, title=title, header=header) - 3.0
        _notes(paper, FILING_MARGIN + 3.0, h - MARGIN - 3.0, note_lines, band_notes_w)
    _table(
        paper,
        FILING_MARGIN + 3.0,
        MARGIN + fits_h + 3.0,
        fit_widths,
        fit_rows,
        fit_gids,
        title="Limits and fits (ISO 286-1), mm",
        height=TEXT,
    )
    # views, centre lines, the cutting plane, dimensions
    for name in ("front", "section"):
        _draw_view(paper, name, views[name])
    for line in construction:
        paper.lines([paper.to_paper(line.view, line.points)], NARROW, _CHAIN if line.kind == "chain" else "solid")
    fb, sb = views["front"].bounds, views["section"].bounds
    _cutting_plane(paper, views["section"].cut_angle, max(abs(v) for v in fb))
    top = paper.to_paper("section", [(0.5 * (sb[0] + sb[2]), sb[3])])[0]
    above = _items_top(dimensions, marks, "section", sb, s)
    paper.text(top + np.array([0.0, max(7.0, above + 3.0)]), "A–A", LABEL, ha="center", gid="label-section")
    texts = {}
    for dim in dimensions:
        _draw_dimension(paper, dim)
        texts[dim.id] = dim.text
    for frame in frames:
        _draw_frame(paper, frame)
    for mark in datums:
        _draw_datum(paper, mark)
    _title_block(paper, title_block, PART_TITLES.get(part, part), _short(material, 62), scale_text(s), sheet)
    svg, pdf = io.BytesIO(), io.BytesIO()
    meta_title = f"{title_block.design}: {PART_TITLES.get(part, part)}"
    with matplotlib.rc_context(
        {
            "svg.fonttype": "none",
            "pdf.fonttype": 42,
            "svg.hashsalt": part,
            "lines.scale_dashes": False,
            "path.simplify": False,
        }
    ):
        fig.savefig(svg, format="svg", metadata={"Date": None, "Title": meta_title})
        fig.savefig(
            pdf,
            format="pdf",
            metadata={"CreationDate": None, "Title": meta_title, "Creator": f"hdcad {title_block.version}"},
        )
    path_svg, path_pdf = Path(path_svg), Path(path_pdf)
    write_text_atomic(path_svg, svg.getvalue().decode("utf-8"))
    _write_bytes_atomic(path_pdf, pdf.getvalue())
    return {
        "svg": path_svg,
        "pdf": path_pdf,
        "scale": s,
        "sheet": sheet,
        "layout": arrangement,
        "dimensions": texts,
        "tolerances": {frame.id: frame.text for frame in frames},
    }


def _two_up(title: str, widths: list[float], rows: list[list[str]], gids: list[list[str | None]], header: bool):
    """The same table with its rows in two halves side by side (the header, if any, repeated)."""
    head, head_gids = (rows[:1], gids[:1]) if header else ([], [])
    body, body_gids = rows[len(head) :], gids[len(head) :]
    half = (len(body) + 1) // 2
    blank = [""] * len(widths)
    none: list[str | None] = [None] * len(widths)
    new_rows = [h + h for h in head]
    new_gids = [g + g for g in head_gids]
    for i in range(half):
        j = i + half
        new_rows.append(body[i] + (body[j] if j < len(body) else blank))
        new_gids.append(body_gids[i] + (body_gids[j] if j < len(body) else none))
    return title, widths + widths, new_rows, new_gids, header


def _fit_rows(fits: Mapping[str, FitSpec]) -> tuple[list[list[str]], list[list[str | None]]]:
    rows = [["Feature", "Size", "Limits", "Mates with", "Its size", "Fit"]]
    gids: list[list[str | None]] = [[None] * 6]
    for name, spec in fits.items():
        if spec.mating_code is not None:
            mate = f"{format_size(spec.mating_nominal)} {spec.mating_code}"
        elif spec.mating_lower_deviation_mm is None:
            mate = f"d ≤ {format_size(spec.mating_nominal + (spec.mating_upper_deviation_mm or 0.0))}"
        else:
            mate = (
                f"{format_size(spec.mating_nominal)} "
                f"({format_deviations(spec.mating_upper_deviation_mm or 0.0, spec.mating_lower_deviation_mm)})"
            )
        count = f"{spec.count}× " if spec.count > 1 else ""
        sign = "" if name in WIDTHS else "Ø"
        tol = spec.code or f"({format_deviations(spec.upper_deviation_mm, spec.lower_deviation_mm)})"
        rows.append(
            [
                FEATURE_LABELS.get(name, name),
                f"{count}{sign}{format_size(spec.nominal)} {tol}",
                f"{format_size(spec.lower_limit)} / {format_size(spec.upper_limit)}",
                spec.mating,
                mate,
                f"{spec.fit_code} {spec.kind}".strip(),
            ]
        )
        gids.append([f"fit-{name}-{col}" for col in ("feature", "size", "limits", "mating", "mate", "kind")])
    return rows, gids


def _column_widths(rows: Sequence[Sequence[str]], height: float, available: float, least: float = 20.0) -> list[float]:
    """Column widths [mm] that fit every cell on one line; when the table would be wider than
    ``available``, the widest columns are shrunk together (their cells wrap), none below ``least``."""
    widths = [max(text_width(row[c], height) for row in rows) + 2.5 for c in range(len(rows[0]))]
    while sum(widths) > available + 1e-9:
        top = max(widths)
        if top <= least + 1e-9:
            break
        widest = [c for c, w in enumerate(widths) if w >= top - 1e-9]
        below = max([w for w in widths if w < top - 1e-9], default=least)
        target = max(below, least, top - (sum(widths) - available) / len(widest))
        for c in widest:
            widths[c] = target
    return widths


def _notes_height(lines: Sequence[str], width: float) -> float:
    if not lines:
        return 0.0
    chars = max(10, int((width - 4.0) / text_width("x", TEXT)))
    return 8.0 + 1.3 * TEXT * sum(len(_wrap(line, chars)) for line in lines) + 0.6 * TEXT * len(lines)


def _notes(paper: _Paper, x: float, y_top: float, lines: Sequence[str], width: float) -> None:
    if not lines:
        return
    paper.text((x + 1.5, y_top - 3.5), "Notes", LABEL * 0.8, weight="bold")
    y = y_top - 9.0
    chars = max(10, int((width - 4.0) / text_width("x", TEXT)))
    for i, line in enumerate(lines, 1):
        wrapped = _wrap(line, chars)
        paper.text((x + 1.5, y + TEXT), "\n".join(wrapped), TEXT, gid=f"note-{i}", va="top", linespacing=_LINESPACING)
        y -= 1.3 * TEXT * len(wrapped) + 0.6 * TEXT


def _write_bytes_atomic(path: Path, data: bytes) -> None:
    if not path.parent.is_dir():
        raise SpecError("the folder does not exist; create it first", key="path", value=str(path))
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _wrap(text: str, width: int) -> list[str]:
    """Lines of at most ``width`` characters; a standard's name (``ISO 2768-f``) and a number with
    its unit stay on one line."""
    import re
    import textwrap

    kept = re.sub(r"\b(ISO|DIN|IEC) (?=\d)", "\\1\u00a0", text)
    return textwrap.wrap(kept, width, break_on_hyphens=False) or [""]


def _short(text: str, n: int) -> str:
    return text if len(text) <= n else text[: n - 1] + "…"


def format_tooth_value(value: Any, unit: str = "") -> str:
    """A tooth-data value as the table shows it: numbers to 4 decimals (no trailing zeros), None as
    ``–`` (the conjugate flexspline tooth has no profile shift)."""
    if value is None:
        return "–"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    if isinstance(value, int):
        text = str(value)
    else:
        text = f"{value:.4f}".rstrip("0").rstrip(".").replace("-", _MINUS)
    return f"{text} {unit}".strip() if unit and unit != "°" else f"{text}{unit}"


# --------------------------------------------------------------------------------------------
# The drive's three machined parts
# --------------------------------------------------------------------------------------------


def _circle(radius: float, n: int = 361) -> np.ndarray:
    t = np.linspace(0.0, 2.0 * math.pi, n)
    return np.column_stack([radius * np.cos(t), radius * np.sin(t)])


def cam_axes(wg_curve, cam_offset: float) -> tuple[float, float]:
    """The cam outline's major and minor axes [mm]: twice the outline's radius on the major axis
    (θ = 0, +Y) and on the minor axis (θ = π/2), the inward offset ``cam_offset`` of the wave
    generator's pitch curve (:mod:`hdcad.theory.wave`)."""
    pts = offset_pitch_curve(wg_curve, cam_offset, np.array([0.0, 0.5 * math.pi]))
    r = np.hypot(pts[:, 0], pts[:, 1])
    return 2.0 * float(r[0]), 2.0 * float(r[1])


def cam_outline_table(wg_curve, cam_offset: float, step_deg: float = 10.0) -> list[tuple[float, float]]:
    """(polar angle φ [°] from the major axis, radius [mm]) of the cam outline, φ = 0 to 90° (the
    outline is symmetric about both axes); radii interpolated on 7200 outline points."""
    pts = offset_outline(wg_curve, cam_offset, 7200)
    phi = np.degrees(np.arctan2(-pts[:, 0], pts[:, 1])) % 360.0  # polar angle from +Y, counter-clockwise
    r = np.hypot(pts[:, 0], pts[:, 1])
    order = np.argsort(phi)
    phi, r = phi[order], r[order]
    angles = np.arange(0.0, 90.0 + 1e-9, step_deg)
    radii = np.interp(angles, np.concatenate([phi - 360.0, phi]), np.concatenate([r, r]))
    return [(float(a), round(float(v), 4)) for a, v in zip(angles, radii)]


def part_dimensions(
    part: str,
    dims,
    fits: Mapping[str, FitSpec],
    views: Mapping[str, ViewLike],
    *,
    tooth_table: Mapping[str, Any] | None = None,
    cam_axes_mm: tuple[float, float] | None = None,
) -> tuple[list[Dimension], list[Construction]]:
    """The dimensions and centre lines of one of the drive's machined parts.

    Args:
        part: one of :data:`MACHINED_PARTS`.
        dims: the drive's :class:`~hdcad.design.drive.DriveDimensions`.
        fits: :func:`hdcad.design.fits.drive_fits` of the drive.
        views: the part's views (the section's cutting angle places the bolt-hole leader).
        tooth_table: the part's tooth data (tip and pitch diameters) for toothed parts.
        cam_axes_mm: the cam's (major, minor) axes (:func:`cam_axes`), for the cam.
    Returns:
        (dimensions, construction lines), in the view frames of :mod:`hdcad.cad.views`.
    Raises:
        SpecError: an unknown part, or the data a part needs is missing.
    """
    cut = views["section"].cut_angle or 0.5 * math.pi
    sb = views["section"].bounds
    z_lo, z_hi = sb[0], sb[2]
    cons: list[Construction] = [Construction("section", np.array([[z_lo - 3.0, 0.0], [z_hi + 3.0, 0.0]]))]
    out: list[Dimension] = []
    r_out = max(abs(v) for v in views["front"].bounds)
    cons.append(Construction("front", np.array([[-r_out - 3.0, 0.0], [r_out + 3.0, 0.0]])))
    cons.append(Construction("front", np.array([[0.0, -r_out - 3.0], [0.0, r_out + 3.0]])))
    if part in ("flexspline", "circular_spline"):
        if not tooth_table:
            raise SpecError("a toothed part needs its tooth data (tooth_data_for)", key="tooth_table", value=part)
        r_pitch = 0.5 * float(tooth_table["pitch_diameter"])
        r_tip = 0.5 * float(tooth_table["tip_diameter"])
        cons.append(Construction("front", _circle(r_pitch)))
    if part == "flexspline":
        cup = dims.cup
        L, b = cup.cup_length, cup.face_width
        rb, rwo = 0.5 * cup.inner_diameter, 0.5 * cup.inner_diameter + cup.wall_thickness
        rh, rhb = 0.5 * cup.hub_diameter, 0.5 * cup.bore_diameter
        z_left = -float(getattr(cup, "pilot_height", 0.0))
        out += [
            Dimension("fs_bore", "section", (L - 0.5 * b, -rb), (L - 0.5 * b, rb), prefix="Ø", fit=fits["fs_bore"]),
            Dimension(
                "fs_tip_diameter",
                "section",
                (L, -r_tip),
                (L, r_tip),
                base=L,
                offset=12.0,
                nominal=2.0 * r_tip,
                prefix="Ø",
                reference=True,
            ),
            Dimension("fs_wall_diameter", "section", (0.0, -rwo), (0.0, rwo), base=0.0, offset=-24.0, prefix="Ø"),
            Dimension(
                "fs_hub_bore",
                "section",
                (z_left, -rhb),
                (z_left, rhb),
                base=z_left,
                offset=-7.0,
                prefix="Ø",
                fit=fits["fs_hub_bore"],
            ),
            Dimension(
                "fs_hub_diameter",
                "section",
                (cup.hub_thickness, -rh),
                (cup.hub_thickness, rh),
                base=cup.hub_thickness,
                offset=14.0,
                prefix="Ø",
            ),
            Dimension("fs_cup_length", "section", (0.0, -rwo), (L, -r_tip), base=-r_tip, offset=-9.0),
            Dimension("fs_face_width", "section", (L - b, r_tip), (L, r_tip), base=r_tip, offset=6.0),
            Dimension("fs_hub_thickness", "section", (0.0, rh), (cup.hub_thickness, rh), base=rh, offset=5.0),
            Dimension(
                "fs_diaphragm_thickness", "section", (0.0, 0.5 * (rh + rb)), (cup.diaphragm_thickness, 0.5 * (rh + rb))
            ),
        ]
        if "fs_hub_pilot" in fits:
            rp = 0.5 * cup.pilot_diameter
            out += [
                Dimension(
                    "fs_hub_pilot",
                    "section",
                    (z_left, -rp),
                    (z_left, rp),
                    base=z_left,
                    offset=-15.0,
                    prefix="Ø",
                    fit=fits["fs_hub_pilot"],
                ),
                Dimension("fs_pilot_height", "section", (z_left, -rp), (0.0, -rp), base=-rp, offset=-4.0, text_at=0.0),
            ]
        if "fs_bolt_holes" in fits:
            out.append(
                _hole_leader(
                    "fs_bolt_holes", fits["fs_bolt_holes"], cut, cup.bolt_circle_diameter, cup.bolt_hole_diameter, r_out
                )
            )
            cons.append(Construction("front", _circle(0.5 * cup.bolt_circle_diameter)))
            cons += _hole_axes(cup.bolt_circle_diameter, -1.0, cup.hub_thickness + 1.0)
        cons.append(Construction("section", np.array([[L - b - 1.5, r_pitch], [L + 1.5, r_pitch]])))
        cons.append(Construction("section", np.array([[L - b - 1.5, -r_pitch], [L + 1.5, -r_pitch]])))
    elif part == "circular_spline":
        ring = dims.ring
        z0, z1 = sb[0], sb[2]
        zm = 0.5 * (z0 + z1)
        R = 0.5 * ring.outer_diameter
        out += [
            Dimension(
                "cs_register", "section", (zm, -R), (zm, R), base=z1, offset=12.0, prefix="Ø", fit=fits["cs_register"]
            ),
            Dimension(
                "cs_tip_diameter", "section", (zm, -r_tip), (zm, r_tip), nominal=2.0 * r_tip, prefix="Ø", reference=True
            ),
            Dimension("cs_face_width", "section", (z0, -R), (z1, -R), base=-R, offset=-8.0),
        ]
        if "cs_bolt_holes" in fits:
            out.append(
                _hole_leader(
                    "cs_bolt_holes",
                    fits["cs_bolt_holes"],
                    cut,
                    ring.bolt_circle_diameter,
                    ring.bolt_hole_diameter,
                    r_out,
                )
            )
            cons.append(Construction("front", _circle(0.5 * ring.bolt_circle_diameter)))
            cons += _hole_axes(ring.bolt_circle_diameter, z0 - 1.0, z1 + 1.0)
        cons.append(Construction("section", np.array([[z0 - 1.5, r_pitch], [z1 + 1.5, r_pitch]])))
        cons.append(Construction("section", np.array([[z0 - 1.5, -r_pitch], [z1 + 1.5, -r_pitch]])))
    elif part == "wave_generator_cam":
        if cam_axes_mm is None:
            raise SpecError("the cam needs its axes (cam_axes)", key="cam_axes_mm", value=None)
        out_c, cons_c = _cam_dimensions(dims, fits, views, cam_axes_mm)
        out += out_c
        cons += cons_c
    elif part == "wave_generator_retainer":
        if cam_axes_mm is None:
            raise SpecError("the retaining plate needs the cam's axes (cam_axes)", key="cam_axes_mm", value=None)
        if dims.wave_generator.retention != "plate":
            raise SpecError(
                "has no retaining plate; set wave_generator.retention to 'plate'",
                key="wave_generator.retention",
                value=dims.wave_generator.retention,
            )
        out_r, cons_r = _retainer_dimensions(dims, fits, views, cam_axes_mm)
        out += out_r
        cons += cons_r
    else:
        raise SpecError(f"sheets are made for {', '.join(MACHINED_PARTS)}", key="part", value=part)
    return out, cons


def _hole_leader(
    feature: str,
    spec: FitSpec | None,
    angle: float,
    circle_d: float,
    hole_d: float,
    r_out: float,
    *,
    count: int | None = None,
    toward: float = 0.6 * math.pi,
    nominal: float | None = None,
    prefix: str | None = None,
    suffix: str = "",
    cut: float | None = None,
) -> Dimension:
    """A leader to the hole nearest the polar angle ``toward`` (the holes are at ``angle`` +
    2πk/count) that the section's cutting line (at ``cut``, default ``angle``) does not pass
    through, aimed at its centre, its knee above the part, the text on the shoulder above the part.

    The text is ``<count>× Ø<hole> <fit>`` and ``PCD Ø<circle>`` below; ``prefix``, ``nominal`` and
    ``suffix`` replace the first line's parts (a thread: ``4× M3-6H ↧12``).
    """
    n = max(count if count is not None else (spec.count if spec is not None else 1), 1)

    def off(a: float) -> float:
        return abs(math.remainder(a - toward, 2.0 * math.pi))

    holes = [angle + 2 * math.pi * i / n for i in range(n)]
    along = angle if cut is None else cut
    clear = [a for a in holes if abs(math.remainder(a - along, math.pi)) > 1e-6] or holes
    a = min(clear, key=off)
    centre = 0.5 * circle_d * np.array([math.cos(a), math.sin(a)])
    lean = 0.35 if centre[0] >= 0.0 else -0.35
    knee = np.array([centre[0] + lean * (1.12 * r_out - centre[1]), 1.12 * r_out])
    towards = (knee - centre) / float(np.hypot(*(knee - centre)))
    on_hole = centre + 0.5 * hole_d * towards
    return Dimension(
        feature,
        "front",
        (float(on_hole[0]), float(on_hole[1])),
        (float(knee[0]), float(knee[1])),
        nominal=hole_d if nominal is None else nominal,
        prefix=f"{n}× Ø" if prefix is None else prefix,
        suffix=f"{suffix}\nPCD Ø{format_size(circle_d)}",
        fit=spec,
        kind="leader",
    )


def _bore_leader(feature: str, spec: FitSpec, radius: float, reach: float, angle: float = 0.75 * math.pi) -> Dimension:
    """A diameter by leader: from the bore circle at the polar angle ``angle`` (default 135°) out
    through the part to a knee at ``reach`` from the centre, aimed at the centre (ISO 129-1)."""
    u = np.array([math.cos(angle), math.sin(angle)])
    return Dimension(
        feature,
        "front",
        (float(radius * u[0]), float(radius * u[1])),
        (float(reach * u[0]), float(reach * u[1])),
        nominal=2.0 * radius,
        prefix="Ø",
        fit=spec,
        kind="leader",
    )


def _hole_angles(view: ViewLike, wg) -> tuple[float, list[float]]:
    """The section's cutting angle and the plate screws' polar angles [rad] (:meth:`screw_positions`)."""
    cut = view.cut_angle if view.cut_angle is not None else 0.5 * math.pi
    return cut, [math.atan2(y, x) for x, y in wg.screw_positions()]


def _cut_sides(cut: float, angles: Sequence[float]) -> list[float]:
    """+1 and/or −1: the halves of the section (along u, along −u) whose cutting plane passes through
    a hole centre."""
    sides = []
    for sign, a in ((1.0, cut), (-1.0, cut + math.pi)):
        if any(abs(math.remainder(a - b, 2.0 * math.pi)) < 1e-6 for b in angles):
            sides.append(sign)
    return sides


def _section_reach(view: ViewLike, x0: float, x1: float, side: float = 1.0) -> float:
    """The largest side·y [mm] where the section's cut faces cross the line x = (x0 + x1)/2 (view
    frame): the outline's radius in the cutting plane in the middle of that axial range."""
    xm = 0.5 * (x0 + x1)
    best = 0.0
    for loop in view.section:
        a, b = loop, np.roll(loop, -1, axis=0)
        cross = (a[:, 0] - xm) * (b[:, 0] - xm) < 0.0
        if cross.any():
            t = (xm - a[cross, 0]) / (b[cross, 0] - a[cross, 0])
            y = a[cross, 1] + t * (b[cross, 1] - a[cross, 1])
            best = max(best, float((side * y).max()))
    return best


def _thread_lines(
    positions: Sequence[tuple[float, float]], cut: float, angles: Sequence[float], major: float, z0: float, z1: float
) -> list[Construction]:
    """ISO 6410-1 tapped holes: the roots (major diameter) as narrow continuous lines, a 3/4 circle
    in the front view (open in the upper right quadrant), two lines along the hole in the section
    where the cut passes through the hole."""
    r = 0.5 * major
    t = np.linspace(0.5 * math.pi, 2.0 * math.pi, 91)
    out = [Construction("front", np.column_stack([x + r * np.cos(t), y + r * np.sin(t)]), "thin") for x, y in positions]
    r_bc = float(math.hypot(*positions[0])) if positions else 0.0
    for side in _cut_sides(cut, angles):
        for y in (side * r_bc - r, side * r_bc + r):
            out.append(Construction("section", np.array([[z0, y], [z1, y]]), "thin"))
    return out


def _cam_dimensions(
    dims, fits: Mapping[str, FitSpec], views: Mapping[str, ViewLike], cam_axes_mm: tuple[float, float]
) -> tuple[list[Dimension], list[Construction]]:
    """The cam's dimensions: the seat's axes (js6), the shaft bore and keyway; with a retaining
    plate the shoulder's height over the seat on both axes, the seat and shoulder widths, the
    tapped holes and their thread lines."""
    wg = dims.wave_generator
    major, minor = cam_axes_mm
    sb = views["section"].bounds
    z0, z1 = sb[0], sb[2]
    r = 0.5 * wg.shaft_bore_diameter
    seat = fits["cam_outline"]
    plate = wg.retention == "plate"
    h = wg.shoulder_height if plate else 0.0
    out = [
        Dimension(
            "cam_major_axis",
            "front",
            (0.0, -0.5 * major),
            (0.0, 0.5 * major),
            base=0.5 * minor + h,
            offset=12.0,
            deviations=(seat.upper_deviation_mm, seat.lower_deviation_mm),
        ),
        Dimension(
            "cam_minor_axis",
            "front",
            (-0.5 * minor, 0.0),
            (0.5 * minor, 0.0),
            base=-0.5 * major - h,
            offset=-10.0,
            deviations=(seat.upper_deviation_mm, seat.lower_deviation_mm),
            text_at=0.28,
        ),
        _bore_leader(
            "cam_shaft_bore",
            fits["cam_shaft_bore"],
            r,
            0.5 * major + h + 4.0,
            angle=0.875 * math.pi if plate else 0.75 * math.pi,
        ),
    ]
    cons: list[Construction] = []
    if wg.bore_type == "keyway" and "cam_keyway" in fits:
        depth = r + wg.key_depth
        out += [  # the keyway width right of the outline, clear of the tapped holes
            Dimension(
                "cam_keyway",
                "front",
                (depth, -0.5 * wg.key_width),
                (depth, 0.5 * wg.key_width),
                base=0.5 * minor + h,
                offset=5.0,
                fit=fits["cam_keyway"],
                text_at=1.0,
            ),
            # inside the keyway's band (|y| < b/2), where the bore is open from −r to the keyway bottom
            Dimension(
                "cam_keyway_depth",
                "front",
                (-r, 0.0),
                (depth, 0.0),
                base=-0.3 * wg.key_width,
                offset=0.0,
                deviations=keyway_depth_tolerance(wg.shaft_bore_diameter),
            ),
        ]
    elif wg.bore_type == "flat":
        out.append(
            Dimension("cam_flat", "front", (-r, 0.0), (r - wg.key_depth, 0.0), base=-0.55 * r, offset=0.0, text_at=0.3)
        )
    if not plate:
        out.append(
            Dimension("cam_width", "section", (z0, -0.5 * major), (z1, -0.5 * major), base=-0.5 * major, offset=-8.0)
        )
        return out, cons
    zs = z1 - wg.cam_width  # the shoulder face, where the seat starts
    y_seat, y_shoulder = _section_reach(views["section"], zs, z1), _section_reach(views["section"], z0, zs)
    width = fits.get("cam_seat_width")
    out += [
        Dimension(
            "cam_shoulder_height_major",
            "front",
            (0.0, 0.5 * major),
            (0.0, 0.5 * major + h),
            base=0.0,
            offset=7.0,
            nominal=h,
            text_at=1.0,
        ),
        Dimension(
            "cam_shoulder_height_minor",
            "front",
            (-0.5 * minor - h, 0.0),
            (-0.5 * minor, 0.0),
            base=0.0,
            offset=7.0,
            nominal=h,
            text_at=0.0,
        ),
        Dimension(
            "cam_seat_width",
            "section",
            (zs, y_seat),
            (z1, y_seat),
            base=y_shoulder,
            offset=7.0,
            nominal=wg.cam_width,
            text_at=1.0,
            deviations=None if width is None else (width.upper_deviation_mm, width.lower_deviation_mm),
        ),
        Dimension(
            "cam_shoulder_width",
            "section",
            (z0, y_shoulder),
            (zs, y_shoulder),
            base=y_shoulder,
            offset=7.0,
            nominal=wg.shoulder_width,
            text_at=0.0,
        ),
        Dimension(
            "cam_length",
            "section",
            (z0, y_shoulder),
            (z1, y_seat),
            base=y_shoulder,
            offset=15.0,
            nominal=wg.cam_length,
            reference=True,
        ),
    ]
    cut, angles = _hole_angles(views["section"], wg)
    screw_d = float(wg.retainer_screw[1:])
    r_out = 0.5 * major + h
    out.append(
        _hole_leader(
            "cam_tapped_holes",
            None,
            angles[0],
            wg.retainer_bolt_circle_diameter,
            wg.tapped_hole_diameter,
            r_out,
            count=wg.retainer_screw_count,
            toward=0.25 * math.pi,
            nominal=screw_d,
            prefix=f"{wg.retainer_screw_count}× M",
            suffix=f"-6H ↧{format_size(wg.cam_length)}",
            cut=cut,
        )
    )
    cons.append(Construction("front", _circle(0.5 * wg.retainer_bolt_circle_diameter)))
    cons += _hole_axes(wg.retainer_bolt_circle_diameter, z0 - 1.0, z1 + 1.0)
    cons += _thread_lines(wg.screw_positions(), cut, angles, screw_d, z0, z1)
    return out, cons


def _retainer_dimensions(
    dims, fits: Mapping[str, FitSpec], views: Mapping[str, ViewLike], cam_axes_mm: tuple[float, float]
) -> tuple[list[Dimension], list[Construction]]:
    """The retaining plate's dimensions: its outline's axes (the cam shoulder's), the centre hole,
    the clearance holes on their bolt circle, the thickness."""
    wg = dims.wave_generator
    h = wg.shoulder_height
    major, minor = cam_axes_mm[0] + 2.0 * h, cam_axes_mm[1] + 2.0 * h
    sb = views["section"].bounds
    z0, z1 = sb[0], sb[2]
    cut, angles = _hole_angles(views["section"], wg)
    y_low = _section_reach(views["section"], z0, z1, -1.0)
    out = [
        Dimension(
            "retainer_major_axis", "front", (0.0, -0.5 * major), (0.0, 0.5 * major), base=0.5 * minor, offset=12.0
        ),
        Dimension(
            "retainer_minor_axis",
            "front",
            (-0.5 * minor, 0.0),
            (0.5 * minor, 0.0),
            base=-0.5 * major,
            offset=-10.0,
            text_at=0.28,
        ),
        _bore_leader(
            "retainer_bore",
            fits["retainer_bore"],
            0.5 * wg.retainer_bore_diameter,
            0.5 * major + 4.0,
            angle=0.875 * math.pi,
        ),
        _hole_leader(
            "retainer_holes",
            fits["retainer_holes"],
            angles[0],
            wg.retainer_bolt_circle_diameter,
            wg.clearance_hole_diameter,
            0.5 * major,
            toward=0.25 * math.pi,
            cut=cut,
        ),
        Dimension(
            "retainer_thickness",
            "section",
            (z0, -y_low),
            (z1, -y_low),
            base=-y_low,
            offset=-8.0,
            nominal=wg.retainer_thickness,
        ),
    ]
    cons = [Construction("front", _circle(0.5 * wg.retainer_bolt_circle_diameter))]
    cons += _hole_axes(wg.retainer_bolt_circle_diameter, z0 - 1.0, z1 + 1.0)
    return out, cons


def part_marks(
    part: str, dims, views: Mapping[str, ViewLike], geometric: Mapping[str, GeometricTolerance]
) -> tuple[list[ToleranceFrame], list[DatumMark]]:
    """The ISO 1101 tolerance frames and ISO 5459 datum marks of a part's sheet, in its section.

    The cam: the shoulder face's total axial run-out to A, the shaft bore. The plate: the clamping
    face's flatness (it is datum A) and the head face's parallelism to A.

    Args:
        geometric: :func:`hdcad.design.fits.retention_tolerances` of the drive.
    """
    mine = {k: g for k, g in geometric.items() if g.part == part}
    if not mine:
        return [], []
    section = views["section"]
    sb = section.bounds
    z0, z1 = sb[0], sb[2]
    wg = dims.wave_generator
    frames: list[ToleranceFrame] = []
    datums: list[DatumMark] = []
    y_top = _section_reach(section, z0, z1)
    if part == "wave_generator_cam" and "cam_shoulder_face" in mine:
        tol = mine["cam_shoulder_face"]
        zs = z1 - wg.cam_width
        y_face = 0.5 * (_section_reach(section, zs, z1, -1.0) + _section_reach(section, z0, zs, -1.0))
        frames.append(
            ToleranceFrame(
                tol.feature, "section", (zs, -y_face), (10.0, -16.0), tol.characteristic, tol.value_mm, tol.datum
            )
        )
        r = 0.5 * wg.shaft_bore_diameter
        datums.append(DatumMark(tol.datum, "section", (z1 - 0.3 * wg.cam_width, -r), (10.0, 7.0)))
    if part == "wave_generator_retainer":  # on the outer band, where the plate bears on the ring
        y_mid = 0.5 * (0.5 * (wg.retainer_bolt_circle_diameter + wg.clearance_hole_diameter) + y_top)
        flat, par = mine.get("retainer_clamp_face"), mine.get("retainer_head_face")
        if flat is not None:
            frames.append(
                ToleranceFrame(
                    flat.feature, "section", (z0, y_mid), (-12.0, 0.0), flat.characteristic, flat.value_mm, flat.datum
                )
            )
            datums.append(DatumMark("A", "section", (z0, -y_mid), (-9.0, 0.0)))
        if par is not None:
            frames.append(
                ToleranceFrame(
                    par.feature, "section", (z1, y_mid), (12.0, 0.0), par.characteristic, par.value_mm, par.datum
                )
            )
    return frames, datums


def _hole_axes(circle_d: float, z0: float, z1: float) -> list[Construction]:
    r = 0.5 * circle_d
    return [Construction("section", np.array([[z0, y], [z1, y]])) for y in (r, -r)]


def part_notes(
    part: str,
    dims,
    material_name: str,
    fits: Mapping[str, FitSpec] | None = None,
    geometric: Mapping[str, GeometricTolerance] | None = None,
) -> list[str]:
    """The general notes of a part's sheet.

    Args:
        fits, geometric: the drive's fits and geometrical tolerances (default
            :func:`hdcad.design.fits.drive_fits` and :func:`~hdcad.design.fits.retention_tolerances`
            of ``dims``), for the notes of the bearing's retention.
    """
    mat = material(material_name)
    notes = [
        f"Dimensions in mm. General tolerances {GENERAL_TOLERANCES}; limits and fits ISO 286-1/-2, the mating "
        "parts in the fits table.",
        f"Material {mat.name}: {mat.description.split(';')[0].rstrip('.')}.",
    ]
    if part == "flexspline":
        cup = dims.cup
        notes += [
            "Teeth: the tooth data, the tip and root diameters of each design section (the flanks are lofted "
            "between them) and the tooth profile drawing of this design (flexspline_profile.dxf).",
            _fillet_note(cup),
            f"Wall {format_size(cup.wall_thickness)} and rim {format_size(cup.rim_thickness)} under the teeth "
            "carry the strength rating: hold them closer than the general tolerance where the process allows.",
            "Break sharp edges 0.1 max, teeth and fit surfaces excepted.",
        ]
    elif part == "circular_spline":
        notes += [
            "Teeth: the tooth data and the tooth profile drawing of this design (circular_spline_profile.dxf).",
            f"Outer edges chamfered {format_size(dims.ring.chamfer)} × 45°; break other edges 0.1 max.",
        ]
    elif part in ("wave_generator_cam", "wave_generator_retainer"):
        if dims.wave_generator.retention == "plate":
            fits = drive_fits(dims) if fits is None else fits
            geometric = retention_tolerances(dims) if geometric is None else geometric
            notes += (
                _cam_notes(dims, fits, geometric) if part == "wave_generator_cam" else _retainer_notes(dims, geometric)
            )
        elif part == "wave_generator_cam":
            notes += [
                _outline_note(dims),
                "Major axis on the vertical centre line"
                + ("; the keyway on the minor axis." if dims.wave_generator.bore_type == "keyway" else "."),
                "Break sharp edges 0.2 max.",
            ]
    return notes


def _outline_note(dims) -> str:
    return (
        f"Outline: the inward normal offset {format_size(dims.cam_offset)} of the wave generator's pitch curve "
        f"(δ = {format_size(dims.wg_radial_deformation)}), radii in the table; the axes take the seat's js6 "
        "deviations (equivalent diameter = perimeter/π)."
    )


def _cam_notes(dims, fits: Mapping[str, FitSpec], geometric: Mapping[str, GeometricTolerance]) -> list[str]:
    """The cam's notes with a retaining plate: outlines, seat width, run-out, corner, threads."""
    wg, bearing = dims.wave_generator, dims.bearing
    h = format_size(wg.shoulder_height)
    notes = [
        _outline_note(dims) + f" Shoulder: the seat outline offset outward by h = {h} along its normal; radii "
        "of both in the table.",
        "Major axis on the vertical centre line"
        + ("; keyway on the minor axis" if wg.bore_type == "keyway" else "")
        + "; tapped holes at 45° to the axes.",
    ]
    seat = fits.get("cam_seat_width")
    if seat is not None:
        lo, hi = -(seat.max_clearance_mm or 0.0), -seat.min_clearance_mm
        ring = format_deviations(seat.mating_upper_deviation_mm or 0.0, seat.mating_lower_deviation_mm or 0.0)
        notes.append(
            f"Seat width: the inner ring ({format_size(bearing.width)} ({ring}), ISO 492) stands "
            f"{format_size(lo)} to {format_size(hi)} proud of it, so the plate clamps the ring, not the cam."
        )
    run = geometric.get("cam_shoulder_face")
    if run is not None:
        notes.append(
            f"Shoulder face: {run.characteristic} {format_size(run.value_mm)} to A, the shaft bore (IT5 at "
            f"d = {format_size(bearing.bore_diameter)}, a bearing abutment)."
        )
    radius, source = corner_radius_max(bearing)
    notes.append(
        f"Seat/shoulder corner, drawn sharp: fillet R{format_size(radius)} max along the outline (the "
        f"cutter's corner radius), under the ring's chamfer ({source}). No DIN 509 undercut: a turned groove "
        "for round seats, it would leave the flexible ring unsupported beside the face."
    )
    d1_min, d1_max = thread_minor_limits(wg.retainer_screw)
    notes.append(
        f"Tapped holes: ISO 965-1 class 6H, minor diameter {format_size(d1_min)} to {format_size(d1_max)}, "
        f"through; drawn to ISO 6410-1. Screws {wg.retainer_screw_count}× {wg.retainer_screw_designation}, "
        f"{format_size(wg.retainer_screw_length - wg.retainer_thickness)} engaged."
    )
    notes.append("Break sharp edges 0.2 max, the seat, the shoulder face and their corner excepted.")
    return notes


def _retainer_notes(dims, geometric: Mapping[str, GeometricTolerance]) -> list[str]:
    """The retaining plate's notes: outline, faces, fitting, edges."""
    wg = dims.wave_generator
    h = format_size(wg.shoulder_height)
    notes = [
        f"Outline: the cam shoulder's, i.e. the cam seat outline (the inward normal offset "
        f"{format_size(dims.cam_offset)} of the wave generator's pitch curve) offset outward by h = {h}; radii "
        "in the table. Major axis on the vertical centre line; screw holes at 45° to the axes."
    ]
    flat, par = geometric.get("retainer_clamp_face"), geometric.get("retainer_head_face")
    if flat is not None and par is not None:
        d = format_size(dims.bearing.bore_diameter)
        notes.append(
            f"Clamping face A (on the bearing's inner ring): {flat.characteristic} "
            f"{format_size(flat.value_mm)}, IT5 at d = {d} as a bearing abutment (an uneven face bears on a "
            f"few spots of the thin flexible ring and tilts it). Head face: {par.characteristic} "
            f"{format_size(par.value_mm)} to A, IT6 (the heads press the plate square onto the ring)."
        )
    notes.append(
        f"Fitted face A to the ring with {wg.retainer_screw_count}× {wg.retainer_screw_designation}, "
        "tightened crosswise in steps."
    )
    notes.append(f"Break sharp edges 0.2 max; the outline of face A 0.1 max (it overlaps the ring by {h} only).")
    return notes


def _fillet_note(cup) -> str:
    parts = [
        f"wall to diaphragm R{format_size(cup.fillet_radius)} inside, "
        f"R{format_size(cup.fillet_radius + cup.wall_thickness)} outside"
    ]
    for name, what in (("hub_fillet_radius", "diaphragm to hub"), ("rim_wall_fillet_radius", "wall to rim")):
        value = float(getattr(cup, name, 0.0))
        if value > 0.0:
            parts.append(f"{what} R{format_size(value)}")
    return "Fillets: " + "; ".join(parts) + "."


def drive_sheet_parts(dims) -> tuple[str, ...]:
    """The machined parts of a drive that get a sheet: :data:`MACHINED_PARTS`, the retaining plate
    only when the cam has one (``wave_generator.retention == "plate"``)."""
    plate = dims.wave_generator.retention == "plate"
    return tuple(p for p in MACHINED_PARTS if p != "wave_generator_retainer" or plate)


def write_drive_sheets(
    folder,
    *,
    name: str,
    dims,
    fits: Mapping[str, FitSpec],
    views: Mapping[str, Mapping[str, ViewLike]],
    tooth_tables: Mapping[str, Mapping[str, Any]],
    wg_curve,
    fs_sections: Sequence[tuple[float, Mapping[str, Any]]] | None = None,
    date: str | None = None,
    materials: Mapping[str, str | None] | None = None,
    parts: Sequence[str] | None = None,
    sheet: str = "A3",
    geometric: Mapping[str, GeometricTolerance] | None = None,
) -> dict[str, dict[str, Any]]:
    """The sheets of the drive's machined parts: ``<part>_drawing.svg`` and ``.pdf`` in ``folder``.

    Args:
        name: the design's name.
        dims: :class:`~hdcad.design.drive.DriveDimensions`; fits: :func:`hdcad.design.fits.drive_fits`.
        views: part → its views (:func:`hdcad.cad.views.standard_views`).
        tooth_tables: part → tooth data, for the toothed parts.
        wg_curve: the pitch curve the cam is built on (the cam's and the plate's outlines and axes).
        fs_sections: (z [mm], tooth data) of the flexspline's design sections when its tooth changes
            along the face width (the coning-compensated tooth), for the table of its sections.
        date: ISO date of the title block (default today); materials: part → material name
            (:mod:`hdcad.design.materials`; a part left out, or None, gets :data:`PART_MATERIALS`).
        parts: the sheets to write; default :func:`drive_sheet_parts` of ``dims``.
        geometric: the geometrical tolerances of the bearing's retention (default
            :func:`hdcad.design.fits.retention_tolerances` of ``dims``).
    Returns:
        part → what :func:`write_part_sheet` returned.
    Raises:
        SpecError: a part without views, a retaining plate the design has not, or a part that does
            not fit the sheet.
    """
    folder = Path(folder)
    out: dict[str, dict[str, Any]] = {}
    parts = drive_sheet_parts(dims) if parts is None else parts
    geometric = retention_tolerances(dims) if geometric is None else geometric
    h = dims.wave_generator.shoulder_height if dims.wave_generator.retention == "plate" else 0.0
    for part in parts:
        if part not in PART_TITLES:
            raise SpecError(f"sheets are made for {', '.join(MACHINED_PARTS)}", key="part", value=part)
        if part not in views:
            raise SpecError("has no views; make them with hdcad.cad.views.standard_views", key="views", value=part)
        mat_name = (materials or {}).get(part) or PART_MATERIALS[part]
        mat = material(mat_name)
        part_fits = {k: v for k, v in fits.items() if v.part == part}
        tooth = tooth_tables.get(part)
        axes = cam_axes(wg_curve, dims.cam_offset) if part.startswith("wave_generator") else None
        dimensions, construction = part_dimensions(part, dims, fits, views[part], tooth_table=tooth, cam_axes_mm=axes)
        frames, datums = part_marks(part, dims, views[part], geometric)
        if tooth is not None and part == "flexspline" and "circular_spline" in tooth_tables:
            tooth = {**tooth, "mating_tooth_count": tooth_tables["circular_spline"]["tooth_count"]}
        elif tooth is not None and part == "circular_spline" and "flexspline" in tooth_tables:
            tooth = {**tooth, "mating_tooth_count": tooth_tables["flexspline"]["tooth_count"]}
        title = TitleBlock(
            design=name,
            title=PART_TITLES[part],
            number=f"{name}-{DRAWING_NUMBERS[part]}",
            **({"date": date} if date else {}),
        )
        profile: dict[str, Any] = {}
        if part == "wave_generator_cam":
            seat_rows = cam_outline_table(wg_curve, dims.cam_offset)
            if h > 0.0:
                shoulder = cam_outline_table(wg_curve, dims.cam_offset - h)
                profile = dict(
                    profile_table=[(a, r, rs) for (a, r), (_, rs) in zip(seat_rows, shoulder)],
                    profile_columns=(("Seat r", "outline"), ("Shoulder r", "shoulder")),
                )
            else:
                profile = dict(profile_table=seat_rows)
        elif part == "wave_generator_retainer":
            profile = dict(
                profile_table=cam_outline_table(wg_curve, dims.cam_offset - h),
                profile_title="Plate outline (φ from the major axis)",
            )
        out[part] = write_part_sheet(
            folder / f"{part}_drawing.svg",
            folder / f"{part}_drawing.pdf",
            part=part,
            views=views[part],
            dimensions=dimensions,
            fits=part_fits,
            material=f"{mat.name} ({mat.description.split(';')[0].rstrip('.')})",
            tooth_table=tooth,
            title_block=title,
            notes=part_notes(part, dims, mat_name, fits, geometric),
            construction=construction,
            frames=frames,
            datums=datums,
            section_table=[(float(z), float(t["tip_diameter"]), float(t["root_diameter"])) for z, t in fs_sections]
            if part == "flexspline" and fs_sections
            else None,
            sheet=sheet,
            **profile,
        )
    return out


__all__ = [
    "CHARACTERISTICS",
    "DRAWING_NUMBERS",
    "GENERAL_TOLERANCES",
    "MACHINED_PARTS",
    "PART_MATERIALS",
    "SHEET_SIZES",
    "STANDARD_SCALES",
    "TOOTHED_PARTS",
    "TOOTH_LABELS",
    "Construction",
    "DatumMark",
    "Dimension",
    "TitleBlock",
    "ToleranceFrame",
    "cam_axes",
    "cam_outline_table",
    "drive_sheet_parts",
    "format_deviations",
    "format_size",
    "format_tooth_value",
    "parse_dimension_text",
    "part_dimensions",
    "part_marks",
    "part_notes",
    "scale_text",
    "text_width",
    "write_drive_sheets",
    "write_part_sheet",
]
