"""DXF and SVG tooth-profile drawings of the paper design (Jun & Oh, Table 1: Zf 160, Zr 162, m 0.4).

Evidence, not echoes: the DXF is read back by ezdxf's recover reader, its splines evaluated from
their knots and control points by scipy (and ezdxf.math as a second evaluator), and compared with
the solver's own conjugate points and the closed-form CS involute; FreeCAD's importer reads it
independently (tests/freecad/read_dxf.py); the SVG is parsed with xml.etree and its Bézier pieces
checked against the DXF B-splines.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
import xml.etree.ElementTree as ET
from itertools import pairwise
from pathlib import Path

import numpy as np
import pytest
from ezdxf import recover
from ezdxf.math import BSpline as EzBSpline
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline
from scipy.spatial import cKDTree

from hdcad.drawing import (
    fit_flank_spline,
    tooth_data_for,
    write_profile_dxf,
    write_profile_svg,
)
from hdcad.drawing.profiles import pitch_curves
from hdcad.errors import SpecError
from hdcad.spec import load_spec
from hdcad.theory.conjugate import solve_flanks
from hdcad.theory.involute import LEFT, RIGHT
from hdcad.theory.outline import PitchOutline, Segment
from hdcad.theory.tooth import cs_tooth, fs_tooth

SVG = "{http://www.w3.org/2000/svg}"
ROOT = Path(__file__).resolve().parents[1]
MICRON = 1e-3  # mm
EXPECTED = {  # the paper design: entity counts of the ring by layer
    "fs": {"FLANK": 320, "TIP": 160, "ROOT": 160, "FILLET": 320},
    "cs": {"FLANK": 324, "TIP": 162, "ROOT": 162, "FILLET": 324},
}
SAMPLED_TEETH = 16  # every 16th tooth / space is compared point by point


# --------------------------------------------------------------------------------------------
# fixtures: the paper design, its drawings, FreeCAD's reading of them (once per module)
# --------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def paper():
    spec, _ = load_spec(None)
    params = spec.profile_parameters()
    flanks = solve_flanks(params)
    cs = cs_tooth(params)
    f = spec.flexspline
    fs = fs_tooth(params, tip_height=f.tip_height, tip_margin=f.tip_margin, fillet_radius=f.root_fillet_radius)
    return {
        "spec": spec,
        "params": params,
        "flanks": flanks,
        "fs": fs,
        "cs": cs,
        "outline": {"fs": fs.outline, "cs": cs.outline},
    }


@pytest.fixture(scope="module")
def drawings(paper, tmp_path_factory):
    folder = tmp_path_factory.mktemp("drawings")
    out = {"reports": {}}
    for part, outline in paper["outline"].items():
        data = tooth_data_for(paper["params"], outline)
        rep_dxf: dict = {}
        rep_svg: dict = {}
        out[f"{part}.dxf"] = write_profile_dxf(
            folder / f"{part}.dxf", outline, name="paper-1-80", tooth_data=data, report=rep_dxf
        )
        out[f"{part}.svg"] = write_profile_svg(
            folder / f"{part}.svg", outline, name="paper-1-80", tooth_data=data, report=rep_svg
        )
        out["reports"][part] = (rep_dxf, rep_svg)
    return out


@pytest.fixture(scope="module")
def docs(drawings):
    """Both DXF files read back once by ezdxf's recover reader: {part: (doc, auditor)}."""
    return {part: recover.readfile(str(drawings[f"{part}.dxf"])) for part in ("fs", "cs")}


def fs_check_points(paper) -> np.ndarray:
    """The solver's conjugate FS points (both flanks) that lie on the real tooth, FS frame [mm].

    The undeformed FS frame is x = u, y = d_of/2 + v. Points above the tip circle (the flank is cut
    there) or below the root-fillet tangent point are not on the part.
    """
    half = 0.5 * paper["params"].fs_pitch_diameter
    r_tip = 0.5 * paper["fs"].outline.facts["fs_tip_diameter"]
    flank_seg = paper["fs"].outline.segments_with_role("left_flank")[0]
    r_low = float(np.hypot(*flank_seg.points.T).min())
    pts = np.vstack([np.column_stack([f.u, half + f.v]) for f in paper["flanks"]])
    r = np.hypot(*pts.T)
    return pts[(r <= r_tip) & (r >= r_low)]


