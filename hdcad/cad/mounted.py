"""The drive as mounted: the flexspline deformed by the wave generator, and every part in place.

Frame (as :mod:`hdcad.cad.assembly`): axis Z, the CS frame; the FS diaphragm's outer face at
z = 0, its open end at z = cup_length. φ [rad] is the wave-generator (WG) angle relative to the
circular spline (CS), clockwise positive (THEORY.md §3); at φ = 0 the WG major axis is on +Y.

**The mounted flexspline** (:func:`mounted_flexspline`) is a B-rep lofted through deformed
transverse sections; the deformation is the one of the 2D and 3D checks (paper assumptions b-d,
:mod:`hdcad.theory.placement`):

- at each given axial section z of the toothed rim the neutral line is the pitch curve of δ(z)
  (the coning law); every tooth is rigid: its fitted edges (root fillets, flanks, tip, from
  :func:`hdcad.cad.rings.fit_pitch`) are copied through the tooth's rigid motion, which is exact
  on B-splines and arcs;
- between two neighbouring teeth the root land follows the deformed rim: one B-spline edge
  through :data:`BRIDGE_POINTS` points of the neutral-line offset at the root height, from one
  tooth's root-fillet end to the next tooth's root-fillet start (6 edges per tooth);
- the bore and the wall's outside are inward normal offsets of the pitch curve (the bore by
  (d_of − bore)/2, as :func:`hdcad.theory.meshing.deformed_bore`), one periodic B-spline per
  section through :data:`RIM_POINTS` material points on uniform parameters (so that every
  section has the same knots);
- the sections are lofted along z (``BRepOffsetAPI_ThruSections``, smooth, not ruled): the teeth
  through the rim's sections (one B-spline face per section edge), the bore from the wall's lower
  end to the open end, the wall's outside (and the cup's rim–wall fillet, if it has one) up to
  the rim; the open-end face and the rim's step face are planar faces on the lofts' own end
  wires. The faces share their edges; the one place where they do not (the wall meeting the
  diaphragm, a B-spline circle on a true circle) is closed by sewing (under a second; no boolean);
- **the cup wall** deforms with the coning law, corrected so that it is round where it leaves the
  diaphragm: δ_w(z) = δ(z) − δ(z_j)·((z_rim − z)/(z_rim − z_j))²
  (:func:`hdcad.theory.placement.wall_deformation`): the law's δ and slope at the rim (the bore is
  smooth across z_rim), at most δ(z_j) less than the law lower down (0.11 mm on the paper design,
  where nothing touches the wall);
- **the diaphragm and hub stay as manufactured**: :func:`hdcad.cad.flexspline.cup_body` (its
  bend, hub fillet, register and bolt holes) cut off at z_j = the top of the wall–diaphragm bend
  plus one wall thickness, turned by the output rotation (i − 1)·φ. The deformed wall meets its
  round top edge at z_j with a kink of dδ_w/dz / 2 ≈ 0.02 rad at the major axis (paper design):
  a real diaphragm dishes a little there, which the model leaves out.

Mesh a mounted FS with :func:`hdcad.cad.tessellate.tessellate` and ``lofted=True`` (BRepMesh's
default interior control refines its thin lofted faces to millions of triangles; switching the
surface-deflection control off instead lets the triangles of the large bore face run skew across
it, 0.1-1 mm off the surface).

**The bearing**: :func:`bearing_as_bought` builds the round races with their ball grooves, the
balls on the pitch circle and the cage (the part files); the mounted bearing is
:func:`hdcad.cad.wave_generator.bearing_parts` on the WG curve, turned by −φ with the cam
(:func:`mounted_parts`). Its balls stay where the built bearing has them (equally spaced by arc
length from the major axis), turned with the WG.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import build123d as bd
import numpy as np
from OCP.BRep import BRep_Builder
from OCP.BRepAdaptor import BRepAdaptor_CompCurve
from OCP.BRepBuilderAPI import (
    BRepBuilderAPI_MakeFace,
    BRepBuilderAPI_MakeWire,
    BRepBuilderAPI_Sewing,
    BRepBuilderAPI_Transform,
)
from OCP.BRepLib import BRepLib
from OCP.BRepOffsetAPI import BRepOffsetAPI_ThruSections
from OCP.BRepTools import BRepTools
from OCP.gp import gp_Ax1, gp_Dir, gp_Pln, gp_Pnt, gp_Trsf, gp_Vec
from OCP.Standard import Standard_Failure
from OCP.TopAbs import TopAbs_SHELL
from OCP.TopoDS import TopoDS, TopoDS_Solid

from ..design.bearing import BearingDimensions
from ..design.cup import CupDimensions
from ..design.names import WAVE_GENERATOR_PARTS
from ..errors import KernelError, SpecError
from ..theory.coning import ConingLaw, local_curve
from ..theory.kinematics import PitchCurve
from ..theory.outline import PitchOutline
from ..theory.parameters import ProfileParameters
from ..theory.placement import apply_motion, output_rotation, rim_points, tooth_motions, wall_deformation
from .assembly import PART_COLOURS
from .flexspline import cup_body
from .rings import FIT_TOLERANCE, fit_pitch, kernel_step, single_solid
from .wave_generator import CAGE_WIDTH_RATIO, GROOVE_CONFORMITY, POCKET_CLEARANCE

RIM_POINTS = 120
"""Material points per section of the bore and wall outlines (one periodic cubic B-spline each):
through 120 points of a 30 mm circle the B-spline stays within 1.0e-5 mm of it."""

BRIDGE_POINTS = 7
"""Points of the root-land edge between two rigid teeth (ends exact, the inside on the deformed rim)."""

WALL_SECTIONS = 4
"""Sections of the straight cup wall's loft, from the diaphragm's bend towards the rim."""

FILLET_SECTIONS = 7
"""Sections of the rim–wall fillet's loft (equal angles along its arc), if the cup has one."""

