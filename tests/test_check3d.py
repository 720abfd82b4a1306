"""The 3D check of the assembled drive: vertex map, coning, agreement with 2D, bad specs, CLI."""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh

from hdcad.check.check2d import CheckSettings, MeshingCheck2D
from hdcad.check.deform3d import FsVertexMap
from hdcad.check.meshcheck import check_arrays, check_mesh
from hdcad.pipeline import assembly_3d, check_3d, design_drive
from hdcad.theory.coning import ConingLaw, local_curve
from hdcad.theory.meshing import deformed_fs_outline

BAD = Path(__file__).parent / "bad_3d"


@pytest.fixture(scope="module")
def teeth():
    return design_drive(None)


@pytest.fixture(scope="module")
def straight():
    """The paper design with a straight (uncompensated) tooth: one profile along the face width."""
    import yaml

    from hdcad.spec import parse_spec, preset_text

    data = yaml.safe_load(preset_text())
    data["flexspline"]["coning_compensation"] = "none"
    return design_drive(spec=parse_spec(yaml.safe_dump(data), "<straight>"))


def test_coning_law_holds_the_spec_delta_at_the_design_section(teeth):
    delta = teeth.params.radial_deformation
    law = ConingLaw(delta, 0.0, 44.95)
    assert law.delta_at(44.95) == pytest.approx(delta)
    assert law.delta_at(0.0) == 0.0
    assert law.delta_at(49.6) == pytest.approx(delta * 49.6 / 44.95)
    assert ConingLaw(delta, 0.0, 44.95, scale=1.05, enabled=False).delta_at(10.0) == pytest.approx(1.05 * delta)
    assert local_curve(teeth.params, delta).delta == pytest.approx(delta)


def test_vertex_map_places_teeth_like_the_2d_meshing(teeth):
    """The 3D map of the undeformed tooth ring equals hdcad.theory.meshing's placement, point by point."""
    params, fs = teeth.params, teeth.fs
    pts = fs.tooth_frame[:-1] + [0.0, 0.5 * params.fs_pitch_diameter]
    turn = 2 * math.pi * np.arange(params.fs_tooth_count) / params.fs_tooth_count
    c, s = np.cos(turn)[:, None], np.sin(turn)[:, None]
    x, y = pts[:, 0] * c - pts[:, 1] * s, pts[:, 0] * s + pts[:, 1] * c
    V = np.column_stack([x.ravel(), y.ravel(), np.full(x.size, 40.0)])
    root = 0.5 * teeth.summary["teeth"]["fs_root_diameter"]
    fmap = FsVertexMap(params, ConingLaw(params.radial_deformation, 0.0, 40.0), root, V)
    # the first point of a pitch lies on the boundary with the previous tooth: it may be carried by
    # either rigid tooth (a seam of ~1 µm on the root land, far from the contact)
    inner = np.tile(np.arange(len(pts)) > 0, params.fs_tooth_count)
    for phi in (0.0, 0.37, 2.5):
        ref = deformed_fs_outline(teeth.curve, fs, phi)
        err = np.hypot(*(fmap(phi)[:, :2] - ref).T)
        assert err[inner].max() < 1e-9
        assert err.max() < 2e-3


def _overlap_2d(teeth, delta, phi, face_width, tooth=None):
    curve = local_curve(teeth.params, delta)
    check = MeshingCheck2D(curve, tooth or teeth.fs, teeth.cs, CheckSettings(angles=4, flank_points=101, arc_points=15))
    return check.overlap_area(phi) * face_width


def test_3d_volume_agrees_with_2d_area_times_face_width(straight):
    """Interfering case (straight tooth, WG 5 % too large, no coning): FS∩CS volume = 2D overlap area × face width."""
    teeth = straight
    dims = teeth.dimensions
    asm = assembly_3d(
        teeth,
        angles=4,
        coning=False,
        wg_scale=1.05,
        fs_body="band",
        wave_generator=False,
        sections_2d=False,
        deflection=0.0005,
    )
    delta = 1.05 * teeth.params.radial_deformation
    for phi in (0.0, 0.9):
        v3 = (asm.fs_at(phi) ^ asm.cs).volume()
        v2 = _overlap_2d(teeth, delta, phi, dims.cup.face_width)
        assert v3 > 1.0
        assert v3 == pytest.approx(v2, rel=0.01)


