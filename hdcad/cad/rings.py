"""Toothed rings from a :class:`~hdcad.theory.outline.PitchOutline`: one wire, one face, one extrude.

Each segment of one pitch is turned into one edge exactly once:

- ``"spline"``: an *approximating* cubic B-spline (``GeomAPI_PointsToBSpline``, degree 3..8, C2)
  with tolerance :data:`FIT_TOLERANCE`; its end poles are then moved onto the segment's exact end
  points (a clamped B-spline passes through its end poles), so neighbouring edges meet exactly.
  The largest distance from any data point to the fitted curve is measured and must stay within
  the tolerance, else :class:`~hdcad.errors.KernelError`.
- ``"arc"``: the exact circle through start, the exact mid point (from centre and radius) and end.
- ``"line"``: a straight edge.

The z pitches are location copies of these edges rotated by 2π·k/z about Z; they are chained
into one wire, which becomes one face together with the bore circle (external ring) or the outer
circle (internal ring), extruded once. No tooth-by-tooth booleans, no periodic ring spline.
"""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass

import build123d as bd
import numpy as np
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeWire
from OCP.collections import Array1_gp_Pnt
from OCP.GeomAbs import GeomAbs_C2
from OCP.GeomAPI import GeomAPI_PointsToBSpline, GeomAPI_ProjectPointOnCurve
from OCP.gp import gp_Pnt
from OCP.Standard import Standard_Failure

from ..errors import KernelError

FIT_TOLERANCE = 1e-4
"""Approximation tolerance of the flank B-splines [mm] (0.1 µm): well above the solver's
round-off noise (< 1 nm) and far below manufacturing tolerances."""

MAX_SPLINE_POLES = 32
"""More poles than this (and more than half the points) means the approximation fell back to
near-interpolation of noisy or kinked data (one knot per point: heavy STEP and meshes, wiggly
flanks, cad-tech §1); that is refused."""

FIT_CHECK_FACTOR = 3.0
"""The measured fit error may exceed the requested tolerance by this factor before it is an error
(OCCT's tolerance is a target on the parametrised least-squares problem, not a hard bound)."""


@dataclass(frozen=True)
class FittedPitch:
    """The edges of one pitch and what the fit achieved.

    Attributes:
        edges: build123d edges of one pitch, in chain order.
        roles: the segment role of each edge.
        kinds: ``"spline"``, ``"arc"``, ``"line"`` per edge.
        max_fit_error: largest data-point distance to any fitted spline [mm].
        fit_errors: per spline segment role, the largest distance [mm].
        tooth_count, internal: from the outline.
    """

    edges: tuple
    roles: tuple
    kinds: tuple
    max_fit_error: float
    fit_errors: dict
    tooth_count: int
    internal: bool


def _pnt(p) -> gp_Pnt:
    return gp_Pnt(float(p[0]), float(p[1]), 0.0)


def fit_bspline(points: np.ndarray, tolerance: float = FIT_TOLERANCE, what: str = "flank"):
    """Approximating cubic B-spline through (n, 2) points with exact end points.

    Returns:
        (Geom_BSplineCurve, max distance of the points to the curve [mm]).
    Raises:
        KernelError: OCCT fails, or the fit error exceeds FIT_CHECK_FACTOR × tolerance.
    """
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[0] < 2:
        raise KernelError(f"fitting the {what} B-spline", "the segment needs at least 2 points", f"shape {pts.shape}")
    if pts.shape[0] == 2:  # a spline segment of two points is a line; fit the mid point too
        pts = np.stack([pts[0], 0.5 * (pts[0] + pts[1]), pts[1]])
    arr = Array1_gp_Pnt(1, pts.shape[0])
    for i, p in enumerate(pts):
        arr.SetValue(i + 1, _pnt(p))
    try:
        fit = GeomAPI_PointsToBSpline(arr, 3, 8, GeomAbs_C2, tolerance)
        if not fit.IsDone():
            raise KernelError(f"fitting the {what} B-spline", "check the points for duplicates or loops",
                              "GeomAPI_PointsToBSpline not done")
        curve = fit.Curve()
        curve.SetPole(1, _pnt(pts[0]))
        curve.SetPole(curve.NbPoles(), _pnt(pts[-1]))
    except Standard_Failure as err:
        raise KernelError(f"fitting the {what} B-spline", "check the points for duplicates or loops", str(err)) from err
    poles = curve.NbPoles()
    if poles > MAX_SPLINE_POLES and poles > pts.shape[0] // 2:
        raise KernelError(
            f"fitting the {what} B-spline",
            "the points are noisy or kinked; smooth the solver output or raise the fit tolerance",
            f"the approximation needs {poles} poles for {pts.shape[0]} points",
        )
    error = 0.0
    first, last = curve.FirstParameter(), curve.LastParameter()
    for p in pts:
        proj = GeomAPI_ProjectPointOnCurve(_pnt(p), curve, first, last)
        if proj.NbPoints() > 0:
            dist = proj.LowerDistance()
        else:  # the nearest point is an end point
            a, b = curve.Value(first), curve.Value(last)
            dist = min(a.Distance(_pnt(p)), b.Distance(_pnt(p)))
        error = max(error, dist)
    if error > FIT_CHECK_FACTOR * tolerance:
        raise KernelError(
            f"fitting the {what} B-spline",
            "the points are noisy or kinked; smooth the solver output or raise the fit tolerance",
            f"fit error {error * 1e3:.3f} µm > {FIT_CHECK_FACTOR * tolerance * 1e3:.3f} µm",
        )
    return curve, error