LOFT_TOLERANCE = 1e-6
"""``pres3d`` of the lofts [mm] (their section-matching tolerance)."""

SEW_TOLERANCE = 1e-4
"""Edges closer than this [mm] are sewn into one: the deformed wall's round lower edges (B-splines
within 1.0e-5 mm of a circle, :data:`RIM_POINTS`) onto the diaphragm's circles; every other edge
is shared already, so nothing else can be sewn."""

_Z = gp_Ax1(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0))


# --------------------------------------------------------------------------------------------
# Section wires
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _RigidTooth:
    """The rigid part of one FS pitch (every segment but the two half root lands), fitted once.

    Attributes:
        edges: TopoDS edges at z = 0 in the undeformed FS frame, in chain order.
        start, end: the chain's first and last points (2,) [mm] (the root-fillet ends).
        start_angle, end_angle: their polar angles [rad], counter-clockwise from +y.
        root_height: root radius − d_of/2 [mm].
    """

    edges: tuple
    start: np.ndarray
    end: np.ndarray
    start_angle: float
    end_angle: float
    root_height: float


def _rigid_tooth(outline: PitchOutline, half_pitch_diameter: float, tolerance: float) -> _RigidTooth:
    segs = outline.segments
    if len(segs) < 3 or segs[0].role != "root" or segs[-1].role != "root":
        raise SpecError(
            f"an FS outline must start and end with a half root land (role 'root'), got {[s.role for s in segs]}",
            key="sections",
        )
    pitch = fit_pitch(outline, tolerance, merge_joint=False)
    edges = tuple(edge.wrapped for edge in pitch.edges[1:-1])
    start, end = np.asarray(segs[1].start, dtype=float), np.asarray(segs[-2].end, dtype=float)
    root = float(np.hypot(*segs[0].points[0]))
    return _RigidTooth(
        edges,
        start,
        end,
        float(np.arctan2(-start[0], start[1])),
        float(np.arctan2(-end[0], end[1])),
        root - half_pitch_diameter,
    )


def _trsf(angle: float, shift, z: float) -> gp_Trsf:
    """Rotation by ``angle`` about Z, then the translation (shift_x, shift_y, z)."""
    rot = gp_Trsf()
    rot.SetRotation(_Z, float(angle))
    move = gp_Trsf()
    move.SetTranslation(gp_Vec(float(shift[0]), float(shift[1]), float(z)))
    return move.Multiplied(rot)


