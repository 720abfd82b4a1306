"""build123d solids, their files and meshes (hdcad.cad). Every part is built once per module."""

from __future__ import annotations

import math

import build123d as bd
import numpy as np
import pytest
from OCP.BRep import BRep_Tool  # noqa: E402
from OCP.BRepAdaptor import BRepAdaptor_Curve  # noqa: E402
from OCP.BRepAlgoAPI import BRepAlgoAPI_Section  # noqa: E402
from OCP.GeomAbs import GeomAbs_BSplineCurve, GeomAbs_Circle  # noqa: E402
from OCP.GeomAPI import GeomAPI_ProjectPointOnCurve  # noqa: E402
from OCP.gp import gp_Dir, gp_Pln, gp_Pnt  # noqa: E402
from OCP.TopAbs import TopAbs_EDGE  # noqa: E402
from OCP.TopExp import TopExp_Explorer  # noqa: E402
from OCP.TopoDS import TopoDS  # noqa: E402

from conftest import PAPER_BUILD_GROUP  # noqa: E402
from hdcad.cad import PRINTABLE_PARTS, mesh_volume, tessellate  # noqa: E402
from hdcad.cad.rings import FIT_CHECK_FACTOR, FIT_TOLERANCE, fit_bspline, toothed_ring  # noqa: E402
from hdcad.errors import KernelError  # noqa: E402
from hdcad.mesh.files import read_3mf  # noqa: E402
from hdcad.theory.outline import PitchOutline, Segment  # noqa: E402

pytestmark = [pytest.mark.cad, pytest.mark.xdist_group(PAPER_BUILD_GROUP)]

SECTION_TOLERANCE = FIT_CHECK_FACTOR * FIT_TOLERANCE + 1e-6
"""A section flank must lie within the fit tolerance (+ 1 nm of kernel noise) of the outline points."""

STANDARD_PRESSURE_ANGLE = math.radians(20.0)
"""The standard basic-rack pressure angle of ISO 53 [rad], for the synthetic involute outline."""


# ---- outlines: the solver's if available, else a synthetic involute pair (same contract) ----
def _synthetic_outline(z, r_tip, r_root, internal, thickness=0.5, alpha=STANDARD_PRESSURE_ANGLE, n=61):
    rp, half_pitch = 0.5 * (r_tip + r_root), math.pi / z
    rb = rp * math.cos(alpha)

    def inv(a):
        return np.tan(a) - a

    def half(r):  # half angle of the tooth (external) or the space (internal)
        return thickness * math.pi / z + inv(alpha) - inv(np.arccos(rb / r))

    def polar(r, g):
        return np.stack([-r * np.sin(g), r * np.cos(g)], axis=-1)

    def arc(role, r, g0, g1):
        g = np.linspace(g0, g1, 5)
        return Segment(role, "arc", polar(np.full(5, r), g), centre=np.zeros(2), radius=float(r))

    r_in, r_out = (r_tip, r_root) if internal else (r_root, r_tip)
    r = np.linspace(r_in, r_out, n)
    inner, outer = ("tip", "root") if internal else ("root", "tip")
    segs = (
        arc(inner, r_in, -half_pitch, -half(r_in)),
        Segment("right_flank", "spline", polar(r, -half(r))),
        arc(outer, r_out, -half(r_out), half(r_out)),
        Segment("left_flank", "spline", polar(r[::-1], half(r[::-1]))),
        arc(inner, r_in, half(r_in), half_pitch),
    )
    return PitchOutline(tooth_count=z, internal=internal, segments=segs)


@pytest.fixture(scope="module")
def drive():
    from hdcad.pipeline import design_drive

    return design_drive(None)


@pytest.fixture(scope="module")
def design(drive):
    return {"fs": drive.fs.outline, "cs": drive.cs.outline, "curve": drive.wg_curve, "dims": drive.dimensions}


@pytest.fixture(scope="module")
def built_drive(drive):
    from hdcad.pipeline import build_solids

    return build_solids(drive)  # check=True: BRepCheck of every part inside


@pytest.fixture(scope="module")
def built(built_drive):
    return built_drive.parts, built_drive.info()


@pytest.fixture(scope="module")
def exported(paper_build_run):
    """The files of ``hdcad build --check`` of the paper design (conftest.py ``paper_build_run``):
    (folder, {name: path}, report.json)."""
    import json

    folder, _ = paper_build_run
    files = {p.name: p for p in folder.iterdir()}
    return folder, files, json.loads(files["report.json"].read_text())