def test_coned_3d_volume_agrees_with_the_section_integral(teeth):
    """With coning the 3D volume is the integral of the sections' 2D overlap areas over the face width."""
    asm = assembly_3d(teeth, angles=4, wg_scale=1.05, fs_body="band", wave_generator=False, sections_2d=False)
    zs = np.linspace(asm.z_rim, asm.z_open, 9)
    areas = [_overlap_2d(teeth, float(asm.coning.delta_at(z)), 0.0, 1.0, teeth.fs_tooth_at(z)) for z in zs]
    h = zs[1] - zs[0]
    integral = h / 3 * (areas[0] + areas[-1] + 4 * sum(areas[1:-1:2]) + 2 * sum(areas[2:-1:2]))
    v3 = (asm.fs_at(0.0) ^ asm.cs).volume()
    # the compensated tooth meets the CS along the whole face: a WG 5 % too large interferes everywhere
    assert min(areas) > 0.0
    assert v3 == pytest.approx(integral, rel=0.03)


@pytest.mark.parametrize(
    "name, expected",
    [
        ("tip-too-high", ["open end", "interferes"]),
        ("wg-too-large", ["interferes", "3D: the FS interferes with the CS"]),
        ("wg-too-small", ["open end", "no contact"]),
        ("open-end-coning", ["open end", "coning", "interferes"]),
        ("fdm-tip-clearance", ["open end", "too little clearance", "< 150.00 µm"]),
    ],
)
def test_bad_3d_specs_fail_with_their_reason(name, expected):
    teeth = design_drive(BAD / f"{name}.yaml")
    # 4 WG angles (every 90°): each fault shows at the major axis (angle 0) or in the sections' own
    # 2D checks; the sound designs are checked at 12 angles and more
    report = check_3d(teeth, angles=4, fs_body="band", deflection=teeth.params.module / 100.0)
    s = report["summary"]
    assert not s["passed"]
    for text in expected:
        assert text in s["reason"], s["reason"]


def test_a_printed_tip_clearance_below_the_minimum_exits_1(capsys):
    """The printable case whose tip clears the CS by less than the spec's check.clearance_min
    (150 µm) only once the cup cones: the 2D check passes, `hdcad check --3d` fails with exit 1."""
    from hdcad.cli import main

    assert main(["check", str(BAD / "fdm-tip-clearance.yaml"), "--3d", "--angles-3d", "4", "-q"]) == 1
    out = capsys.readouterr().out
    assert "2D meshing check over 360 WG angles: PASSED" in out
    assert "3D check over 4 WG angles" in out and "FAILED" in out
    assert "too little clearance" in out and "< 150.00 µm" in out


def test_check_3d_cli_on_the_paper_design():
    """`hdcad check --3d --json` on the compensated paper design: no interference at any WG angle or
    section, contact over the whole face width with at most 30″ of play, contact proven in 3D at the
    inner end, the middle and the open end separately."""
    proc = subprocess.run(
        [sys.executable, "-m", "hdcad", "check", "--angles", "36", "--3d", "--angles-3d", "12", "--json"],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr + proc.stdout[-2000:]
    data = json.loads(proc.stdout)
    r3 = data["check_3d"]
    s = r3["summary"]
    assert s["passed"] and s["design_section"] == "open_end"
    assert len(r3["fs_cs_volume_mm3"]) == 12
    assert max(r3["fs_cs_depth_mm"]) <= s["depth_tolerance_mm"] == pytest.approx(2 * s["mesh_deflection_mm"])
    assert s["max_wg_cs_volume_mm3"] == 0.0
    assert s["compensated"] and s["contact_face_fraction"] >= 0.9
    assert len(s["face_width_profile"]) >= 11
    for row in s["face_width_profile"]:
        assert row["penetration_mm"] == 0.0 and row["max_backlash_arcsec"] <= 30.0 and row["state"] == "ok"
    assert {row["state"] for row in s["sections"].values()} == {"ok"}
    assert s["press_fit"]["max_depth_mm"] > 0.0  # a rigid race against a coned bore
    proved = {
        row["section"]
        for row in r3["nudge"]
        if row["depth_ccw_mm"] > row["needed_depth_mm"] and row["depth_cw_mm"] > row["needed_depth_mm"]
    }
    assert proved == {"inner_end", "middle", "open_end"}  # contact proven in 3D at each section
    # the 3D check's design section is the 2D check at the same δ
    assert s["sections"]["open_end"]["passed_2d"] is data["check_2d"]["summary"]["passed"]


def test_mesh_checks():
    box = trimesh.creation.box((1, 2, 3))
    assert check_arrays(box.vertices, box.faces, "cam")["passed"]
    holed = trimesh.Trimesh(box.vertices, box.faces[1:], process=False)
    r = check_mesh(holed, "cam")
    assert not r["passed"] and "not watertight" in r["reason"]
    two = trimesh.util.concatenate([box, box.copy().apply_translation((5, 0, 0))])
    r = check_mesh(two, "cam")
    assert not r["passed"] and "2 bodies" in r["reason"]
    balls = trimesh.util.concatenate(
        [trimesh.creation.icosphere(), trimesh.creation.icosphere().apply_translation((3, 0, 0))]
    )
    r = check_mesh(balls, "bearing_balls")
    assert r["passed"] and r["bodies"] == 2