def _moved_edge(edge, trsf: gp_Trsf):
    return TopoDS.Edge(BRepBuilderAPI_Transform(edge, trsf, True).Shape())


def _interpolated(points: np.ndarray, z: float, periodic: bool, what: str):
    """The B-spline through (n, 2) points at height z, on uniform parameters: every section's
    curve then has the same knots, so a loft through them keeps their knot count (a chord-length
    parametrisation per section made the bore loft 935 poles round and slow to mesh)."""
    with kernel_step(f"interpolating {what}", "check the cup and bearing dimensions"):
        params = [float(i) for i in range(len(points) + int(periodic))]
        edge = bd.Edge.make_spline(
            [(float(x), float(y), float(z)) for x, y in points], periodic=periodic, parameters=params
        )
    return edge.wrapped if not periodic else bd.Wire([edge]).wrapped


def _chain(edges, what: str):
    maker = BRepBuilderAPI_MakeWire()
    for i, edge in enumerate(edges):
        maker.Add(edge)
        if not maker.IsDone():
            raise KernelError(
                f"chaining edge {i} of {what}",
                "the rigid teeth and the root lands must meet end to end",
                f"BRepBuilderAPI_MakeWire error {maker.Error()}",
            )
    wire = maker.Wire()
    if not bd.Wire(wire).is_closed:
        raise KernelError(f"closing {what}", "the last root land must end at the first tooth", "open wire")
    return wire


def _toothed_section_wire(
    tooth: _RigidTooth, curve: PitchCurve, z: float, phi: float, tooth_count: int, rotation: float = 0.0
):
    """The deformed toothed outline of one section at z as one closed wire: per tooth its rigid
    edges and one root land (6 edges per tooth for the conjugate tooth).

    Tooth k's rigid edges are moved by its rigid motion (:func:`~hdcad.theory.placement.tooth_motions`);
    the root land from tooth k to tooth k+1 is a B-spline through :data:`BRIDGE_POINTS` points of
    the deformed rim at the root height (:func:`~hdcad.theory.placement.rim_points`), its ends the
    two teeth's moved root-fillet ends.
    """
    angle, shift = tooth_motions(curve, phi, tooth_count, rotation)
    pitch = 2.0 * math.pi / tooth_count
    edges: list = []
    for k in range(tooth_count):
        trsf = _trsf(angle[k], shift[k], z)
        edges.extend(_moved_edge(edge, trsf) for edge in tooth.edges)
        j = (k + 1) % tooth_count
        a = np.linspace(tooth.end_angle + k * pitch, tooth.start_angle + (k + 1) * pitch, BRIDGE_POINTS)
        pts = rim_points(curve, tooth.root_height, phi, a, rotation)
        pts[0] = apply_motion(angle[k], shift[k], tooth.end[None, :])[0]
        pts[-1] = apply_motion(angle[j], shift[j], tooth.start[None, :])[0]
        edges.append(_interpolated(pts, z, periodic=False, what="a root land"))
    return _chain(edges, f"the toothed section at z = {z:.3f} mm")


def _rim_section_wire(
    curve: PitchCurve, height: float, z: float, phi: float, rotation: float = 0.0, points: int | None = None
):
    """A deformed rim outline (bore or wall) at z: one periodic B-spline edge, counter-clockwise,
    through ``points`` material points equally spaced from +x (the seam of the revolved diaphragm)."""
    n = RIM_POINTS if points is None else int(points)
    a = -0.5 * math.pi + 2.0 * math.pi * np.arange(n) / n
    pts = rim_points(curve, height, phi, a, rotation)
    return _interpolated(pts, z, periodic=True, what=f"the rim outline at z = {z:.3f} mm")


