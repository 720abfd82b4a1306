"""The drive as mounted: the deformed flexspline B-rep against the theory, the 3D check and the parts.

The paper design is built once per module (``build_solids``); the mounted FS is built at WG angles
0 and 17° (its own coning-compensated sections) and once with the straight tooth. Meshes are made
at the 3D check's deflections (m/200 for the toothed parts, twice that for the wave generator) and
compared with manifold3d.
"""

from __future__ import annotations

import dataclasses
import math
import time

import build123d as bd
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from OCP.BRep import BRep_Tool
from OCP.BRepTools import BRepTools
from scipy.integrate import quad
from scipy.optimize import brentq
from scipy.spatial import cKDTree

from hdcad.cad.assembly import PART_COLOURS, assembly
from hdcad.cad.export import write_step
from hdcad.cad.mounted import (
    bearing_as_bought,
    bearing_radii,
    mounted_flexspline,
    mounted_parts,
    straight_sections,
    wall_junction,
)
from hdcad.cad.tessellate import is_closed_oriented, tessellate
from hdcad.check.assembly3d import Check3DSettings, mesh_deflections
from hdcad.check.manifolds import overlap_depth, rotate_z, to_manifold
from hdcad.errors import SpecError
from hdcad.pipeline import build_solids, check_3d, design_drive, export_deflections, mounted_meshes
from hdcad.theory.compensation import ARCSEC
from hdcad.theory.coning import ConingLaw, local_curve
from hdcad.theory.meshing import deformed_bore, deformed_fs_outline, tooth_margins, tooth_state_phis
from hdcad.theory.placement import apply_motion, output_rotation, rim_points, tooth_motions, wall_deformation

pytestmark = pytest.mark.cad

PHI_17 = math.radians(17.0)
MICRON = 1e-3


# --------------------------------------------------------------------------------------------
# fixtures: everything built once
# --------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def design():
    return design_drive(None)


@pytest.fixture(scope="module")
def built(design):
    """Every part as ``hdcad build`` makes it, but the races without their ball grooves (the 3D check
    reads the races that way too: the grooves face the balls, never the FS or the CS)."""
    return build_solids(design, grooves=False, check=False)


@pytest.fixture(scope="module")
def deflections(design):
    return mesh_deflections(design.params, Check3DSettings())


@pytest.fixture(scope="module")
def part_meshes(built, deflections):
    """The built parts as the 3D check meshes them (its deflections, the lofted FS as lofted)."""
    return {name: tessellate(built.parts[name], lin, lofted=name in built.lofted) for name, lin in deflections.items()}


@pytest.fixture(scope="module")
def solids(part_meshes):
    return {name: to_manifold(V, F, name) for name, (V, F) in part_meshes.items() if name != "flexspline"}


@pytest.fixture(scope="module")
def report_3d(design, part_meshes, deflections):
    """The 3D check at WG angle 0 on the same meshes (its FS: the built FS mesh, warped)."""
    return check_3d(design, part_meshes, angles=1, mesh_deflection=deflections, sections_2d=False)


def _own_sections(design):
    """The design's FS sections: its coning-compensated ones, or its straight tooth at 5 sections."""
    dims = design.dimensions
    return design.fs_section_outlines() or straight_sections(design.fs.outline, dims.z_rim, dims.z_open)


class _Mounted:
    """Mounted FS B-reps and their meshes, each made once."""

    def __init__(self, design, deflection):
        self.design, self.deflection = design, deflection
        self.cache: dict = {}

    def get(self, phi: float, straight: bool = False):
        key = (phi, straight)
        if key not in self.cache:
            d, dims = self.design, self.design.dimensions
            sections = straight_sections(d.fs.outline, dims.z_rim, dims.z_open) if straight else _own_sections(d)
            timings: dict = {}
            t0 = time.perf_counter()
            solid = mounted_flexspline(sections, d.params, d.coning, dims.cup, phi, timings=timings)
            seconds = time.perf_counter() - t0
            V, F = tessellate(solid, self.deflection, lofted=True)
            self.cache[key] = {
                "solid": solid,
                "seconds": seconds,
                "timings": timings,
                "mesh": (V, F),
                "manifold": to_manifold(V, F, "mounted flexspline"),
                "sections": sections,
            }
        return self.cache[key]


