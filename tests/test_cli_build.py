"""`hdcad build --check` as a user runs it on the default design: every file, a truthful
report.json, the assembly in its mounted state and the part files as made or bought, the rating
printed, spec overrides, clean failures. The paper design is built once for the module (one
subprocess, as the README runs it).
"""

import json
import subprocess
import sys

import numpy as np
import pytest
import trimesh
import yaml

from conftest import PAPER_BUILD_GROUP
from hdcad.check.manifolds import to_manifold
from hdcad.errors import SpecError
from hdcad.mesh.files import read_3mf
from hdcad.pipeline import design_drive
from hdcad.spec import parse_spec, preset_text

PARTS = (
    "flexspline",
    "circular_spline",
    "wave_generator_cam",
    "wave_generator_retainer",
    "bearing_outer_race",
    "bearing_inner_race",
    "bearing_balls",
    "bearing_cage",
)


def hdcad(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "hdcad", *args], capture_output=True, text=True, cwd=cwd)


pytestmark = pytest.mark.xdist_group(PAPER_BUILD_GROUP)


@pytest.fixture(scope="module")
def build_run(paper_build_run):
    """The paper design built once per worker (conftest.py ``paper_build_run``)."""
    return paper_build_run


def test_build_check_builds_each_solid_once(build_run):
    """The files, the mounted assembly and the 3D check share one set of solids and meshes."""
    _, run = build_run
    assert run.calls.get("hdcad.pipeline.build_solids") == 1
    assert (
        run.calls.get("hdcad.cad.assembly.lofted_flexspline", 0) + run.calls.get("hdcad.cad.assembly.flexspline", 0)
    ) == 1
    for name in ("circular_spline", "cam", "bearing_parts"):
        assert run.calls.get(f"hdcad.cad.assembly.{name}") == 1, (name, run.calls)
    assert run.calls.get("hdcad.cad.mounted.mounted_flexspline") == 1
    assert run.calls.get("hdcad.cad.mounted.bearing_as_bought") == 1


@pytest.fixture(scope="module")
def built(build_run):
    return build_run[0]


def test_build_writes_every_file(built):
    names = {p.name for p in built.iterdir()}
    for part in PARTS:
        assert f"{part}.step" in names and f"{part}.stl" in names
    assert {"assembly.step", "assembly.3mf", "printable.3mf", "report.json", "report.html"} <= names
    for part in ("flexspline", "circular_spline", "wave_generator_cam", "wave_generator_retainer"):
        assert {f"{part}_drawing.svg", f"{part}_drawing.pdf"} <= names
    for part in ("flexspline", "circular_spline"):
        assert {f"{part}_profile.dxf", f"{part}_profile.svg"} <= names
    assert not [n for n in names if n.startswith(".")]  # no temp leftovers


def test_build_check_writes_3d_and_mesh_results(build_run):
    built, proc = build_run
    report = json.loads((built / "report.json").read_text())
    checks = report["checks"]
    assert checks["check_2d"]["passed"] and checks["check_3d"]["passed"]
    meshes = checks["meshes"]
    assert meshes["summary"]["passed"]
    assert meshes["parts"]["bearing_balls"]["bodies"] > 1
    assert all(p["watertight"] for n, p in meshes["parts"].items() if n != "bearing_balls")
    assert "3D check over 12 WG angles" in proc.stdout


def test_build_prints_the_rated_torque_and_what_limits_it(build_run):
    built, proc = build_run
    strength = json.loads((built / "report.json").read_text())["design"]["strength"]
    line = next(x for x in proc.stdout.splitlines() if x.startswith("paper-1-80: rated torque "))
    assert f"rated torque {strength['rated_torque_nm']:.3g} N·m, limited by" in line
    assert strength["limiting_mechanism"] in line  # fatigue, at the tooth root: the WG's deformation alone
    assert "warning: paper-1-80: radial deformation w0 = δ/2 = 0.858 mm = 2.14·m" in proc.stderr


def test_the_bearing_part_files_are_round_as_bought(built):
    for race in ("bearing_outer_race", "bearing_inner_race"):
        lo, hi = trimesh.load(built / f"{race}.stl").bounds
        width = hi - lo
        assert abs(width[0] - width[1]) <= 1e-3, race  # square bounding box to 1 µm: round