def _loft(wires, what: str):
    """A smooth loft through the wires; returns (lateral faces, first wire, last wire).

    The loft is built as a solid so that its end faces exist; their outer wires are the lateral
    faces' own boundary edges, from which the caller builds its own end faces.
    """
    loft = BRepOffsetAPI_ThruSections(True, False, LOFT_TOLERANCE)
    loft.CheckCompatibility(False)
    for wire in wires:
        loft.AddWire(wire)
    try:
        loft.Build()
        if not loft.IsDone():
            raise KernelError(f"lofting {what}", "use fewer or closer sections", "BRepOffsetAPI_ThruSections not done")
        ends = [TopoDS.Face(loft.FirstShape()), TopoDS.Face(loft.LastShape())]
        lateral = [f for f in _faces_of(loft.Shape()) if not any(f.IsSame(e) for e in ends)]
        return lateral, BRepTools.OuterWire_s(ends[0]), BRepTools.OuterWire_s(ends[1])
    except Standard_Failure as err:
        raise KernelError(f"lofting {what}", "use fewer or closer sections", str(err)) from err


def _counter_clockwise(wire) -> bool:
    """Whether a closed planar wire runs counter-clockwise seen from +z (the shoelace sign of
    points along it, in its own orientation)."""
    curve = BRepAdaptor_CompCurve(wire)
    t = np.linspace(curve.FirstParameter(), curve.LastParameter(), 2001)[:-1]
    pts = np.array([[p.X(), p.Y()] for p in map(curve.Value, t)])
    x, y = pts[:, 0], pts[:, 1]
    return float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))) > 0.0


def _planar_face(z: float, outer, inner, what: str):
    """The plane z bounded by ``outer`` with the hole ``inner`` (both the lofts' own edges), facing +z."""
    with kernel_step(f"building {what}", "the section outlines must not touch"):
        outer = outer if _counter_clockwise(outer) else TopoDS.Wire(outer.Reversed())
        inner = TopoDS.Wire(inner.Reversed()) if _counter_clockwise(inner) else inner
        maker = BRepBuilderAPI_MakeFace(gp_Pln(gp_Pnt(0.0, 0.0, z), gp_Dir(0.0, 0.0, 1.0)), outer, True)
        maker.Add(inner)
        if not maker.IsDone():
            raise KernelError(f"building {what}", "the section outlines must not touch", f"error {maker.Error()}")
        return maker.Face()


def _sewn_solid(faces, what: str) -> bd.Solid:
    """One solid from faces that close up (most edges already shared; the rest within
    :data:`SEW_TOLERANCE`), oriented outwards."""
    with kernel_step(f"sewing {what}", "the lofts and the diaphragm must meet edge to edge"):
        sewing = BRepBuilderAPI_Sewing(SEW_TOLERANCE)
        for face in faces:
            sewing.Add(face)
        sewing.Perform()
        shell = sewing.SewedShape()
        if shell.ShapeType() != TopAbs_SHELL or sewing.NbFreeEdges() or sewing.NbMultipleEdges():
            raise KernelError(
                f"sewing {what}",
                "the lofts and the diaphragm must meet edge to edge",
                f"{sewing.NbFreeEdges()} free and {sewing.NbMultipleEdges()} multiple edges",
            )
        solid = TopoDS_Solid()
        builder = BRep_Builder()
        builder.MakeSolid(solid)
        builder.Add(solid, TopoDS.Shell(shell))
        BRepLib.OrientClosedSolid_s(solid)
    return bd.Solid(solid)


def _faces_of(shape):
    return [f.wrapped for f in bd.Shape.cast(shape).faces()]


def wall_junction(cup: CupDimensions) -> float:
    """z_j [mm]: where the deformed wall leaves the diaphragm kept as manufactured: the top of the
    wall–diaphragm bend plus one wall thickness, at most half-way up the straight wall.

    Raises:
        SpecError: the bend reaches the toothed rim.
    """
    z_bend = cup.fillet_radius + max(cup.diaphragm_thickness, cup.wall_thickness)
    z_straight = cup.cup_length - cup.face_width - _rim_wall_fillet(cup)
    if not z_bend < z_straight:
        raise SpecError(
            f"the diaphragm's bend reaches z = {z_bend:.3f} mm, above the straight wall's end "
            f"{z_straight:.3f} mm; a smaller fillet or a longer cup",
            key="flexspline.cup.fillet_radius",
            value=cup.fillet_radius,
        )
    return min(z_bend + cup.wall_thickness, 0.5 * (z_bend + z_straight))


def _rim_wall_fillet(cup: CupDimensions) -> float:
    """The concave rim–wall fillet radius of the cup profile [mm] (0: a plain step)."""
    return float(getattr(cup, "rim_wall_fillet_radius", 0.0) or 0.0)