@pytest.fixture(scope="module")
def mounted(design, deflections):
    return _Mounted(design, deflections["flexspline"])


# --------------------------------------------------------------------------------------------
# helpers: B-rep sections at z, distances to polylines, backlash
# --------------------------------------------------------------------------------------------


def _faces_spanning(solid, z0: float, z1: float):
    """The lofted (B-spline) faces whose vertices run from z0 to z1."""
    out = []
    for face in solid.faces():
        if face.geom_type != bd.GeomType.BSPLINE:
            continue
        zs = [v.Z for v in face.vertices()]
        if abs(min(zs) - z0) < 1e-6 and abs(max(zs) - z1) < 1e-6:
            out.append(face)
    return out


def _iso_z(face, z: float, n: int) -> np.ndarray:
    """Points of a lofted face at height z: for n values of u, the v with z(u, v) = z (bisection)."""
    surf = BRep_Tool.Surface_s(face.wrapped)
    u0, u1, v0, v1 = BRepTools.UVBounds_s(face.wrapped)
    pts = []
    for u in np.linspace(u0, u1, n):
        v = brentq(lambda v, u=u: surf.Value(u, v).Z() - z, v0, v1, xtol=1e-15)
        p = surf.Value(u, v)
        pts.append((p.X(), p.Y()))
    return np.array(pts)


def _distance_to_polylines(points: np.ndarray, polylines) -> np.ndarray:
    """Distance [mm] of each point to the nearest segment of the polylines."""
    a = np.concatenate([p[:-1] for p in polylines])
    b = np.concatenate([p[1:] for p in polylines])
    _, idx = cKDTree(0.5 * (a + b)).query(points, k=8)
    best = np.full(len(points), np.inf)
    for j in range(idx.shape[1]):
        pa, pb = a[idx[:, j]], b[idx[:, j]]
        ab = pb - pa
        t = np.clip(((points - pa) * ab).sum(axis=1) / np.maximum((ab * ab).sum(axis=1), 1e-30), 0.0, 1.0)
        best = np.minimum(best, np.hypot(*(pa + t[:, None] * ab - points).T))
    return best


def _tooth_section_deviation(design, solid, z: float, phi: float) -> tuple[float, float]:
    """(theory → B-rep, B-rep → theory) largest distance [mm] of the toothed outline at z."""
    dims = design.dimensions
    faces = _faces_spanning(solid, dims.z_rim, dims.z_open)
    assert len(faces) == 6 * design.params.fs_tooth_count
    polylines = [_iso_z(f, z, 24) for f in faces]
    curve = local_curve(design.params, float(design.coning.delta_at(z)))
    theory = deformed_fs_outline(curve, design.fs_tooth_at(z), phi)
    forward = _distance_to_polylines(theory, polylines).max()
    backward = _distance_to_polylines(np.concatenate(polylines), [np.vstack([theory, theory[:1]])]).max()
    return float(forward), float(backward)


def _backlash(design, zs, tooth_at, phi: float) -> tuple[float, float]:
    """How far the FS turns counter-clockwise / clockwise [rad] before a tooth of any of the sections
    zs touches the CS (the theory's per-tooth margins, :func:`hdcad.theory.meshing.tooth_margins`)."""
    states = tooth_state_phis(phi, design.params.fs_tooth_count, design.params.cs_tooth_count)
    ccw = cw = math.inf
    for z in zs:
        curve = local_curve(design.params, float(design.coning.delta_at(z)))
        a, b, _ = tooth_margins(curve, tooth_at(z), design.cs, states)
        ccw, cw = min(ccw, float(a.min())), min(cw, float(b.min()))
    return ccw, cw


def _volume_tolerance(design, deflection: float) -> float:
    """face width × max(1e-6, ε²/2): false overlap of touching meshes per mm of face width."""
    return design.dimensions.cup.face_width * max(1e-6, 0.5 * deflection * deflection)


# --------------------------------------------------------------------------------------------
# the placement (pure numpy)
# --------------------------------------------------------------------------------------------