def _joint_arc(outline):
    """If the pitch starts and ends on the same circle about O (the two halves of a root or tip
    land), one Segment spanning last.start → first.end turned by 2π/z, else None."""
    first, last = outline.segments[0], outline.segments[-1]
    if len(outline.segments) < 3 or first.kind != "arc" or last.kind != "arc":
        return None
    same = (
        np.allclose(first.centre, 0.0, atol=1e-12) and np.allclose(last.centre, 0.0, atol=1e-12)
        and abs(first.radius - last.radius) < 1e-9
    )
    if not same:
        return None
    a = outline.pitch_angle
    c, s = math.cos(a), math.sin(a)
    turned = np.asarray(first.points, dtype=float) @ np.array([[c, s], [-s, c]])
    pts = np.concatenate([np.asarray(last.points, dtype=float), turned[1:]])
    return type(last)(last.role, "arc", pts, centre=np.zeros(2), radius=float(last.radius))


def fit_pitch(outline, tolerance: float = FIT_TOLERANCE, merge_joint: bool = True) -> FittedPitch:
    """Edges of one pitch of the outline, each segment fitted once.

    With ``merge_joint`` the two half lands at the ends of the pitch (same circle about O) become
    one arc edge across the pitch boundary: z fewer edges and faces, same geometry. The pitch's
    edges then run from the second segment's start to the first segment's end turned by 2π/z.
    """
    edges, roles, kinds, errors = [], [], [], {}
    segments = list(outline.segments)
    joint = _joint_arc(outline) if merge_joint else None
    if joint is not None:
        segments = segments[1:-1] + [joint]
    for seg in segments:
        pts = np.asarray(seg.points, dtype=float)
        try:
            if seg.kind == "spline":
                curve, err = fit_bspline(pts, tolerance, seg.role)
                errors[seg.role] = max(errors.get(seg.role, 0.0), err)
                edge = bd.Edge(BRepBuilderAPI_MakeEdge(curve).Edge())
            elif seg.kind == "arc":
                centre = np.asarray(seg.centre, dtype=float)
                a0 = math.atan2(*(pts[0] - centre)[::-1])
                a1 = math.atan2(*(pts[-1] - centre)[::-1])
                sweep = (a1 - a0) % (2.0 * math.pi)  # counter-clockwise about the centre ...
                mid_ccw = a0 + 0.5 * sweep
                mid_cw = mid_ccw + math.pi
                # ... unless the data runs clockwise (e.g. a root seen from outside): use the data mid
                probe = pts[len(pts) // 2] if len(pts) > 2 else 0.5 * (pts[0] + pts[-1])
                cands = [centre + seg.radius * np.array([math.cos(a), math.sin(a)]) for a in (mid_ccw, mid_cw)]
                mid = min(cands, key=lambda c: float(np.hypot(*(c - probe))))
                edge = bd.Edge.make_three_point_arc((*pts[0], 0.0), (*mid, 0.0), (*pts[-1], 0.0))
            elif seg.kind == "line":
                edge = bd.Edge.make_line((*pts[0], 0.0), (*pts[-1], 0.0))
            else:
                raise KernelError(f"building the {seg.role} edge", "segment kind must be spline, arc or line",
                                  f"kind {seg.kind!r}")
        except Standard_Failure as err:
            raise KernelError(f"building the {seg.role} edge", "check that the segment's points are distinct",
                              str(err)) from err
        edges.append(edge)
        roles.append(seg.role)
        kinds.append(seg.kind)
    return FittedPitch(tuple(edges), tuple(roles), tuple(kinds), max(errors.values(), default=0.0), errors,
                       outline.tooth_count, outline.internal)


def ring_wire(pitch: FittedPitch) -> bd.Wire:
    """The closed toothed wire: the pitch's edges rotated by 360°·k/z, k = 0..z−1."""
    maker = BRepBuilderAPI_MakeWire()
    step = 360.0 / pitch.tooth_count
    for k in range(pitch.tooth_count):
        for edge in pitch.edges:
            e = edge if k == 0 else edge.rotate(bd.Axis.Z, k * step)
            maker.Add(e.wrapped)
            if not maker.IsDone():
                raise KernelError(
                    f"chaining tooth {k} of {pitch.tooth_count} into the ring wire",
                    "the outline's segments must share end points exactly and one pitch must span 2π/z",
                    f"BRepBuilderAPI_MakeWire error {maker.Error()}",
                )
    wire = bd.Wire(maker.Wire())
    if not wire.is_closed:
        raise KernelError("closing the ring wire", "the last point of a pitch, turned by 2π/z, must be the first",
                          "open wire")
    return wire


def toothed_ring(outline, width: float, other_radius: float, z0: float = 0.0,
                 tolerance: float = FIT_TOLERANCE, pitch: FittedPitch | None = None,
                 check: bool = False, holes: list[tuple[float, float, float]] = ()) -> bd.Solid:
    """Extruded toothed ring between z0 and z0 + width.

    Args:
        outline: the PitchOutline (external: FS teeth; internal: CS teeth).
        width: face width [mm].
        other_radius: bore radius (external ring) or outer radius (internal ring) [mm].
        z0: axial start [mm].
        tolerance: spline fit tolerance [mm].
        pitch: an already fitted pitch (to reuse the fit).
        check: run BRepCheck on the result (about 0.6 s for a 160-tooth ring).
        holes: axial through holes (x, y, radius) [mm], made as extra face wires (no boolean).
    Raises:
        KernelError: the kernel fails; the message says which step.
    """
    pitch = fit_pitch(outline, tolerance) if pitch is None else pitch
    teeth = ring_wire(pitch)
    try:
        circle = bd.Wire([bd.Edge.make_circle(other_radius)])
        hole_wires = [bd.Wire([bd.Edge.make_circle(r, bd.Plane(origin=(x, y, 0.0)))]) for x, y, r in holes]
        if outline.internal:
            face = bd.Face(circle, [teeth, *hole_wires])
        else:
            face = bd.Face(teeth, [circle, *hole_wires])
        if z0:
            face = face.moved(bd.Location((0.0, 0.0, z0)))
        solid = bd.Solid.extrude(face, (0.0, 0.0, width))
    except Standard_Failure as err:
        raise KernelError("extruding the toothed ring", "check that the bore / outer circle clears the teeth",
                          str(err)) from err
    if check and not solid.is_valid:
        raise KernelError("extruding the toothed ring", "the ring outline self-intersects or touches the circle",
                          "BRepCheck reports an invalid solid")
    return solid


# ---- helpers shared by the part modules ----

@contextlib.contextmanager
def kernel_step(what: str, hint: str):
    """Re-raise OCCT failures (and the ValueErrors build123d turns them into) as KernelError."""
    try:
        yield
    except KernelError:
        raise
    except (Standard_Failure, ValueError, RuntimeError) as err:
        raise KernelError(what, hint, f"{type(err).__name__}: {err}") from err


def require_valid(shape: bd.Shape, what: str, hint: str) -> bd.Shape:
    """BRepCheck the shape; KernelError if invalid."""
    if not shape.is_valid:
        raise KernelError(what, hint, "BRepCheck reports an invalid shape")
    return shape


def single_solid(shape: bd.Shape, what: str) -> bd.Solid:
    """The one solid of a boolean result, or KernelError."""
    solids = shape.solids()
    if len(solids) != 1:
        raise KernelError(what, "the parts should touch on a face; check the dimensions", f"{len(solids)} solids")
    return solids[0]


def bolt_cylinders(count: int, circle_diameter: float, hole_diameter: float, z0: float, height: float,
                   phase_deg: float = 0.0) -> list[bd.Solid]:
    """``count`` axial cylinders on a bolt circle, from z0 to z0 + height."""
    tools = []
    for k in range(count):
        a = math.radians(phase_deg + 360.0 * k / count)
        x, y = 0.5 * circle_diameter * math.cos(a), 0.5 * circle_diameter * math.sin(a)
        plane = bd.Plane(origin=(x, y, z0), z_dir=(0.0, 0.0, 1.0))
        tools.append(bd.Solid.make_cylinder(0.5 * hole_diameter, height, plane))
    return tools