def wall_profile(cup: CupDimensions, z_junction: float) -> list[list[tuple[float, float]]]:
    """The outside of the cup wall from z_j to the rim as loft pieces of (z, radius) [mm] sections.

    As :func:`hdcad.cad.flexspline.cup_body` draws it: the straight wall (:data:`WALL_SECTIONS`
    sections) and, if the cup has one, the concave rim–wall fillet up to the rim's underside
    (:data:`FILLET_SECTIONS` sections at equal angles along the arc). Pieces share their end section.
    """
    z_rim = cup.cup_length - cup.face_width
    r_wall = 0.5 * cup.inner_diameter + cup.wall_thickness
    rf = _rim_wall_fillet(cup)
    straight = [(float(z), r_wall) for z in np.linspace(z_junction, z_rim - rf, WALL_SECTIONS)]
    if rf <= 0.0:
        return [straight]
    t = np.linspace(0.0, 0.5 * math.pi, FILLET_SECTIONS)  # from the wall (t = 0) to the rim's underside
    # the arc about (r_wall + rf, z_rim − rf): from the wall's outside up to the rim's underside
    fillet = [(float(z_rim - rf + rf * math.sin(a)), float(r_wall + rf - rf * math.cos(a))) for a in t]
    fillet[-1] = (z_rim, r_wall + rf)
    return [straight, fillet]