@settings(max_examples=25, deadline=None)
@given(phi=st.floats(-math.pi, math.pi), scale=st.floats(0.0, 1.5), rotation=st.floats(-1e-3, 1e-3))
def test_tooth_motions_place_teeth_like_the_meshing(design, phi, scale, rotation):
    """A tooth moved by its rigid motion = hdcad.theory.meshing's point placement; a rim point on a
    tooth's axis = the rigid motion of that axis point (the two placements of the module agree)."""
    params = design.params
    curve = local_curve(params, scale * params.radial_deformation)
    angle, shift = tooth_motions(curve, phi, params.fs_tooth_count, rotation)
    pts = design.fs.tooth_frame[:-1] + [0.0, 0.5 * params.fs_pitch_diameter]
    moved = np.concatenate([apply_motion(angle[k], shift[k], pts) for k in range(params.fs_tooth_count)])
    ref = deformed_fs_outline(curve, design.fs, phi, rotation)
    assert np.abs(moved - ref).max() < 1e-9
    k = np.arange(0, params.fs_tooth_count, 7)
    h = -0.8
    on_axis = rim_points(curve, h, phi, 2.0 * math.pi * k / params.fs_tooth_count, rotation)
    axis_point = np.array([[0.0, 0.5 * params.fs_pitch_diameter + h]])
    rigid = np.concatenate([apply_motion(angle[j], shift[j], axis_point) for j in k])
    assert np.abs(on_axis - rigid).max() < 1e-9


def test_an_undeformed_rim_turns_by_the_reduction(design):
    """With δ = 0 a rim point only turns, by (i − 1)·φ = φ·(Zr − Zf)/Zf (the output rotation)."""
    params = design.params
    curve = local_curve(params, 0.0)
    a = np.linspace(0.0, 2.0 * math.pi, 13)
    phi, r = 0.9, 0.5 * params.fs_pitch_diameter - 0.7
    turn = phi * (params.cs_tooth_count - params.fs_tooth_count) / params.fs_tooth_count
    assert output_rotation(curve, phi) == pytest.approx(turn, rel=1e-12)
    expected = np.column_stack([-r * np.sin(a + turn), r * np.cos(a + turn)])
    assert np.abs(rim_points(curve, -0.7, phi, a) - expected).max() < 1e-12


def test_the_wall_is_round_at_the_diaphragm_and_coned_at_the_rim(design):
    law, cup = design.coning, design.dimensions.cup
    z_j, z_rim = wall_junction(cup), design.dimensions.z_rim
    assert wall_deformation(law, z_j, z_j, z_rim) == pytest.approx(0.0, abs=1e-15)
    assert wall_deformation(law, z_rim, z_j, z_rim) == pytest.approx(float(law.delta_at(z_rim)), rel=1e-12)
    h = 1e-4
    slope = (wall_deformation(law, z_rim, z_j, z_rim) - wall_deformation(law, z_rim - h, z_j, z_rim)) / h
    assert slope == pytest.approx(law.slope, rel=1e-3)
    zs = np.linspace(z_j, z_rim, 9)
    assert np.all(wall_deformation(law, zs, z_j, z_rim) <= law.delta_at(zs) + 1e-15)
    with pytest.raises(ValueError, match="below the rim"):
        wall_deformation(law, 0.0, z_rim, z_rim)


# --------------------------------------------------------------------------------------------
# the mounted flexspline B-rep
# --------------------------------------------------------------------------------------------


def test_mounted_flexspline_is_one_valid_solid(design, mounted):
    m = mounted.get(0.0)
    solid = m["solid"]
    assert isinstance(solid, bd.Solid)
    assert len(solid.solids()) == 1
    assert solid.is_valid  # BRepCheck
    teeth = _faces_spanning(solid, design.dimensions.z_rim, design.dimensions.z_open)
    assert len(teeth) == 6 * design.params.fs_tooth_count  # one lofted face per section edge
    assert is_closed_oriented(m["mesh"][1])
    print(
        f"mounted FS: {m['seconds']:.2f} s, {len(solid.faces())} faces, {m['mesh'][1].shape[0]} triangles, "
        f"steps { ({k: round(v, 2) for k, v in m['timings'].items()}) }"
    )


