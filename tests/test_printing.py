"""A drive a maker can print: the print profile, the printability rules, bought parts from their
standard, and plates PrusaSlicer slices as they are laid out.

The printable templates are the ones with a ``print:`` section. ``hdcad build <template> --check``
runs once per template here (in-process, through the command line's ``main``); its plates are
sliced by the real ``prusa-slicer`` at coarse settings (a 1 mm nozzle, 0.8 mm layers, one perimeter, no infill:
the test is about the plate, not the print quality).
"""

from __future__ import annotations

import json
import math
import shutil
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
import yaml

from hdcad.cli import main
from hdcad.mesh.plate import read_plate_3mf, slice_plate
from hdcad.pipeline import check_2d, design_drive

pytestmark = pytest.mark.cad

REPO = Path(__file__).parent.parent
PRINTABLE = sorted(p for p in (REPO / "templates").glob("*.yaml") if "\nprint:" in p.read_text())
COARSE = (  # a 1 mm nozzle at 0.8 mm layers: half the slicing time of a 0.4 mm nozzle at 0.3 mm
    "--nozzle-diameter",
    "1.0",
    "--layer-height",
    "0.8",
    "--first-layer-height",
    "0.8",
    *(  # extrusion widths from the nozzle (the default 0.45 mm cannot lay a 0.8 mm layer)
        arg
        for key in (
            "extrusion-width",
            "first-layer-extrusion-width",
            "perimeter-extrusion-width",
            "external-perimeter-extrusion-width",
            "infill-extrusion-width",
            "solid-infill-extrusion-width",
            "top-infill-extrusion-width",
            "support-material-extrusion-width",
        )
        for arg in (f"--{key}", "0")
    ),
    "--perimeters",
    "1",
    "--fill-density",
    "0%",
    "--top-solid-layers",
    "0",
    "--bottom-solid-layers",
    "1",
    "--skirts",
    "0",
)

ISO15_618 = {  # ISO 15:2017, dimension series 18 (d × D × B, mm), as bearing makers' catalogues list them
    "61808": (40, 52, 7),
    "61809": (45, 58, 7),
    "61810": (50, 65, 7),
    "61811": (55, 72, 9),
    "61812": (60, 78, 10),
    "61813": (65, 85, 10),
    "61814": (70, 90, 10),
    "61815": (75, 95, 10),
    "61816": (80, 100, 10),
    "61817": (85, 110, 13),
    "61818": (90, 115, 13),
    "61819": (95, 120, 13),
    "61820": (100, 125, 13),
    "61821": (105, 130, 13),
    "61822": (110, 140, 16),
    "61824": (120, 150, 16),
    "61826": (130, 165, 18),
    "61828": (140, 175, 18),
    "61830": (150, 190, 20),
}
ISO4762_HEADS = {"M3": (5.5, 3.0, 2.5), "M4": (7.0, 4.0, 3.0), "M5": (8.5, 5.0, 4.0), "M6": (10.0, 6.0, 5.0)}
"""ISO 4762:2004 Table 1: d_k max (plain head), k max, s nominal."""


def test_there_are_two_printable_templates():
    assert [p.stem for p in PRINTABLE] == ["print-40", "print-80"]


@pytest.fixture(scope="module", params=PRINTABLE, ids=lambda p: p.stem)
def printed(request, tmp_path_factory):
    """``hdcad build <template> --check --angles-3d 12``, the template as it is but for ``outputs.formats``: the
    meshes and the plates only (the STEP files, drawings and HTML report are tested on the paper
    design; the checks and the plates do not depend on them)."""
    out = tmp_path_factory.mktemp(request.param.stem)
    data = yaml.safe_load(request.param.read_text())
    data.setdefault("outputs", {})["formats"] = ["stl", "3mf"]
    spec = out / request.param.name
    spec.write_text(yaml.safe_dump(data, sort_keys=False))
    code = main(["build", str(spec), "--check", "--angles-3d", "12", "-o", str(out), "--quiet"])
    folder = out / data["name"]
    report = json.loads((folder / "report.json").read_text())
    return request.param, code, folder, report