def mounted_flexspline(
    sections: Sequence[tuple[float, PitchOutline]],
    params: ProfileParameters,
    coning: ConingLaw,
    cup: CupDimensions,
    wg_angle: float,
    *,
    tolerance: float = FIT_TOLERANCE,
    rotation: float = 0.0,
    timings: dict | None = None,
) -> bd.Solid:
    """The flexspline deformed by the wave generator at WG angle φ, one valid solid (module docstring).

    Args:
        sections: (z [mm], FS PitchOutline) of the toothed rim, z increasing, at least two, the first
            at the rim's start and the last at the open end (e.g. a compensated tooth's
            sections, or the same straight outline at every z); every outline must have the same
            chain of segments.
        params: the spec's profile parameters (d_of, d_or, Zf, Zr, arc-length model).
        coning: δ(z) along the cup (the design's coning law, with the WG's scale).
        cup: the cup dimensions (as manufactured).
        wg_angle: φ [rad], clockwise positive.
        tolerance: flank fit tolerance [mm].
        rotation: a rigid turn of the whole FS about Z [rad], counter-clockwise (e.g. backlash).
        timings: if given, filled with the seconds of each step.
    Returns:
        the mounted FS (a build123d Solid, label ``"flexspline"``).
    Raises:
        SpecError: the sections are too few, not increasing, outside the rim, or not FS outlines.
        KernelError: a kernel step failed.
    """
    t0 = time.perf_counter()
    seconds = {} if timings is None else timings
    z_rim, z_open = cup.cup_length - cup.face_width, cup.cup_length
    zs = [float(z) for z, _ in sections]
    if len(zs) < 2 or any(b <= a for a, b in zip(zs, zs[1:])):
        raise SpecError(
            "give at least two sections, z increasing; try 5 from the rim's start to the open end",
            key="sections",
            value=zs,
        )
    if abs(zs[0] - z_rim) > 1e-9 or abs(zs[-1] - z_open) > 1e-9:
        raise SpecError(
            f"the sections must span the toothed rim z ∈ [{z_rim:.4f}, {z_open:.4f}] mm",
            key="sections",
            value=[zs[0], zs[-1]],
        )
    zf = params.fs_tooth_count
    half_f = 0.5 * params.fs_pitch_diameter
    phi = float(wg_angle)
    fitted: dict[int, _RigidTooth] = {}
    teeth = []
    for _, outline in sections:
        if outline.internal:
            raise SpecError("the mounted flexspline needs external FS outlines (internal=False)", key="sections")
        if outline.tooth_count != zf:
            raise SpecError(f"the outline has {outline.tooth_count} teeth, the flexspline {zf}", key="sections")
        if id(outline) not in fitted:
            fitted[id(outline)] = _rigid_tooth(outline, half_f, tolerance)
        teeth.append(fitted[id(outline)])
    seconds["fit"] = time.perf_counter() - t0

    t1 = time.perf_counter()
    curves = [local_curve(params, float(coning.delta_at(z))) for z in zs]
    tooth_wires = [
        _toothed_section_wire(tooth, curve, z, phi, zf, rotation) for tooth, curve, z in zip(teeth, curves, zs)
    ]
    z_j = wall_junction(cup)
    pieces = wall_profile(cup, z_j)

    def wall_curve(z):
        return curves[0] if z >= z_rim else local_curve(params, float(wall_deformation(coning, z, z_j, z_rim)))

    h_bore = 0.5 * cup.inner_diameter - half_f
    # the bore through the straight wall's sections and the rim's (δ_w meets δ(z) with its slope)
    bore_wires = [_rim_section_wire(wall_curve(z), h_bore, z, phi, rotation) for z, _ in pieces[0] if z < z_rim]
    bore_wires += [_rim_section_wire(c, h_bore, z, phi, rotation) for c, z in zip(curves, zs)]
    wall_wires = [
        [_rim_section_wire(wall_curve(z), r - half_f, z, phi, rotation) for z, r in piece] for piece in pieces
    ]
    seconds["sections"] = time.perf_counter() - t1

    t1 = time.perf_counter()
    teeth_faces, teeth_first, teeth_last = _loft(tooth_wires, "the toothed rim")
    bore_faces, _, bore_last = _loft(bore_wires, "the bore")
    wall_faces, wall_last = [], None
    for wires in wall_wires:
        piece_faces, _, wall_last = _loft(wires, "the cup wall")
        wall_faces += piece_faces
    seconds["loft"] = time.perf_counter() - t1

    t1 = time.perf_counter()
    # the lofts' lateral faces face out of their own solids: out of the FS for the teeth and the
    # wall, into the FS for the bore; the planar faces are made facing +z
    faces = teeth_faces + wall_faces + [f.Reversed() for f in bore_faces]
    faces.append(_planar_face(z_open, teeth_last, bore_last, "the open-end face"))
    faces.append(_planar_face(z_rim, teeth_first, wall_last, "the rim's step face").Reversed())
    seconds["faces"] = time.perf_counter() - t1

    t1 = time.perf_counter()
    r_bore, r_out = 0.5 * cup.inner_diameter, 0.5 * cup.root_diameter + cup.module
    with kernel_step("cutting the wall off the cup body at z_j", "check the cup dimensions"):
        body = cup_body(cup)
        tool = bd.Solid.make_cylinder(r_out, z_rim, bd.Plane.XY.offset(z_j)).cut(
            bd.Solid.make_cylinder(r_bore - 0.5 * cup.wall_thickness, z_rim, bd.Plane.XY.offset(z_j))
        )
        lower = single_solid(body.cut(tool), "cutting the wall off the cup body at z_j")
    # turned with its geometry (not by a location): its faces are sewn to faces in the global frame,
    # and a mesh of located faces would not share bitwise-equal nodes along the sewn edges
    turn = gp_Trsf()
    turn.SetRotation(_Z, output_rotation(curves[0], phi) + rotation)
    lower = bd.Solid(BRepBuilderAPI_Transform(lower.wrapped, turn, True).Shape())

    def is_cut_face(face) -> bool:
        return (
            face.geom_type == bd.GeomType.PLANE
            and abs(face.center().Z - z_j) < 1e-9
            and min(math.hypot(v.X, v.Y) for v in face.vertices()) > r_bore - 1e-6
        )

    # the diaphragm's faces but the wall's cut face at z_j, where the deformed wall goes on
    faces += [f.wrapped for f in lower.faces() if not is_cut_face(f)]
    seconds["diaphragm"] = time.perf_counter() - t1
    t1 = time.perf_counter()
    fs = _sewn_solid(faces, "the mounted flexspline")
    seconds["sew"] = time.perf_counter() - t1
    seconds["total"] = time.perf_counter() - t0
    fs.label = "flexspline"
    return fs


# --------------------------------------------------------------------------------------------
# The bearing, as bought and mounted
# --------------------------------------------------------------------------------------------