# ---- solids ----
def test_every_part_is_a_valid_solid(built, design):
    parts, report = built
    assert set(parts) == {
        "flexspline",
        "circular_spline",
        "wave_generator_cam",
        "wave_generator_retainer",
        "bearing_outer_race",
        "bearing_inner_race",
        "bearing_balls",
        "bearing_cage",
    }
    for name, shape in parts.items():
        assert shape.is_valid, name
        assert shape.volume > 0.0, name
    assert len(parts["flexspline"].solids()) == 1
    assert len(parts["bearing_balls"].solids()) == design["dims"].bearing.ball_count
    assert report["max_fit_error_mm"] <= FIT_CHECK_FACTOR * FIT_TOLERANCE


def test_flexspline_volume_is_cup_plus_lofted_rim(built, design, drive):
    """The faces joined by shared edges lose or add nothing: FS = revolved cup body + lofted rim; and
    the rim's volume is the integral of the design's own section areas along the face width."""
    from hdcad.cad.flexspline import cup_body, lofted_flexspline

    cup = design["dims"].cup
    rim = lofted_flexspline(None, cup, drive.fs_section_outlines())
    assert parts_volume(built, "flexspline") == pytest.approx(cup_body(cup).volume + rim.volume, rel=1e-9)
    zs = np.linspace(cup.cup_length - cup.face_width, cup.cup_length, 9)
    areas = []
    for z in zs:
        ring = drive.fs_tooth_at(float(z)).outline.ring_polygon(201, 41)
        x, y = ring[:, 0], ring[:, 1]
        shoelace = 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
        areas.append(shoelace - math.pi * (0.5 * cup.inner_diameter) ** 2)
    h = zs[1] - zs[0]
    simpson = h / 3 * (areas[0] + areas[-1] + 4 * sum(areas[1:-1:2]) + 2 * sum(areas[2:-1:2]))
    assert rim.volume == pytest.approx(simpson, rel=2e-5)


def parts_volume(built, name):
    return built[0][name].volume


def _section_edges(shape, z):
    section = BRepAlgoAPI_Section(shape.wrapped, gp_Pln(gp_Pnt(0, 0, z), gp_Dir(0, 0, 1)))
    section.Build()
    assert section.IsDone()
    edges, explorer = [], TopExp_Explorer(section.Shape(), TopAbs_EDGE)
    while explorer.More():
        edges.append(TopoDS.Edge(explorer.Current()))
        explorer.Next()
    return edges