def test_a_printable_template_builds_and_passes_every_check(printed):
    template, code, folder, report = printed
    checks = report["checks"]
    assert code == 0, [c.get("reason") for c in (checks["check_2d"], checks["check_3d"])]
    assert checks["check_2d"]["passed"] and checks["check_3d"]["passed"] and checks["meshes"]["summary"]["passed"]
    s3 = checks["check_3d"]
    assert s3["contact_face_fraction"] >= 0.9 and s3["max_fs_cs_depth_mm"] <= s3["depth_tolerance_mm"]
    # the mounted flexspline B-rep (as assembly.step and assembly.3mf hold it) on the CS and the WG:
    # no clash, the press fit the 3D check's, the teeth engaged both ways
    mounted = checks["mounted_assembly"]
    assert mounted["passed"], mounted["reason"]
    assert mounted["fs_cs_depth_mm"] <= s3["depth_tolerance_mm"]
    press = mounted["press_fit"]
    assert press is not None
    assert abs(press["volume_mm3"] - press["check_3d_volume_mm3"]) <= press["allowed_difference_mm3"]
    engaged = mounted["engagement"]
    assert min(engaged["depth_ccw_mm"], engaged["depth_cw_mm"]) > s3["depth_tolerance_mm"]


def test_the_designed_backlash_is_the_flank_clearance(printed):
    template, _, _, report = printed
    flank_clearance = yaml.safe_load(template.read_text()).get("print", {}).get("flank_clearance", 0.15)
    s2 = report["checks"]["check_2d"]
    assert s2["designed_backlash_mm"] > 0.0
    assert s2["designed_backlash_mm"] == pytest.approx(flank_clearance, rel=0.05)
    # measured by turning the FS both ways until it touches, at every WG angle: the designed play, not zero
    low, high = s2["backlash_total_mm_at_pitch_line"]
    assert low == pytest.approx(flank_clearance, rel=0.05) and high == pytest.approx(flank_clearance, rel=0.05)
    assert report["checks"]["check_3d"]["designed_backlash_arcsec"] == pytest.approx(s2["designed_backlash_arcsec"])


def test_every_bought_part_has_its_standard_dimensions(printed):
    _, _, _, report = printed
    bought = [line for line in report["bill_of_materials"] if line["kind"] == "bought"]
    assert bought and all(line["standard"] and line["dimensions"] for line in bought)
    bearings = [line for line in bought if line["standard"] == "ISO 15"]
    assert len(bearings) == 2  # the wave generator's and the output bearing
    for line in bearings:
        designation = line["designation"].split()[0]
        d = line["dimensions"]
        assert (d["bore_diameter"], d["outer_diameter"], d["width"]) == ISO15_618[designation]
        assert line["catalogue_part"]
    for line in bought:
        if line["standard"] == "ISO 4762":
            d = line["dimensions"]
            assert (d["head_diameter"], d["head_height"], d["socket_size"]) == ISO4762_HEADS[d["thread"]]
            assert line["designation"] == f"ISO 4762 {d['thread']} × {d['length']:g}"
        if line["standard"] == "NEMA ICS 16":  # 1.220 in bolt square, 0.866 in pilot, 0.197 in shaft
            d = line["dimensions"]
            assert d["bolt_square"] == pytest.approx(1.220 * 25.4, abs=0.05)
            assert d["pilot_diameter"] == pytest.approx(0.866 * 25.4, abs=0.05)
            assert d["shaft_diameter"] == pytest.approx(0.1969 * 25.4, abs=0.01)