def _assembly(built):
    return {
        name: to_manifold(np.asarray(m.vertices), np.asarray(m.faces), name)
        for name, m in read_3mf(built / "assembly.3mf").items()
    }


def test_the_assembly_is_mounted_the_teeth_engaged_the_bearing_on_its_press_fit(built):
    report = json.loads((built / "report.json").read_text())
    assert report["assembly"]["state"] == "mounted" and report["assembly"]["wg_angle_deg"] == 0.0
    parts = _assembly(built)
    fs, cs, outer = parts["flexspline"], parts["circular_spline"], parts["bearing_outer_race"]
    s3 = report["checks"]["check_3d"]
    # FS ∩ CS no more than the 3D check finds at WG angle 0 (its mesh-level touching of the teeth)
    fs_cs = (fs ^ cs).volume()
    assert fs_cs <= max(10.0 * s3["max_fs_cs_volume_mm3"], 1e-3)
    # the teeth are engaged: the FS tip circle at the major axis lies outside the CS tip circle
    fs_outline = np.asarray(read_3mf(built / "assembly.3mf")["flexspline"].vertices)
    cs_tip = 0.5 * report["spec"]["circular_spline"]["tip_diameter"]
    near_y = fs_outline[np.abs(fs_outline[:, 0]) < 1.0]
    assert near_y[:, 1].max() > cs_tip
    # the bearing's outer race presses into the FS bore as the 3D check reports (within 5 %)
    press = (fs ^ outer).volume()
    checked = report["checks"]["check_3d_per_angle"]["race_fs_volume_mm3"][0]
    assert press == pytest.approx(checked, rel=0.05)
    # the build's own mounted-assembly check measured the same meshes (read back from the file here)
    mounted = report["checks"]["mounted_assembly"]
    assert mounted["passed"], mounted["reason"]
    assert mounted["press_fit"]["volume_mm3"] == pytest.approx(press, rel=1e-3)
    assert mounted["press_fit"]["check_3d_volume_mm3"] == checked
    assert mounted["fs_cs_volume_mm3"] == pytest.approx(fs_cs, rel=1e-2, abs=1e-4)
    engaged = mounted["engagement"]
    assert min(engaged["depth_ccw_mm"], engaged["depth_cw_mm"]) > mounted["depth_tolerance_mm"]
    # the WG clears the CS, and the mounted races are elliptical (not the round part files)
    for wg in ("wave_generator_cam", "bearing_outer_race", "bearing_inner_race"):
        assert (parts[wg] ^ cs).volume() == 0.0, wg
    lo, hi = np.asarray(read_3mf(built / "assembly.3mf")["bearing_outer_race"].bounds)
    assert (hi - lo)[1] - (hi - lo)[0] > 1.0  # stretched along the major axis (+Y) by about 2 w0


def test_the_parts_mass_is_density_times_volume(built):
    report = json.loads((built / "report.json").read_text())
    for name in ("flexspline", "circular_spline", "wave_generator_cam"):
        part = report["parts"][name]
        brep = report["meshes"][name]["brep_volume_mm3"]
        assert part["mass_kg"] == pytest.approx(part["density_kg_m3"] * brep * 1e-9, rel=1e-6), name


def test_report_is_truthful(built):
    report = json.loads((built / "report.json").read_text())
    assert report["name"] == "paper-1-80"
    assert len(report["spec_hash"]) == 64
    assert report["versions"]["build123d"].startswith("0.13")
    assert round(report["design"]["radial_deformation"], 2) == 1.72
    assert set(report["files"]) == {p.name for p in built.iterdir()} - {"report.json"}
    for part in ("flexspline", "circular_spline"):
        mesh = report["meshes"][part]
        assert abs(mesh["mesh_volume_mm3"] / mesh["brep_volume_mm3"] - 1) < 1e-3
    assert report["spec"]["module"] == 0.4 and report["created"].endswith("+00:00")


@pytest.mark.parametrize("part", ["flexspline", "circular_spline", "wave_generator_cam", "wave_generator_retainer"])
def test_printable_stl_is_a_closed_solid(built, part):
    mesh = trimesh.load(built / f"{part}.stl")
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0
    assert len(mesh.split(only_watertight=False)) == 1