def _length_gain(design, delta: float) -> float:
    """L − π·d_of [mm]: how much longer the pitch curve r = d_of/2 + (δ/2)·cos 2θ is than the neutral
    line it stands for (the paper's arc length ∫ r dθ keeps π·d_of; the true length is
    ∫ √(r² + r'²) dθ), by the trapezoidal rule, spectrally exact for this periodic integrand."""
    theta = np.linspace(0.0, 2.0 * math.pi, 2049)[:-1]
    half = 0.5 * design.params.fs_pitch_diameter
    r, dr = half + 0.5 * delta * np.cos(2.0 * theta), -delta * np.sin(2.0 * theta)
    return float(2.0 * math.pi * np.mean(np.hypot(r, dr)) - math.pi * design.params.fs_pitch_diameter)


def test_the_deformation_keeps_the_volume(design, built, mounted):
    """Rigid teeth and normal offsets keep every section's area but for the neutral line's own
    lengthening: a parallel curve at distance h of a closed convex curve of length L has the length
    L + 2π·h (Steiner), so a ring between the heights h1 < h2 gains (L − π·d_of)·(h2 − h1). The
    mounted FS gains that, integrated over the wall (δ_w) and the rim (up to its root height), on
    the manufactured volume; with δ = 0 it has the manufactured volume exactly."""
    dims, cup = design.dimensions, design.dimensions.cup
    reference = built.parts["flexspline"].volume
    half = 0.5 * design.params.fs_pitch_diameter
    z_j, z_rim = wall_junction(cup), dims.z_rim
    h_bore = 0.5 * cup.inner_diameter - half
    rf = getattr(cup, "rim_wall_fillet_radius", 0.0)
    r_wall = 0.5 * cup.inner_diameter + cup.wall_thickness

    def wall(z):  # the wall's outside: straight, then the concave rim–wall fillet about (r_wall + rf, z_rim − rf)
        dz = max(z - (z_rim - rf), 0.0)
        r_out = r_wall + rf - math.sqrt(max(rf * rf - dz * dz, 0.0)) if rf > 0.0 else r_wall
        return _length_gain(design, float(wall_deformation(design.coning, z, z_j, z_rim))) * (r_out - half - h_bore)

    def rim(z):
        root = design.fs_sections.root_radius_at(z) if design.fs_sections is not None else half + design.fs.root_height
        return _length_gain(design, float(design.coning.delta_at(z))) * (root - half - h_bore)

    gain = quad(wall, z_j, z_rim, limit=200)[0] + quad(rim, z_rim, dims.z_open)[0]
    volume = mounted.get(0.0)["solid"].volume
    assert gain > 1.0
    assert volume - reference == pytest.approx(gain, rel=0.15)
    assert abs(volume - reference - gain) < 3e-5 * reference
    flat = dataclasses.replace(design.coning, delta=0.0)
    undeformed = mounted_flexspline(_own_sections(design), design.params, flat, cup, 0.0)
    assert undeformed.volume == pytest.approx(reference, rel=1e-6)
    print(
        f"volume: manufactured {reference:.3f}, mounted {volume:.3f}, gain {volume - reference:.3f} mm³, "
        f"Steiner {gain:.3f} mm³; at δ = 0 {undeformed.volume - reference:+.2e} mm³"
    )


@pytest.mark.parametrize("phi", [0.0, PHI_17])
def test_transverse_sections_match_the_theory(design, mounted, phi):
    """At a loft section and half-way between two, the B-rep's toothed outline lies within 1 µm of
    hdcad.theory.meshing.deformed_fs_outline of that section's δ(z) and tooth (both ways), and its
    bore within 1 µm of deformed_bore."""
    solid = mounted.get(phi)["solid"]
    dims = design.dimensions
    zs = [z for z, _ in _own_sections(design)]
    for z in (zs[2], 0.5 * (zs[3] + zs[4])):
        forward, backward = _tooth_section_deviation(design, solid, z, phi)
        assert forward < 1.0 * MICRON, f"z = {z}"
        assert backward < 1.0 * MICRON, f"z = {z}"
    bore = _faces_spanning(solid, wall_junction(dims.cup), dims.z_open)
    assert len(bore) == 1
    depth = 0.5 * (design.params.fs_pitch_diameter - dims.cup.inner_diameter)
    for z in (dims.z_wave_generator, zs[-1] - 0.3):
        pts = _iso_z(bore[0], z, 720)
        theory = deformed_bore(local_curve(design.params, float(design.coning.delta_at(z))), depth, phi)
        assert _distance_to_polylines(pts, [np.vstack([theory, theory[:1]])]).max() < 1.0 * MICRON