def bearing_radii(bearing: BearingDimensions) -> dict[str, float]:
    """The radius [mm] of every bearing surface as bought (round): the keys of
    :meth:`~hdcad.design.bearing.BearingDimensions.offsets`, measured from the outer race's outside D/2."""
    offsets = bearing.offsets(bearing.outer_diameter, bearing.outer_diameter)
    return {name: 0.5 * bearing.outer_diameter - off for name, off in offsets.items()}


def _race(r_out: float, r_in: float, width: float, z0: float, groove: tuple[float, float] | None, what: str):
    """A round race: its section (the rectangle less the groove circle, a 2D cut) revolved once."""
    with kernel_step(f"revolving the {what}", "check the bearing dimensions"):
        rect = bd.Face(
            bd.Wire.make_polygon(
                [(r_in, 0.0, z0), (r_out, 0.0, z0), (r_out, 0.0, z0 + width), (r_in, 0.0, z0 + width)], close=True
            )
        )
        if groove is not None:
            r_path, radius = groove
            plane = bd.Plane(origin=(r_path, 0.0, z0 + 0.5 * width), x_dir=(1.0, 0.0, 0.0), z_dir=(0.0, -1.0, 0.0))
            disc = bd.Face(bd.Wire([bd.Edge.make_circle(radius, plane)]))
            rect = rect.cut(disc).faces()[0]
        return bd.Solid.revolve(rect, 360.0, bd.Axis.Z)


def bearing_as_bought(
    bearing: BearingDimensions, z_centre: float = 0.0, *, grooves: bool = True, balls: bool = True
) -> dict[str, bd.Shape]:
    """The flexible bearing undeformed (as bought, round), centred axially on ``z_centre``.

    Races with ball grooves (the groove radius :data:`~hdcad.cad.wave_generator.GROOVE_CONFORMITY`
    × ball diameter about the pitch circle), balls on the pitch circle (the first on +Y), and, if
    ``bearing.cage``, the cage with one pocket per ball; the same proportions as the mounted
    bearing of :func:`hdcad.cad.wave_generator.bearing_parts`.

    Returns:
        {"bearing_outer_race", "bearing_inner_race"[, "bearing_balls"][, "bearing_cage"]}, labelled.
    Raises:
        KernelError: a kernel step failed.
    """
    radii = bearing_radii(bearing)
    z0 = z_centre - 0.5 * bearing.width
    groove = None
    if grooves and bearing.groove_depth > 0.0:
        groove = (radii["ball_path"], GROOVE_CONFORMITY * bearing.ball_diameter)
    parts: dict[str, bd.Shape] = {
        "bearing_outer_race": _race(
            radii["outer_race_outer"], radii["outer_race_inner"], bearing.width, z0, groove, "outer race"
        ),
        "bearing_inner_race": _race(
            radii["inner_race_outer"], radii["inner_race_inner"], bearing.width, z0, groove, "inner race"
        ),
    }
    n = bearing.ball_count
    a = 2.0 * math.pi * np.arange(n) / n
    centres = np.column_stack([-radii["ball_path"] * np.sin(a), radii["ball_path"] * np.cos(a)])
    if balls:
        ball = bd.Solid.make_sphere(0.5 * bearing.ball_diameter)
        parts["bearing_balls"] = bd.Compound(
            [ball.moved(bd.Location((float(x), float(y), z_centre))) for x, y in centres]
        )
    if bearing.cage:
        width = CAGE_WIDTH_RATIO * bearing.width
        zc0 = z_centre - 0.5 * width
        with kernel_step("building the cage", "check ball count and cage thickness"):
            ring = bd.Solid.make_cylinder(radii["cage_outer"], width, bd.Plane(origin=(0.0, 0.0, zc0))).cut(
                bd.Solid.make_cylinder(radii["cage_inner"], width, bd.Plane(origin=(0.0, 0.0, zc0)))
            )
            length = 4.0 * bearing.cage_radial_thickness
            pockets = []
            for x, y in centres:
                normal = np.array([x, y]) / math.hypot(x, y)
                origin = (float(x - 0.5 * length * normal[0]), float(y - 0.5 * length * normal[1]), z_centre)
                plane = bd.Plane(origin=origin, z_dir=(float(normal[0]), float(normal[1]), 0.0))
                pockets.append(bd.Solid.make_cylinder(0.5 * POCKET_CLEARANCE * bearing.ball_diameter, length, plane))
            parts["bearing_cage"] = single_solid(ring.solids()[0].cut(*pockets), "cutting the cage pockets")
    for name, shape in parts.items():
        shape.label = name
        shape.color = bd.Color(*PART_COLOURS.get(name, (0.7, 0.7, 0.7)))
    return parts