def test_the_plates_lie_on_the_bed_without_overlap(printed):
    template, _, folder, report = printed
    bed = yaml.safe_load(template.read_text())["print"].get("bed_size", [250.0, 210.0])
    plates = sorted(folder.glob("printable*.3mf"))
    assert plates and all(p.name in report["files"] for p in plates)
    names = []
    for plate in plates:
        read = read_plate_3mf(plate)
        assert read.bed == pytest.approx(tuple(bed))  # the bed PrusaSlicer is told (bed_shape)
        boxes = []
        for name, obj in read.objects.items():
            lo, hi = obj.bounds
            assert lo[2] == pytest.approx(0.0, abs=1e-6), (plate.name, name)  # standing on the bed
            assert 0.0 <= lo[0] and hi[0] <= bed[0] and 0.0 <= lo[1] and hi[1] <= bed[1], (plate.name, name)
            boxes.append((name, lo, hi))
            names.append(name)
        for i, (a, alo, ahi) in enumerate(boxes):
            for b, blo, bhi in boxes[i + 1 :]:
                apart = ahi[0] <= blo[0] or bhi[0] <= alo[0] or ahi[1] <= blo[1] or bhi[1] <= alo[1]
                assert apart, f"{a} and {b} overlap on {plate.name}"
    printed_parts = {
        "flexspline",
        "circular_spline",
        "wave_generator_cam",
        "wave_generator_retainer",
        "housing",
        "motor_mount",
        "coupling",
        "output_flange",
    }
    assert sorted(names) == sorted(printed_parts), "every printed part once, on some plate"


def test_prusaslicer_slices_every_plate_as_laid_out(printed, tmp_path):
    _, _, folder, _ = printed
    assert shutil.which("prusa-slicer"), "prusa-slicer (PrusaSlicer ≥ 2.5) is needed: tools/install-test-programs.sh"
    plates = sorted(folder.glob("printable*.3mf"))
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda p: slice_plate(p, tmp_path / f"{p.stem}.gcode", extra_args=COARSE), plates))
    for plate, result in zip(plates, results):
        # the G-code's own summary
        assert result["filament_used_mm"] > 0.0 and result["estimated_time_normal_s"] > 0.0, plate.name
        assert result["config"]["layer_height"] == "0.8" and result["config"]["nozzle_diameter"] == "1"
        section = math.pi * (1.75 / 2.0) ** 2 / 1000.0
        assert result["filament_used_cm3"] == pytest.approx(result["filament_used_mm"] * section, abs=0.006)


def test_the_paper_design_asked_to_print_is_refused_with_the_smallest_module(tmp_path, capsys):
    spec = tmp_path / "paper-printed.yaml"
    text = (REPO / "hdcad" / "spec" / "presets" / "paper-1-80.yaml").read_text()
    spec.write_text(text + "\nprint:\n  line_width: 0.45\n")
    out = tmp_path / "out"
    code = main(["build", str(spec), "-o", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1 and err[0].startswith("hdcad build: error: ")
    assert "module = 0.4 — does not print with the 0.45 mm line width" in err[0]
    smallest = float(err[0].split("the smallest module that prints is about ")[1].split()[0])
    # the CS tip land 0.059 mm must reach one line (0.45 mm): every tooth length scales with the module
    assert smallest == pytest.approx(math.ceil(0.4 * 0.45 / 0.0594 / 0.05) * 0.05, abs=0.051)
    assert not out.exists(), "nothing is written"


def test_a_wall_not_a_whole_number_of_lines_is_refused(tmp_path, capsys):
    data = yaml.safe_load((REPO / "templates" / "print-40.yaml").read_text())
    data["flexspline"]["cup"]["wall_thickness"] = 1.0  # 2.22 lines of 0.45 mm
    spec = tmp_path / "wall.yaml"
    spec.write_text(yaml.safe_dump(data))
    assert main(["check", str(spec)]) == 2
    err = capsys.readouterr().err
    assert "flexspline.cup.wall_thickness = 1.0 — a printed wall must be a whole number (≥ 2) of 0.45 mm lines" in err
    assert "try 0.9 mm" in err


def test_the_wave_generator_bearing_is_the_catalogue_one():
    design = design_drive(REPO / "templates" / "print-40.yaml")
    bearing = design.dimensions.bearing
    assert bearing.catalogue_part and bearing.designation == "61816"
    assert (bearing.bore_diameter, bearing.outer_diameter, bearing.width) == ISO15_618["61816"]
    report = check_2d(design, 30)
    assert report["summary"]["passed"], report["summary"]["reason"]