def test_the_deformation_turns_with_the_wave_generator(design, mounted):
    """At 17° the FS is not the one of 0°: its sections miss the 0° theory by far (and match the
    17° theory, :func:`test_transverse_sections_match_the_theory`), and its bore's major axis has
    turned clockwise by 17°."""
    dims = design.dimensions
    late = mounted.get(PHI_17)
    forward, _ = _tooth_section_deviation(design, late["solid"], dims.z_open - 1e-9, 0.0)
    assert forward > 50.0 * MICRON
    bore = _faces_spanning(late["solid"], wall_junction(dims.cup), dims.z_open)[0]
    pts = _iso_z(bore, dims.z_open - 0.3, 1441)
    far = pts[np.argmax(np.hypot(pts[:, 0], pts[:, 1]))]
    axis = math.degrees(math.atan2(-far[0], far[1]))  # counter-clockwise from +y
    assert (axis + 17.0 + 90.0) % 180.0 - 90.0 == pytest.approx(0.0, abs=0.5)


# --------------------------------------------------------------------------------------------
# the mounted assembly, with manifold3d
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("phi", [0.0, PHI_17])
def test_the_mounted_fs_does_not_interfere_with_the_cs(design, mounted, solids, report_3d, phi):
    """FS∩CS is no deeper than the 3D check's mesh tolerance (2ε: its estimate 3·V/A per piece);
    at 0° the volume equals the 3D check's (its warped mesh of the built FS) within 5 %."""
    m = mounted.get(phi)
    inter = m["manifold"] ^ solids["circular_spline"]
    depth_tolerance = 2.0 * mounted.deflection
    assert overlap_depth(inter) <= depth_tolerance
    if phi == 0.0:
        assert report_3d["wg_angle_deg"] == [0.0]
        assert inter.volume() == pytest.approx(report_3d["fs_cs_volume_mm3"][0], rel=0.05)
    print(
        f"φ = {math.degrees(phi):.0f}°: FS∩CS {inter.volume():.3e} mm³, depth {overlap_depth(inter) * 1e3:.3f} µm "
        f"(3D check at 0°: {report_3d['fs_cs_volume_mm3'][0]:.3e} mm³)"
    )


def test_a_straight_tooth_touches_within_the_volume_tolerance(design, mounted, solids):
    """The straight tooth meets the CS near the design section only: FS∩CS ≤ face width × max(1e-6,
    ε²/2), and turning it past its backlash by 20″ either way overlaps by more than 10× that."""
    m = mounted.get(0.0, straight=True)
    tol = _volume_tolerance(design, mounted.deflection)
    fs, cs = m["manifold"], solids["circular_spline"]
    assert (fs ^ cs).volume() <= tol
    ccw, cw = _backlash(design, [z for z, _ in m["sections"]], lambda z: design.fs, 0.0)
    for sign, play in ((+1, ccw), (-1, cw)):
        turned = rotate_z(fs, sign * (max(play, 0.0) + 20.0 * ARCSEC))
        assert (turned ^ cs).volume() > 10.0 * tol


@pytest.mark.parametrize("phi", [0.0, PHI_17])
def test_the_teeth_are_engaged(design, mounted, solids, phi):
    """Contact proof: turned past its backlash by 20″ either way the FS overlaps the CS by more than
    10× the volume tolerance and 10× its overlap in place, and deeper than in place."""
    m = mounted.get(phi)
    fs, cs = m["manifold"], solids["circular_spline"]
    here = fs ^ cs
    ccw, cw = _backlash(design, [z for z, _ in m["sections"]], design.fs_tooth_at, phi)
    tol = _volume_tolerance(design, mounted.deflection)
    for sign, play in ((+1, ccw), (-1, cw)):
        inter = rotate_z(fs, sign * (max(play, 0.0) + 20.0 * ARCSEC)) ^ cs
        assert inter.volume() > max(10.0 * tol, 10.0 * here.volume())
        assert overlap_depth(inter) > overlap_depth(here)