def cs_check_points(paper) -> np.ndarray:
    """Exact involute points of both CS flanks from the tip circle to the fillet, CS frame [mm]."""
    cs = paper["cs"]
    space = cs.space
    roll = np.linspace(space.roll_of_radius(space.tip_radius), space.roll_of_radius(cs.fillet_start_radius), 80)
    return np.vstack([np.column_stack(space.point(roll, side)) for side in (LEFT, RIGHT)])


def rotate(points: np.ndarray, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return points @ np.array([[c, -s], [s, c]]).T


def sampled_points(paper, part: str) -> np.ndarray:
    base = fs_check_points(paper) if part == "fs" else cs_check_points(paper)
    z = paper["outline"][part].tooth_count
    return np.vstack([rotate(base, 2 * math.pi * k / z) for k in range(0, z, SAMPLED_TEETH)])


@pytest.fixture(scope="module")
def freecad(paper, drawings, tmp_path_factory):
    """FreeCAD's own reading of both DXF files (one freecadcmd run)."""
    exe = shutil.which("freecadcmd")
    if exe is None:
        pytest.fail("freecadcmd (FreeCAD 0.20) is needed to read the DXF independently; install freecad")
    folder = tmp_path_factory.mktemp("freecad")
    paths = [str(drawings["fs.dxf"]), str(drawings["cs.dxf"])]
    points = {str(drawings[f"{p}.dxf"]): sampled_points(paper, p).tolist() for p in ("fs", "cs")}
    (folder / "points.json").write_text(json.dumps(points))
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHONPATH", "PYTHONHOME")}
    env.update(
        HDCAD_DXF=os.pathsep.join(paths),
        HDCAD_DXF_JSON=str(folder / "read.json"),
        HDCAD_DXF_POINTS=str(folder / "points.json"),
        FREECAD_USER_HOME=str(folder / "home"),
    )
    (folder / "home").mkdir()
    run = subprocess.run(
        [exe, str(ROOT / "tests" / "freecad" / "read_dxf.py")],
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert run.returncode == 0, run.stderr[-2000:]
    assert (folder / "read.json").exists(), run.stdout[-2000:] + run.stderr[-2000:]
    result = json.loads((folder / "read.json").read_text())
    return {"fs": result[paths[0]], "cs": result[paths[1]]}


# --------------------------------------------------------------------------------------------
# reading the DXF back (ezdxf recover + our own evaluation)
# --------------------------------------------------------------------------------------------


def read_dxf(path):
    """(doc, auditor) of ezdxf's recover reader, which reports what it had to repair."""
    return recover.readfile(str(path))


def contour_pieces(doc, layers=("FLANK", "TIP", "ROOT", "FILLET")):
    """Every contour entity of model space as (kind, layer, start, end, data)."""
    pieces = []
    for e in doc.modelspace():
        if e.dxf.layer not in layers:
            continue
        kind = e.dxftype()
        if kind == "SPLINE":
            cps = np.array([(p[0], p[1]) for p in e.control_points])
            knots = np.array(list(e.knots))
            spline = BSpline(knots, cps, int(e.dxf.degree))
            a, b = knots[int(e.dxf.degree)], knots[-int(e.dxf.degree) - 1]
            pieces.append((kind, e.dxf.layer, spline(a), spline(b), e))
        elif kind == "ARC":
            c, r = np.array(e.dxf.center)[:2], e.dxf.radius
            a0, a1 = math.radians(e.dxf.start_angle), math.radians(e.dxf.end_angle)
            pieces.append(
                (
                    kind,
                    e.dxf.layer,
                    c + r * np.array([math.cos(a0), math.sin(a0)]),
                    c + r * np.array([math.cos(a1), math.sin(a1)]),
                    e,
                )
            )
        else:
            pieces.append((kind, e.dxf.layer, np.array(e.dxf.start)[:2], np.array(e.dxf.end)[:2], e))
    return pieces


def chain(pieces, tol=1e-9):
    """Walk the pieces end to start; ARCs may be walked backwards (DXF arcs always run CCW).

    Returns (visited count, closed?, largest joint gap). The walk starts at the first SPLINE, whose
    direction is the contour's.
    """
    first = next(i for i, p in enumerate(pieces) if p[0] == "SPLINE")
    pieces = pieces[first:] + pieces[:first]
    starts = np.array([p[2] for p in pieces])
    ends = np.array([p[3] for p in pieces])
    tree_s, tree_e = cKDTree(starts), cKDTree(ends)
    used = np.zeros(len(pieces), bool)
    used[0] = True
    current, gap, count = ends[0], 0.0, 1
    while True:
        options = []
        for tree, reverse in ((tree_s, False), (tree_e, True)):
            for j in tree.query_ball_point(current, tol):
                if j == 0 and not reverse and count == len(pieces):
                    return count, True, max(gap, float(np.hypot(*(starts[0] - current))))
                if not used[j] and (not reverse or pieces[j][0] == "ARC"):
                    options.append((j, reverse))
        if not options:
            return count, False, gap
        j, reverse = options[0]
        gap = max(gap, float(np.hypot(*((ends[j] if reverse else starts[j]) - current))))
        used[j] = True
        count += 1
        current = starts[j] if reverse else ends[j]


def curve_distance(points: np.ndarray, curve: np.ndarray) -> np.ndarray:
    """Distance [mm] of each point to the polyline ``curve`` (dense samples of a curve)."""
    a, d = curve[:-1], np.diff(curve, axis=0)
    dd = np.einsum("ij,ij->i", d, d)
    out = np.empty(len(points))
    for i, p in enumerate(points):
        w = np.clip(np.einsum("ij,ij->i", p - a, d) / dd, 0.0, 1.0)
        out[i] = np.min(np.hypot(*(a + w[:, None] * d - p).T))
    return out


def flank_distances(doc, points: np.ndarray, samples: int = 3001) -> np.ndarray:
    """Distance of each point to the nearest FLANK spline of the DXF, evaluated by scipy."""
    splines = [p[4] for p in contour_pieces(doc, ("FLANK",)) if p[0] == "SPLINE"]
    boxes, curves = [], []
    for e in splines:
        cps = np.array([(p[0], p[1]) for p in e.control_points])
        boxes.append((cps.min(axis=0) - 0.05, cps.max(axis=0) + 0.05))
        knots, k = np.array(list(e.knots)), int(e.dxf.degree)
        curves.append((BSpline(knots, cps, k), knots[k], knots[-k - 1]))
    best = np.full(len(points), np.inf)
    for (lo, hi), (spline, a, b) in zip(boxes, curves):
        inside = np.all((points >= lo) & (points <= hi), axis=1)
        if inside.any():
            dense = spline(np.linspace(a, b, samples))
            best[inside] = np.minimum(best[inside], curve_distance(points[inside], dense))
    return best


# --------------------------------------------------------------------------------------------
# DXF
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("part", ["fs", "cs"])
def test_dxf_is_valid_r2010_in_millimetres(docs, part):
    doc, auditor = docs[part]
    assert not auditor.has_errors, [str(e.message) for e in auditor.errors]
    assert not doc.audit().has_errors
    assert doc.dxfversion >= "AC1024"  # R2010
    assert doc.header["$INSUNITS"] == 4  # millimetres
    assert doc.header["$MEASUREMENT"] == 1
    for layer in ("FLANK", "TIP", "ROOT", "FILLET", "CENTERLINE", "TEXT", "DETAIL"):
        assert layer in doc.layers, layer


@pytest.mark.parametrize("part", ["fs", "cs"])
def test_dxf_ring_entity_counts_by_layer(docs, part):
    doc, _ = docs[part]
    counts: dict = {}
    for kind, layer, *_ in contour_pieces(doc):
        counts.setdefault(layer, {}).setdefault(kind, 0)
        counts[layer][kind] += 1
    expected = EXPECTED[part]
    assert counts == {
        "FLANK": {"SPLINE": expected["FLANK"]},
        "TIP": {"ARC": expected["TIP"]},
        "ROOT": {"ARC": expected["ROOT"]},
        "FILLET": {"ARC": expected["FILLET"]},
    }


@pytest.mark.parametrize("part", ["fs", "cs"])
def test_dxf_flanks_are_clamped_cubic_nonrational_splines(docs, part):
    doc, _ = docs[part]
    for e in doc.modelspace().query("SPLINE[layer=='FLANK']"):
        knots = list(e.knots)
        n = len(e.control_points)
        assert e.dxf.degree == 3
        assert len(knots) == n + 4
        assert knots[:4] == [knots[0]] * 4 and knots[-4:] == [knots[-1]] * 4
        assert np.all(np.diff(knots) >= 0)
        assert len(e.weights) == 0 and not e.closed
        assert len(e.fit_points) == 0  # the control points define the curve, not a reader's fit


@pytest.mark.parametrize("part", ["fs", "cs"])
def test_dxf_ring_is_one_closed_contour(docs, part):
    doc, _ = docs[part]
    pieces = contour_pieces(doc)
    visited, closed, gap = chain(pieces)
    assert closed and visited == len(pieces) == sum(EXPECTED[part].values())
    assert gap <= 1e-9
    # the checker can fail: without one flank the chain is open
    missing = [p for p in pieces if p is not next(q for q in pieces if q[0] == "SPLINE")]
    assert not chain(missing)[1]


def flank_end_pairs(outline: PitchOutline) -> np.ndarray:
    """(start x, start y, end x, end y) of every flank of the ring, from the outline itself."""
    out = []
    for k in range(outline.tooth_count):
        a = 2 * math.pi * k / outline.tooth_count
        for seg in outline.segments:
            if seg.kind == "spline":
                out.append(np.concatenate([rotate(seg.start[None], a)[0], rotate(seg.end[None], a)[0]]))
    return np.array(out)


@pytest.mark.parametrize("part", ["fs", "cs"])
def test_dxf_splines_run_with_the_counter_clockwise_outline(docs, paper, part):
    """Each DXF flank starts where the outline's flank starts (not at its end), and the outline
    runs counter-clockwise (positive area), so the contour does too."""
    outline = paper["outline"][part]
    poly = outline.ring_polygon()
    assert np.sum(poly[:, 0] * np.roll(poly[:, 1], -1) - np.roll(poly[:, 0], -1) * poly[:, 1]) > 0
    doc, _ = docs[part]
    got = np.array([np.concatenate([p[2], p[3]]) for p in contour_pieces(doc, ("FLANK",))])
    dist, index = cKDTree(flank_end_pairs(outline)).query(got)
    assert dist.max() < 1e-9 and len(set(index.tolist())) == len(got)


@pytest.mark.parametrize("part", ["fs", "cs"])
def test_exact_flank_points_lie_within_a_micron_of_the_dxf_splines(docs, paper, part):
    """FS: the solver's conjugate points; CS: the closed-form involute; every 16th tooth, both flanks."""
    doc, _ = docs[part]
    points = sampled_points(paper, part)
    z = paper["outline"][part].tooth_count
    per_tooth = len(points) // len(range(0, z, SAMPLED_TEETH))
    assert per_tooth >= 160  # both flanks, most of the solver's 101 + 101
    d = flank_distances(doc, points)
    assert np.all(np.isfinite(d))
    assert d.max() < MICRON, d.max()
    # the measure sees an error: points moved 5 µm along x are reported off the curve
    few = points[:: max(1, len(points) // 40)]
    turned = few + 0.005 * np.column_stack([-few[:, 1], few[:, 0]]) / np.hypot(*few.T)[:, None]
    assert flank_distances(doc, turned).min() > 0.003  # 5 µm about O, the flanks at 20-30° to radial


def test_two_independent_spline_evaluators_agree(docs):
    doc, _ = docs["fs"]
    for e in list(doc.modelspace().query("SPLINE[layer=='FLANK']"))[:6]:
        knots = np.array(list(e.knots))
        cps = np.array([(p[0], p[1]) for p in e.control_points])
        u = np.linspace(knots[0], knots[-1], 97)
        ours = BSpline(knots, cps, 3)(u)
        theirs = np.array([(p.x, p.y) for p in EzBSpline(e.control_points, order=4, knots=knots).points(u)])
        assert np.max(np.hypot(*(ours - theirs).T)) < 1e-12


def test_dxf_has_the_detail_block_and_the_tooth_data(docs, paper):
    doc, _ = docs["fs"]
    block = doc.blocks.get("FS_TOOTH_DETAIL")
    kinds = [(e.dxftype(), e.dxf.layer) for e in block]
    assert kinds.count(("SPLINE", "FLANK")) == 2 and kinds.count(("ARC", "TIP")) == 1
    assert kinds.count(("ARC", "ROOT")) == 2 and kinds.count(("ARC", "FILLET")) == 2
    assert ("LINE", "CENTERLINE") in kinds and kinds.count(("ARC", "CENTERLINE")) == 3  # pitch, tip, root
    inserts = doc.modelspace().query("INSERT")
    assert [(i.dxf.name, i.dxf.layer, i.dxf.xscale) for i in inserts] == [("FS_TOOTH_DETAIL", "DETAIL", 1.0)]
    # the detail sits beside the ring, not on it
    ring_r = 0.5 * paper["fs"].outline.facts["fs_tip_diameter"]
    assert inserts[0].dxf.insert[0] > ring_r
    text = " | ".join(e.dxf.text for e in doc.modelspace().query("TEXT"))
    for expected in (
        "Tooth count z = 160",
        "Module m = 0.4 mm",
        "Pressure angle alpha = 20 deg",
        "Profile shift x = -",
        "Tip diameter da = 63.5246 mm",
        "Root diameter df = 62.0849 mm",
        "Radial deformation delta = ",
        "Deviation coefficient lambda = 1.015",
    ):
        assert expected in text, expected
    cs_doc, _ = docs["cs"]
    cs_text = " | ".join(e.dxf.text for e in cs_doc.modelspace().query("TEXT"))
    assert "Tooth count z = 162" in cs_text and "Profile shift x = 1" in cs_text
    assert "Tip diameter da = 64 mm" in cs_text and "lambda" not in cs_text


# --------------------------------------------------------------------------------------------
# FreeCAD reads it
# --------------------------------------------------------------------------------------------


def test_freecad_finds_160_fs_teeth_on_one_closed_contour(freecad, paper):
    fs = freecad["fs"]
    assert fs["teeth_from_tip_edges"] == 160
    assert fs["edges"]["FLANK"] == 320 and fs["curve_types"]["FLANK"] == {"BSplineCurve": 320}
    assert fs["wires"] == 1 and fs["closed_wires"] == 1 and fs["wire_edges"] == [960]


def test_freecad_finds_162_cs_tooth_spaces_on_one_closed_contour(freecad):
    cs = freecad["cs"]
    assert cs["spaces_from_root_edges"] == 162 and cs["teeth_from_tip_edges"] == 162
    assert cs["edges"]["FLANK"] == 324 and cs["curve_types"]["FLANK"] == {"BSplineCurve": 324}
    assert cs["wires"] == 1 and cs["closed_wires"] == 1 and cs["wire_edges"] == [972]


@pytest.mark.parametrize("part", ["fs", "cs"])
def test_freecad_area_and_flank_distances_agree_with_the_theory(freecad, paper, part):
    """OpenCASCADE (through FreeCAD) measures the same ring the theory describes."""
    got = freecad[part]
    poly = paper["outline"][part].ring_polygon(spline_points=400, arc_points=80)
    area = 0.5 * abs(np.sum(poly[:, 0] * np.roll(poly[:, 1], -1) - np.roll(poly[:, 0], -1) * poly[:, 1]))
    assert got["areas"] == [pytest.approx(area, rel=2e-7)]
    assert got["flank_points"] == len(sampled_points(paper, part))
    assert got["flank_distance_max"] < MICRON


# --------------------------------------------------------------------------------------------
# SVG
# --------------------------------------------------------------------------------------------


def path_ends(d: str) -> tuple[np.ndarray, np.ndarray]:
    tokens = d.replace(",", " ").split()
    nums = [float(t) for t in tokens if t not in ("M", "C", "A", "L")]
    assert tokens[0] == "M"
    return np.array(nums[:2]), np.array(nums[-2:])


def bezier_pieces(d: str) -> np.ndarray:
    tokens = d.split()
    assert tokens[0] == "M" and tokens[3] == "C"
    start = np.array([float(tokens[1]), float(tokens[2])])
    pieces, i, current = [], 3, start
    while i < len(tokens):
        assert tokens[i] == "C"
        ctrl = np.array([float(x) for x in tokens[i + 1 : i + 7]]).reshape(3, 2)
        pieces.append(np.vstack([current, ctrl]))
        current = ctrl[-1]
        i += 7
    return np.array(pieces)


@pytest.mark.parametrize("part", ["fs", "cs"])
def test_svg_has_layers_a_millimetre_viewbox_and_the_outline_flank_ends(drawings, paper, part):
    root = ET.parse(drawings[f"{part}.svg"]).getroot()
    assert root.tag == f"{SVG}svg"
    vb = [float(x) for x in root.get("viewBox").split()]
    assert len(vb) == 4 and vb[2] > 0 and vb[3] > 0
    width, height = root.get("width"), root.get("height")
    assert width.endswith("mm") and height.endswith("mm")  # one user unit is one millimetre:
    assert float(width[:-2]) == pytest.approx(vb[2]) and float(height[:-2]) == pytest.approx(vb[3])
    groups = {g.get("id"): g for g in root.iter(f"{SVG}g") if g.get("id")}
    for layer in ("FLANK", "TIP", "ROOT", "FILLET", "CENTERLINE", "TEXT"):
        assert layer in groups and layer in groups[layer].get("class").split()
    flank_paths = groups["FLANK"].findall(f"{SVG}path")  # the ring; the detail is a nested group
    outline = paper["outline"][part]
    assert len(flank_paths) == EXPECTED[part]["FLANK"]
    assert len(groups["TIP"].findall(f"{SVG}path")) == EXPECTED[part]["TIP"]
    expected = flank_end_pairs(outline)
    got = np.array([np.concatenate(path_ends(p.get("d"))) for p in flank_paths])
    dist, index = cKDTree(expected).query(got)
    assert dist.max() < 1e-6 and len(set(index.tolist())) == len(expected)


def test_svg_beziers_are_the_dxf_splines(drawings, docs):
    """Each cubic Bézier piece equals the DXF B-spline on its knot interval (exact conversion)."""
    root = ET.parse(drawings["fs.svg"]).getroot()
    flank_group = next(g for g in root.iter(f"{SVG}g") if g.get("id") == "FLANK")
    paths = flank_group.findall(f"{SVG}path")[:4]
    doc, _ = docs["fs"]
    splines = list(doc.modelspace().query("SPLINE[layer=='FLANK']"))
    t = np.linspace(0.0, 1.0, 7)
    basis = np.stack([(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t**2 * (1 - t), t**3], axis=1)
    for path in paths:
        pieces = bezier_pieces(path.get("d"))
        start = pieces[0, 0]
        e = min(splines, key=lambda s: np.hypot(*(np.array(s.control_points[0])[:2] - start)))
        knots = np.unique(np.array(list(e.knots)))
        assert len(pieces) == len(knots) - 1
        spline = BSpline(np.array(list(e.knots)), np.array([(p[0], p[1]) for p in e.control_points]), 3)
        for piece, (u0, u1) in zip(pieces, pairwise(knots)):
            assert np.max(np.hypot(*(basis @ piece - spline(u0 + t * (u1 - u0))).T)) < 1e-6


def test_writing_both_files_is_quick(drawings):
    seconds = [r["seconds"] for pair in drawings["reports"].values() for r in pair]
    assert len(seconds) == 4 and sum(seconds) < 20.0  # 1.2-1.8 s for all four on a loaded 2-core machine


# --------------------------------------------------------------------------------------------
# sections, blank, bad input
# --------------------------------------------------------------------------------------------


def test_sections_get_their_own_blocks_and_layers(paper, tmp_path):
    fs = paper["outline"]["fs"]
    data = tooth_data_for(paper["params"], fs)
    path = write_profile_dxf(tmp_path / "s.dxf", fs, name="sections", tooth_data=data, sections=[(0.0, fs), (7.5, fs)])
    doc, auditor = read_dxf(path)
    assert not auditor.has_errors
    for name in ("SECTION_Z0.000", "SECTION_Z7.500"):
        block = doc.blocks.get(name)
        assert sum(1 for e in block if e.dxftype() == "SPLINE") == 320
        (insert,) = doc.modelspace().query(f"INSERT[name=='{name}']")
        assert insert.dxf.layer == name and name in doc.layers
    labels = [e.dxf.text for e in doc.modelspace().query("TEXT") if e.dxf.layer.startswith("SECTION")]
    assert labels == ["SECTION z = 0.000 mm", "SECTION z = 7.500 mm"]
    svg = write_profile_svg(tmp_path / "s.svg", fs, name="sections", tooth_data=data, sections=[(7.5, fs)])
    ids = {g.get("id") for g in ET.parse(svg).getroot().iter(f"{SVG}g")}
    assert "SECTION_Z7.500" in ids


def test_blank_circle_and_its_limits(paper, tmp_path):
    cs = paper["outline"]["cs"]
    data = tooth_data_for(paper["params"], cs)
    doc, _ = read_dxf(write_profile_dxf(tmp_path / "b.dxf", cs, name="b", tooth_data=data, blank_diameter=80.0))
    (circle,) = doc.modelspace().query("CIRCLE[layer=='BLANK']")
    assert circle.dxf.radius == 40.0
    with pytest.raises(SpecError, match="larger than its root circle") as err:
        write_profile_dxf(tmp_path / "c.dxf", cs, name="b", tooth_data=data, blank_diameter=60.0)
    assert err.value.key == "blank_diameter"
    fs = paper["outline"]["fs"]
    with pytest.raises(SpecError, match="bore must be smaller"):
        write_profile_svg(
            tmp_path / "c.svg", fs, name="b", tooth_data=tooth_data_for(paper["params"], fs), blank_diameter=63.0
        )


def test_wrong_tooth_data_is_refused_with_the_key(paper, tmp_path):
    fs, cs = paper["outline"]["fs"], paper["outline"]["cs"]
    cs_data = tooth_data_for(paper["params"], cs)
    with pytest.raises(SpecError) as err:
        write_profile_dxf(tmp_path / "x.dxf", fs, name="x", tooth_data=cs_data)
    assert str(err.value) == (
        "tooth_data.tooth_count = 162 — the outline has 160 teeth; pass the tooth data of this part"
    )
    data = tooth_data_for(paper["params"], fs)
    without = {k: v for k, v in data.items() if k != "deviation_coefficient"}
    with pytest.raises(SpecError) as err:
        write_profile_dxf(tmp_path / "x.dxf", fs, name="x", tooth_data=without)
    assert err.value.key == "tooth_data.deviation_coefficient"
    with pytest.raises(SpecError, match="tip circle has diameter 63.524643"):
        write_profile_svg(tmp_path / "x.svg", fs, name="x", tooth_data={**data, "tip_diameter": 63.6})
    with pytest.raises(SpecError) as err:
        write_profile_dxf(tmp_path / "no" / "x.dxf", fs, name="x", tooth_data=data)
    assert err.value.key == "output"
    with pytest.raises(SpecError) as err:
        write_profile_svg(tmp_path / "x.svg", fs, name="x", tooth_data=data, detail_scale=0)
    assert err.value.key == "detail_scale"
    assert not list(tmp_path.iterdir())  # nothing half-written


def test_bad_sections_are_refused(paper, tmp_path):
    fs, cs = paper["outline"]["fs"], paper["outline"]["cs"]
    data = tooth_data_for(paper["params"], fs)
    with pytest.raises(SpecError) as err:
        write_profile_dxf(tmp_path / "x.dxf", fs, name="x", tooth_data=data, sections=[(0.0, fs), (3.0, cs)])
    assert err.value.key == "sections[1]"
    with pytest.raises(SpecError, match="same z"):
        write_profile_dxf(tmp_path / "x.dxf", fs, name="x", tooth_data=data, sections=[(1.0, fs), (1.0, fs)])
    with pytest.raises(SpecError, match="pair"):
        write_profile_dxf(tmp_path / "x.dxf", fs, name="x", tooth_data=data, sections=[fs])


# --------------------------------------------------------------------------------------------
# the spline fit and the Bézier conversion over parameter ranges
# --------------------------------------------------------------------------------------------


@st.composite
def involute_flank(draw):
    """Points of an involute (closed form) of base radius 5..200 mm, rolled 0.05..0.9 rad."""
    rb = draw(st.floats(5.0, 200.0))
    t0 = draw(st.floats(0.05, 0.6))
    t1 = t0 + draw(st.floats(0.05, 0.3))
    n = draw(st.integers(8, 80))
    t = np.linspace(t0, t1, n)
    return rb, np.column_stack([rb * (np.cos(t) + t * np.sin(t)), rb * (np.sin(t) - t * np.cos(t))])


@settings(max_examples=40, deadline=None)
@given(involute_flank())
def test_flank_spline_interpolates_every_point_and_its_beziers_are_exact(flank):
    rb, pts = flank
    spline = fit_flank_spline(pts)
    knots, cps = spline.knots, spline.control_points
    assert np.allclose(knots[:4], 0.0) and np.all(knots[-4:] == knots[-1])
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    curve = BSpline(knots, cps, spline.degree)
    assert np.max(np.hypot(*(curve(s) - pts).T)) < 1e-9 * max(1.0, rb)  # through every point
    pieces = spline.bezier_segments()
    unique = np.unique(knots)
    t = np.array([0.0, 0.3, 0.5, 0.9, 1.0])
    basis = np.stack([(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t**2 * (1 - t), t**3], axis=1)
    for piece, (u0, u1) in zip(pieces, pairwise(unique)):
        assert np.max(np.hypot(*(basis @ piece - curve(u0 + t * (u1 - u0))).T)) < 1e-9 * max(1.0, rb)


def involute_error(rb: float, t0: float, t1: float, n: int) -> float:
    """[mm] largest distance of the cubic through n points of the involute (roll t0..t1) from it.

    Involutes of one base circle are parallel curves, so a point's normal distance to this one is
    exactly rb·|polar angle − (t − atan t)|, with t from the point's radius.
    """
    t = np.linspace(t0, t1, n)
    pts = np.column_stack([rb * (np.cos(t) + t * np.sin(t)), rb * (np.sin(t) - t * np.cos(t))])
    spline = fit_flank_spline(pts)
    q = BSpline(spline.knots, spline.control_points, 3)(np.linspace(spline.knots[0], spline.knots[-1], 4001))
    roll = np.sqrt(np.maximum((np.hypot(*q.T) / rb) ** 2 - 1.0, 0.0))
    return float(np.max(rb * np.abs(np.arctan2(q[:, 1], q[:, 0]) - (roll - np.arctan(roll)))))


@settings(max_examples=25, deadline=None)
@given(st.floats(5.0, 200.0), st.floats(0.05, 0.6), st.floats(0.05, 0.3), st.integers(8, 60))
def test_flank_spline_error_falls_with_the_fourth_power_of_the_spacing(rb, t0, dt, n):
    """A cubic interpolant is fourth order: halving the point spacing divides the error by ~16."""
    coarse = involute_error(rb, t0, t0 + dt, n)
    fine = involute_error(rb, t0, t0 + dt, 2 * n - 1)
    assert fine <= coarse / 8.0 + 1e-12 * rb


def test_a_corner_in_a_flank_splits_the_spline():
    """A flank polyline with a kink is drawn as two pieces meeting at the kink, not one smooth curve."""
    up = np.column_stack([np.zeros(6), np.linspace(30.0, 30.5, 6)])
    bent = np.vstack([up, up[-1] + np.column_stack([np.linspace(0.1, 0.5, 5), np.linspace(0.1, 0.5, 5)])])
    alpha = 2 * math.pi / 100
    root = np.column_stack(
        [
            30.0 * np.cos(np.linspace(math.pi / 2 - alpha / 2, math.pi / 2, 5)),
            30.0 * np.sin(np.linspace(math.pi / 2 - alpha / 2, math.pi / 2, 5)),
        ]
    )
    root[-1] = bent[0]
    outline = PitchOutline(
        100, False, (Segment("root", "arc", root, np.zeros(2), 30.0), Segment("right_flank", "spline", bent))
    )
    curves = pitch_curves(outline)
    assert [type(c).__name__ for c in curves] == ["ArcCurve", "FlankSpline", "FlankSpline"]
    assert np.array_equal(curves[1].chain_end, up[-1]) and np.array_equal(curves[2].chain_start, up[-1])
    smooth = PitchOutline(
        100, False, (Segment("root", "arc", root, np.zeros(2), 30.0), Segment("right_flank", "spline", up))
    )
    assert [type(c).__name__ for c in pitch_curves(smooth)] == ["ArcCurve", "FlankSpline"]


@settings(max_examples=200, deadline=None)
@given(
    st.lists(
        st.one_of(
            st.floats(min_value=-1e4, max_value=1e4, allow_nan=False),
            st.sampled_from([0.0, -0.0, 1e-9, -1e-9, 4e-8, -4e-8, 100.0, -100.0, 10.5, -0.5]),
        ),
        min_size=1,
        max_size=60,
    )
)
def test_svg_numbers_formatted_at_once_read_as_one_by_one(values):
    """The SVG writer formats a curve's numbers in one pass (:func:`_nums`); each must be the text
    the one-number formatter :func:`_num` gives (no trailing zeros, no "-0"), and read back within
    half a unit of the seventh decimal."""
    from hdcad.drawing.profiles import _num, _nums

    texts = _nums(np.asarray(values, dtype=float))
    assert texts == [_num(v) for v in values]
    assert all(t != "-0" and not (("." in t) and t.endswith("0")) for t in texts)
    assert np.allclose([float(t) for t in texts], values, rtol=0.0, atol=5.0000001e-8)