def turned(shape: bd.Shape, angle: float) -> bd.Shape:
    """A copy turned by ``angle`` [rad] counter-clockwise about Z, label and colour kept.

    A compound (the balls) is rebuilt from its turned children: a compound carrying a location of
    its own loses its colour in the STEP writer (read back with none)."""
    degrees = math.degrees(angle)
    out: bd.Shape
    if isinstance(shape, bd.Compound):
        out = bd.Compound([child.rotate(bd.Axis.Z, degrees) for child in shape])
    else:
        out = shape.rotate(bd.Axis.Z, degrees)
    out.label, out.color = shape.label, shape.color
    return out


# --------------------------------------------------------------------------------------------
# The assembly as mounted
# --------------------------------------------------------------------------------------------

WG_PART_NAMES = WAVE_GENERATOR_PARTS
"""The parts that turn with the wave generator."""


def straight_sections(
    outline: PitchOutline,
    z_rim: float,
    z_open: float,
    count: int = 5,
) -> list[tuple[float, PitchOutline]]:
    """The same (straight) FS outline at ``count`` sections evenly spaced over the rim."""
    return [(float(z), outline) for z in np.linspace(z_rim, z_open, count)]


def mounted_parts(
    design: Any,
    built: Any,
    wg_angle: float,
    sections: Sequence[tuple[float, PitchOutline]] | None = None,
    *,
    rotation: float = 0.0,
    flexspline: bd.Solid | None = None,
    timings: dict | None = None,
) -> dict[str, bd.Shape]:
    """Every part as mounted at WG angle φ, named and coloured like :data:`hdcad.cad.assembly.PART_COLOURS`.

    The FS deformed (:func:`mounted_flexspline`), the CS as built, the cam and the mounted bearing
    (as built on the WG curve) turned by −φ about Z. Ready for
    ``write_step(assembly(parts), "assembly.step")`` and for an assembly mesh.

    Args:
        design: a :class:`hdcad.pipeline.DriveDesign` (params, coning, dimensions, fs, fs_section_outlines).
        built: the :class:`hdcad.cad.assembly.BuiltDrive` of that design (its CS, cam and bearing).
        wg_angle: φ [rad], clockwise positive.
        sections: (z, FS outline) over the rim; default: the design's own (its coning-compensated
            sections, ``design.fs_section_outlines()``, or its straight tooth at 5 sections).
        rotation: a rigid turn of the FS [rad] (counter-clockwise), e.g. to show backlash.
        flexspline: the mounted FS if it is built already (:func:`mounted_flexspline` at this
            ``wg_angle``); then ``sections`` and ``rotation`` are not used.
        timings: filled with the FS build's seconds, if given.
    Raises:
        SpecError, KernelError: as :func:`mounted_flexspline`.
    """
    dims = design.dimensions
    fs = flexspline
    if fs is None:
        if sections is None:
            own = getattr(design, "fs_section_outlines", None)
            sections = (own() if own is not None else None) or straight_sections(
                design.fs.outline, dims.z_rim, dims.z_open
            )
        fs = mounted_flexspline(
            sections, design.params, design.coning, dims.cup, wg_angle, rotation=rotation, timings=timings
        )
    parts: dict[str, bd.Shape] = {"flexspline": fs}
    for name, shape in built.parts.items():
        if name == "flexspline":
            continue
        parts[name] = turned(shape, -wg_angle) if name in WG_PART_NAMES else shape
    for name, shape in parts.items():
        shape.label = name
        shape.color = bd.Color(*PART_COLOURS.get(name, (0.7, 0.7, 0.7)))
    return parts