@pytest.mark.parametrize("phi", [0.0, PHI_17])
def test_the_wave_generator_clears_the_cs(design, solids, phi):
    for name in ("wave_generator_cam", "bearing_outer_race", "bearing_inner_race"):
        assert (rotate_z(solids[name], -phi) ^ solids["circular_spline"]).volume() == 0.0, name


def test_the_bearing_press_fit_is_the_3d_checks(design, mounted, solids, report_3d):
    """FS∩(mounted outer race) at WG angle 0 = the 3D check's press-fit volume there, within 5 %."""
    press = (mounted.get(0.0)["manifold"] ^ solids["bearing_outer_race"]).volume()
    expected = report_3d["race_fs_volume_mm3"][0]
    assert expected > 1.0  # a real press fit (the rigid race against the coned bore), not numerical contact
    assert press == pytest.approx(expected, rel=0.05)
    print(f"press fit: B-rep mesh {press:.3f} mm³, 3D check {expected:.3f} mm³")


def test_mounted_meshes_are_the_built_meshes_turned_with_the_wave_generator(design, built):
    """A WG part's mesh in the mounted assembly is its built mesh turned by −φ (as the B-rep is
    turned), the CS's is its own; from the known meshes or tessellated when unknown."""
    names = ("circular_spline", "wave_generator_cam")
    every = mounted_parts(design, built, PHI_17, flexspline=built.parts["flexspline"])
    mounted = {n: every[n] for n in names}
    lin = export_deflections(design, names)
    known = {n: tessellate(built.parts[n], lin[n], 0.1) for n in names}
    for reused in (known, {"circular_spline": known["circular_spline"]}):
        out = mounted_meshes(design, built, mounted, reused, PHI_17, 0.1)
        assert list(out) == list(names)
        assert out["circular_spline"][0] is known["circular_spline"][0]
        V, F = out["wave_generator_cam"]
        direct = tessellate(mounted["wave_generator_cam"], lin["wave_generator_cam"], 0.1)[0]
        distance, _ = cKDTree(direct).query(V)
        assert distance.max() < 1e-9 and V.shape == direct.shape
        assert F.shape == known["wave_generator_cam"][1].shape


# --------------------------------------------------------------------------------------------
# the bearing as bought, the parts as mounted
# --------------------------------------------------------------------------------------------


def _race_volume(r_face: float, r_other: float, width: float, r_path: float, groove_radius: float) -> float:
    """Closed form (Pappus): the annulus less the groove, a circular segment of the groove circle
    (depth h beyond the race's ball-side face) revolved about its centroid."""
    h = groove_radius - abs(r_face - r_path)
    alpha = 2.0 * math.acos((groove_radius - h) / groove_radius)
    area = 0.5 * groove_radius**2 * (alpha - math.sin(alpha))
    centroid = 4.0 * groove_radius * math.sin(0.5 * alpha) ** 3 / (3.0 * (alpha - math.sin(alpha)))
    r_centroid = r_path + math.copysign(centroid, r_face - r_path)
    return math.pi * abs(r_other**2 - r_face**2) * width - 2.0 * math.pi * r_centroid * area