def test_bad_spec_writes_nothing(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(preset_text().replace("1.015", "0.995"))
    out = tmp_path / "out"
    proc = hdcad("build", str(bad), "-o", str(out))
    assert proc.returncode == 2 and "no conjugate flexspline flank" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert not out.exists() or not any(out.iterdir())


def test_output_that_is_a_file_is_refused(tmp_path):
    target = tmp_path / "a-file"
    target.write_text("x")
    proc = hdcad("build", "-o", str(target))
    assert proc.returncode == 2 and "--output" in proc.stderr and "Traceback" not in proc.stderr


def _spec(**cup):
    data = yaml.safe_load(preset_text())
    data.setdefault("flexspline", {})["cup"] = cup
    return parse_spec(yaml.safe_dump(data), "<test>")


def test_spec_part_values_reach_the_parts():
    dims = design_drive(spec=_spec(face_width=9.5, cup_length=55.0)).dimensions
    assert dims.cup.face_width == 9.5 and dims.cup.cup_length == 55.0


def test_a_rim_too_thin_is_refused():
    with pytest.raises(SpecError, match="rim"):
        design_drive(spec=_spec(rim_thickness=0.05))


def test_several_specs_each_failure_reported_and_the_rest_go_on(tmp_path):
    first, second = tmp_path / "first.yaml", tmp_path / "second.yaml"
    first.write_text("name: [unclosed\n")
    second.write_text(preset_text().replace("tooth_count: 162", "tooth_count: 163"))
    out = tmp_path / "out"
    proc = hdcad("build", str(first), str(second), "-o", str(out))
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 2 and str(first) in lines[0] and str(second) in lines[1]
    assert "Traceback" not in proc.stderr
    assert not out.exists() or not any(out.iterdir())


def test_report_renews_the_report_beside_the_build_files(tmp_path, capsys):
    from hdcad.cli import main

    folder = tmp_path / "paper-1-80"
    folder.mkdir()
    (folder / "flexspline.step").write_text("a build's file\n")
    assert main(["report", "-o", str(tmp_path), "--angles-3d", "4", "--quiet"]) == 0
    out = capsys.readouterr().out
    assert f"paper-1-80: wrote {folder / 'report.html'} and report.json" in out
    assert "rated torque" in out
    assert (folder / "flexspline.step").read_text() == "a build's file\n"  # the build's files stay
    report = json.loads((folder / "report.json").read_text())
    assert report["checks"]["check_2d"]["passed"] and report["checks"]["check_3d"]["passed"]
    assert len(report["checks"]["check_3d_per_angle"]["wg_angle_deg"]) == 4
    assert "flexspline.step" in report["files"] and "report.html" in report["files"]
    html = (folder / "report.html").read_text()
    assert html.startswith("<!DOCTYPE html>") and "flexspline.step" in html


def test_drawing_fits_equal_report_json(built):
    """Each sheet's fit table and dimension texts carry the fit codes and limits of report.json."""
    import re
    import xml.etree.ElementTree as ET

    fits = json.loads((built / "report.json").read_text())["fits"]["fits"]
    seen = set()
    for part in ("flexspline", "circular_spline", "wave_generator_cam", "wave_generator_retainer"):
        root = ET.parse(built / f"{part}_drawing.svg").getroot()
        texts = {e.get("id"): " ".join("".join(e.itertext()).split()) for e in root.iter() if e.get("id")}
        for name, fit in fits.items():
            if fit["part"] != part:
                continue
            size = texts[f"fit-{name}-size"]
            assert fit["code"] in size and f"{fit['nominal']:g}" in size, (name, size)
            low, high = (float(x) for x in re.findall(r"-?\d+\.?\d*", texts[f"fit-{name}-limits"].replace("−", "-")))
            assert (low, high) == pytest.approx((fit["lower_limit"], fit["upper_limit"]), abs=5e-4), name
            seen.add(name)
        # a dimension on the views carries the fit code of its feature too (the rim bore, the shaft bore)
        for name in {"flexspline": ("fs_bore",), "wave_generator_cam": ("cam_shaft_bore",)}.get(part, ()):
            assert fits[name]["code"] in texts[f"dim-{name}"], texts[f"dim-{name}"]
    assert {"fs_bore", "cs_register", "cam_shaft_bore"} <= seen