def _check_toothed_section(shape, outline, z, r_limits, lofted=False):
    """Exactly z teeth in the section, and every flank point of sampled teeth on a section flank.

    The teeth checked point by point are every (z // 10)-th and the last one: all of them are
    location copies of the same fitted edges, so a subset shows the placement is right."""
    edges = _section_edges(shape, z)
    splines, tip_like = [], 0
    for e in edges:
        adaptor = BRepAdaptor_Curve(e)
        mid = adaptor.Value(0.5 * (adaptor.FirstParameter() + adaptor.LastParameter()))
        if not r_limits[0] <= math.hypot(mid.X(), mid.Y()) <= r_limits[1]:
            continue  # bore / outer circle / bolt holes
        if adaptor.GetType() == GeomAbs_BSplineCurve:
            splines.append((e, mid))
        elif adaptor.GetType() == GeomAbs_Circle:
            tip_like += 1
    z_count = outline.tooth_count
    flank_roles = [s for s in outline.segments if s.kind == "spline"]
    if lofted:  # every edge of a lofted section is a B-spline: one per segment, the two half lands merged
        assert len(splines) == (len(outline.segments) - 1) * z_count and tip_like == 0
    else:
        assert len(splines) == len(flank_roles) * z_count  # e.g. 2 flanks × 160 teeth
    # every data point of every rotated flank lies on its section edge within the fit tolerance
    mids = np.array([[m.X(), m.Y()] for _, m in splines])
    curves = []
    for e, _ in splines:
        first, last = BRep_Tool.Range_s(e)
        curve = BRep_Tool.Curve_s(e, first, last)
        curves.append((curve, first, last))
    worst = 0.0
    pitch = outline.pitch_angle
    for seg in flank_roles:
        for k in sorted(set(range(0, z_count, max(1, z_count // 10))) | {z_count - 1}):
            c, s = math.cos(k * pitch), math.sin(k * pitch)
            pts = seg.points @ np.array([[c, s], [-s, c]])
            centre = pts.mean(axis=0)
            idx = int(np.argmin(np.hypot(*(mids - centre).T)))
            curve, first, last = curves[idx]
            for x, y in pts:
                proj = GeomAPI_ProjectPointOnCurve(gp_Pnt(x, y, z), curve, first, last)
                dist = (
                    proj.LowerDistance()
                    if proj.NbPoints()
                    else min(curve.Value(first).Distance(gp_Pnt(x, y, z)), curve.Value(last).Distance(gp_Pnt(x, y, z)))
                )
                worst = max(worst, dist)
    assert worst <= SECTION_TOLERANCE, f"section flank deviates {worst * 1e3:.4f} µm"
    return len(splines), tip_like, worst


def _surfaces_with_boxes(shape):
    """(surface, bounding box) of every face of a shape."""
    from OCP.Bnd import Bnd_Box
    from OCP.BRepBndLib import BRepBndLib
    from OCP.TopAbs import TopAbs_FACE

    out, explorer = [], TopExp_Explorer(shape.wrapped, TopAbs_FACE)
    while explorer.More():
        face = TopoDS.Face(explorer.Current())
        box = Bnd_Box()
        BRepBndLib.Add_s(face, box)
        lo, hi = box.CornerMin(), box.CornerMax()
        out.append((BRep_Tool.Surface_s(face), (lo.X(), lo.Y(), lo.Z(), hi.X(), hi.Y(), hi.Z())))
        explorer.Next()
    return out


def test_flexspline_loft_passes_through_every_design_section(built, drive):
    """At each design section of the compensated tooth the lofted tooth faces carry that section's
    flank points within 1 µm, for every tenth tooth and the last (each point projected onto the
    surfaces of the faces whose boxes hold it); the rim has six lofted faces per tooth (a section of
    the whole solid, as for the CS, takes about 50 s per z on this loft)."""
    from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf

    fs = built[0]["flexspline"]
    faces = _surfaces_with_boxes(fs)
    from OCP.GeomAbs import GeomAbs_BSplineSurface
    from OCP.GeomAdaptor import GeomAdaptor_Surface

    lofted = sum(GeomAdaptor_Surface(surface).GetType() == GeomAbs_BSplineSurface for surface, _ in faces)
    assert lofted == 6 * 160 + 1  # six per tooth and the rim's bore
    boxes = np.array([box for _, box in faces])  # xmin, ymin, zmin, xmax, ymax, zmax
    for z, outline in drive.fs_section_outlines():
        worst = 0.0
        pitch = outline.pitch_angle
        for seg in (s for s in outline.segments if s.kind == "spline"):
            for k in sorted(set(range(0, 160, 16)) | {159}):
                c, s_ = math.cos(k * pitch), math.sin(k * pitch)
                for x, y in seg.points @ np.array([[c, s_], [-s_, c]]):
                    near = np.nonzero(
                        (boxes[:, 0] - 1e-4 <= x)
                        & (x <= boxes[:, 3] + 1e-4)
                        & (boxes[:, 1] - 1e-4 <= y)
                        & (y <= boxes[:, 4] + 1e-4)
                        & (boxes[:, 2] - 1e-4 <= z)
                        & (z <= boxes[:, 5] + 1e-4)
                    )[0]
                    best = math.inf
                    for i in near:
                        proj = GeomAPI_ProjectPointOnSurf(gp_Pnt(x, y, z), faces[i][0])
                        if proj.NbPoints():
                            best = min(best, proj.LowerDistance())
                    worst = max(worst, best)
        assert worst < 1e-3, f"section z = {z:.3f} mm deviates {worst * 1e3:.3f} µm"


def test_circular_spline_section_has_zr_teeth_on_the_outline(built, design):
    cup = design["dims"].cup
    cs = design["cs"]
    r = np.hypot(*cs.polyline().T)
    n_splines, _, _ = _check_toothed_section(
        built[0]["circular_spline"], cs, cup.cup_length - 0.5 * cup.face_width, (r.min() - 1e-6, r.max() + 1e-6)
    )
    assert n_splines == 2 * 162


def test_cs_teeth_by_polar_sampling(built, design):
    """Count teeth independently of edge types: radius of the section's inner boundary vs angle."""
    cup, cs = design["dims"].cup, design["cs"]
    V, F = tessellate(built[0]["circular_spline"], 0.002, 0.1)
    import trimesh

    mesh = trimesh.Trimesh(V, F, process=False)
    path = mesh.section(plane_origin=(0, 0, cup.cup_length - 0.5 * cup.face_width), plane_normal=(0, 0, 1))
    pts = np.asarray(path.vertices)[:, :2]
    r = np.hypot(*pts.T)
    r_tip, r_root = np.hypot(*cs.polyline().T).min(), np.hypot(*cs.polyline().T).max()
    pts = pts[r < r_root + 0.01]
    ang = np.arctan2(pts[:, 1], pts[:, 0])
    order = np.argsort(ang)
    deep = (np.hypot(*pts[order].T) > 0.5 * (r_tip + r_root)).astype(int)
    transitions = np.count_nonzero(np.diff(np.concatenate([deep, deep[:1]])) == 1)
    assert transitions == 162


# ---- files ----
@pytest.fixture(scope="module")
def as_files(built, drive):
    """The parts as their files hold them: as made, the bearing as bought (round)."""
    from hdcad.cad.mounted import bearing_as_bought

    parts, _ = built
    dims = drive.dimensions
    bought = bearing_as_bought(dims.bearing, dims.z_wave_generator)
    return {name: bought.get(name, shape) for name, shape in parts.items()}


def _precise_volume(shape) -> float:
    """The B-rep volume integrated to a relative error of 1e-9 (BRepGProp's default integration
    is off by 1.4e-4 on the cage's cylinder-cylinder pockets, read back or not)."""
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    props = GProp_GProps()
    BRepGProp.VolumeProperties_s(shape.wrapped, props, 1e-9)
    return props.Mass()


def test_step_files_read_back_valid_with_the_same_volume(as_files, exported):
    _, files, _ = exported
    for name, shape in as_files.items():
        back = bd.import_step(files[f"{name}.step"])
        assert back.is_valid, name
        expected = _precise_volume(shape) if name == "bearing_cage" else shape.volume
        got = _precise_volume(back) if name == "bearing_cage" else back.volume
        assert got == pytest.approx(expected, rel=1e-6), name


def test_assembly_step_has_named_coloured_parts(built, exported):
    parts, _ = built
    _, files, _ = exported
    back = bd.import_step(files["assembly.step"])
    labels = {child.label: child for child in back.children}
    assert set(labels) == set(parts)
    for name, child in labels.items():
        assert child.color is not None
        back_rgb = tuple(round(c, 2) for c in tuple(child.color)[:3])
        assert back_rgb == tuple(round(c, 2) for c in tuple(parts[name].color)[:3])
        # mounted: the WG's parts turned, the FS deformed (its rim stretched a little longer under the
        # paper's arc length: +2.4 mm³ of 12622, see test_mounted.py::test_the_deformation_keeps_the_volume)
        assert child.volume == pytest.approx(parts[name].volume, rel=5e-4 if name == "flexspline" else 1e-6), name


def test_stl_files_are_watertight_with_the_solid_volume(as_files, exported):
    import trimesh

    _, files, report = exported
    for name, shape in as_files.items():
        mesh = trimesh.load(files[f"{name}.stl"], file_type="stl")
        assert mesh.is_watertight, name
        assert mesh.is_winding_consistent, name
        # the balls are bought parts, meshed for display at 0.001 of their diameter (0.2 % volume)
        assert mesh.volume == pytest.approx(shape.volume, rel=3e-3 if name == "bearing_balls" else 1e-3), name
        assert report["meshes"][name]["triangles"] == len(mesh.faces)


def test_tessellation_is_closed_before_any_repair(built):
    import trimesh

    V, F = tessellate(built[0]["flexspline"], 0.005, 0.2)
    mesh = trimesh.Trimesh(V, F, process=False)  # no merging by trimesh
    assert mesh.is_watertight and mesh.is_winding_consistent
    assert mesh_volume(V, F) == pytest.approx(built[0]["flexspline"].volume, rel=1e-3)


def test_3mf_reads_back(built, exported):
    parts, _ = built
    _, files, _ = exported
    meshes = read_3mf(files["printable.3mf"])
    assert set(meshes) == set(PRINTABLE_PARTS)
    for name, mesh in meshes.items():
        assert mesh.is_watertight, name
        assert mesh.volume == pytest.approx(parts[name].volume, rel=1e-3), name


def test_failed_export_leaves_no_partial_files(drive, built_drive, tmp_path, monkeypatch):
    """A writer that fails after the first file of a build was written: nothing of that build is
    left, an earlier build's folder stays as it was (the profiles are the cheapest files to fail in)."""
    import hdcad.drawing.profiles as profiles
    import hdcad.pipeline as pipeline

    monkeypatch.setattr(pipeline, "build_solids", lambda design, **kw: built_drive)
    real = profiles.write_profile_dxf
    calls = []

    def second_fails(path, *args, **kwargs):
        calls.append(path)
        if len(calls) % 2 == 0:
            raise KernelError("writing the DXF", "test", "injected")
        return real(path, *args, **kwargs)

    monkeypatch.setattr(profiles, "write_profile_dxf", second_fails)
    target = tmp_path / drive.name
    with pytest.raises(KernelError):
        pipeline.build(drive, tmp_path, formats=("dxf",), background=False)  # the patch is in this process
    assert calls and calls[0].exists() is False  # the first profile was written, then removed with its stage
    assert not target.exists()
    assert list(tmp_path.iterdir()) == []  # no staging folder left behind
    target.mkdir()
    (target / "keep.txt").write_text("old")
    with pytest.raises(KernelError):
        pipeline.build(drive, tmp_path, formats=("dxf",), background=False)
    assert sorted(p.name for p in target.iterdir()) == ["keep.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == [drive.name]


def _step_body(path):
    """A STEP file's DATA section as (text between numbers, numbers): −0. and 0. are one number."""
    import re

    data = path.read_text().split("DATA;", 1)[1]
    number = re.compile(r"-?\d+\.\d*(?:E[-+]?\d+)?")
    return number.sub("#", data), [float(x) for x in number.findall(data)]


def _dxf_body(path):
    """A DXF's BLOCKS and ENTITIES sections as (group code, value) pairs with the handles masked
    (ezdxf numbers its objects in an order that depends on what the process wrote before)."""
    lines = path.read_text().splitlines()
    pairs = [(int(code), value) for code, value in zip(lines[0::2], lines[1::2])]
    out, section = [], None
    for i, (code, value) in enumerate(pairs):
        if code == 2 and i > 0 and pairs[i - 1] == (0, "SECTION"):
            section = value
        if section in ("BLOCKS", "ENTITIES"):
            handle = code in (5, 105, 1005) or 320 <= code <= 369
            out.append((code, "#" if handle else value))
    assert out, path
    return out


def test_background_files_equal_the_files_written_in_this_process(drive, built_drive, exported, tmp_path):
    """The paper build wrote its profiles and STEP files in the background process (the default,
    from solids sent across by hdcad.cad.transport): the same files as written here, in this process,
    from this module's own build of the same design."""
    from hdcad.cad.export import write_step_files
    from hdcad.design.names import MACHINED_PARTS
    from hdcad.outputs import write_profiles

    _, files, report = exported
    assert {"profiles", "drawings", "step", "background_wait"} <= set(report["seconds"])
    here = write_profiles(drive, tmp_path, {"dxf", "svg"})
    for name, path in here.items():
        if name.endswith(".svg"):
            assert path.read_bytes() == files[name].read_bytes(), name
        else:
            assert _dxf_body(path) == _dxf_body(files[name]), name
    steps = write_step_files({n: built_drive.parts[n] for n in MACHINED_PARTS}, tmp_path)
    for name in MACHINED_PARTS:
        assert _step_body(steps[f"{name}.step"]) == _step_body(files[f"{name}.step"]), name


# ---- kernel errors ----
def test_kinked_points_fail_the_fit_check():
    t = np.linspace(0.0, 1.0, 201)
    pts = np.stack([t, 0.02 * (-1.0) ** np.arange(t.size)], axis=-1)  # 20 µm zig-zag
    with pytest.raises(KernelError, match="noisy or kinked"):
        fit_bspline(pts, 1e-4, "zig-zag")


def test_outline_with_a_gap_is_a_kernel_error():
    good = _synthetic_outline(40, 10.4, 9.5, internal=False, thickness=0.55)
    flank = good.segments[1]
    points = flank.points.copy()
    points[-1] = points[-1] * 1.001  # the flank no longer ends where the tip arc starts
    segments = list(good.segments)
    segments[1] = Segment(flank.role, "spline", points)
    bad = PitchOutline(tooth_count=40, internal=False, segments=tuple(segments))
    with pytest.raises(KernelError, match="chaining tooth 0"):
        toothed_ring(bad, 2.0, 9.0)