def test_the_bearing_as_bought_is_round(design):
    bearing = design.dimensions.bearing
    parts = bearing_as_bought(bearing, design.dimensions.z_wave_generator)
    radii = bearing_radii(bearing)
    groove = 0.52 * bearing.ball_diameter
    outer, inner = parts["bearing_outer_race"], parts["bearing_inner_race"]
    for race, diameter in ((outer, bearing.outer_diameter), (inner, 2.0 * radii["inner_race_outer"])):
        size = race.bounding_box().size
        assert abs(size.X - size.Y) < 1.0 * MICRON
        assert size.X == pytest.approx(diameter, abs=1.0 * MICRON)
        assert size.Z == pytest.approx(bearing.width, abs=1.0 * MICRON)
        assert race.is_valid
    assert bearing.outer_diameter == pytest.approx(60.0)
    assert outer.volume == pytest.approx(
        _race_volume(radii["outer_race_inner"], radii["outer_race_outer"], bearing.width, radii["ball_path"], groove),
        rel=1e-9,
    )
    assert inner.volume == pytest.approx(
        _race_volume(radii["inner_race_outer"], radii["inner_race_inner"], bearing.width, radii["ball_path"], groove),
        rel=1e-9,
    )
    centres = np.array([[s.center().X, s.center().Y] for s in parts["bearing_balls"].solids()])
    assert len(centres) == bearing.ball_count
    assert np.hypot(*centres.T) == pytest.approx(0.5 * bearing.pitch_diameter, abs=1e-9)
    assert parts["bearing_cage"].is_valid
    assert all(parts[name].label == name for name in parts)


def test_mounted_parts_are_named_coloured_and_in_place(design, built, mounted, tmp_path):
    phi = PHI_17
    parts = mounted_parts(design, built, phi, flexspline=mounted.get(phi)["solid"])
    assert list(parts) == list(built.parts)
    for name, shape in parts.items():
        assert shape.label == name
        assert tuple(shape.color)[:3] == pytest.approx(PART_COLOURS[name], abs=1e-6)
    assert parts["circular_spline"] is built.parts["circular_spline"]
    # the cam turned by −φ: every vertex of the built cam, turned clockwise by φ, is a vertex of the mounted cam
    c, s = math.cos(-phi), math.sin(-phi)
    built_cam = np.array(
        [[v.X * c - v.Y * s, v.X * s + v.Y * c, v.Z] for v in built.parts["wave_generator_cam"].vertices()]
    )
    mounted_cam = np.array([[v.X, v.Y, v.Z] for v in parts["wave_generator_cam"].vertices()])
    assert cKDTree(mounted_cam).query(built_cam)[0].max() < 1e-9
    # the assembly file: named children, the mounted FS read back with its volume
    path = write_step(assembly(parts), tmp_path / "assembly.step")
    back = bd.import_step(str(path))
    children = {child.label: child for child in back.children}
    assert set(children) == set(parts)
    assert children["flexspline"].volume == pytest.approx(parts["flexspline"].volume, rel=1e-6)


# --------------------------------------------------------------------------------------------
# wrong input
# --------------------------------------------------------------------------------------------


def test_sections_that_cannot_be_lofted_are_refused(design):
    d, dims = design, design.dimensions
    outline = d.fs.outline
    cases = [
        ([(dims.z_rim, outline)], "at least two sections"),
        ([(dims.z_open, outline), (dims.z_rim, outline)], "at least two sections"),
        ([(dims.z_rim + 1.0, outline), (dims.z_open, outline)], "must span the toothed rim"),
        ([(dims.z_rim, d.cs.outline), (dims.z_open, d.cs.outline)], "external FS outlines"),
    ]
    for sections, message in cases:
        with pytest.raises(SpecError, match=message) as err:
            mounted_flexspline(sections, d.params, d.coning, dims.cup, 0.0)
        assert err.value.key == "sections"


def test_a_cup_whose_bend_reaches_the_rim_is_refused(design):
    cup = dataclasses.replace(design.dimensions.cup, fillet_radius=design.dimensions.z_rim)
    with pytest.raises(SpecError, match="bend reaches") as err:
        wall_junction(cup)
    assert err.value.key == "flexspline.cup.fillet_radius"


def test_the_fs_and_the_wave_generator_agree_on_delta_at_its_centre_plane(design):
    """The FS is deformed with the design's coning law; the WG is built for that law's δ at its centre
    plane, so the race and the bore meet line to line there (the press fit is the coning's)."""
    law: ConingLaw = design.coning
    assert float(law.delta_at(design.dimensions.z_wave_generator)) == pytest.approx(
        design.dimensions.wg_radial_deformation, rel=1e-12
    )
