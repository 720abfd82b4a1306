"""CI gate: every template builds into closed meshes that do not interfere in 3D and mesh along the
whole face width.

Per template (kept cheap so that the whole gate stays within a few minutes on 2 cores):

- parts: the FS toothed band (the rim of the cup, lofted through its design sections when the tooth
  is coning-compensated: the only part of the FS that meets the CS; the full cup is built by
  ``test_check3d.py::test_build_check_writes_3d_and_mesh_results`` for the paper design), the CS
  ring, the WG cam and bearing races without ball grooves (no balls, no cage: they cannot touch the
  FS or the CS);
- meshes at the 3D check's absolute deflection ε = module/200: each must be watertight,
  winding-consistent, of positive volume and one body;
- the 3D working state at 12 WG angles (every 30°; ``hdcad build --check`` runs the spec's
  ``check.angles_3d``, 36 by default, and ``test_check3d.py`` does so for the paper design) with
  coning: FS∩CS no deeper
  than the mesh tolerance 2ε at every angle, the WG clear of the CS, and, section by section across
  the face width, no penetration and the load carried over at least the spec's
  ``check.min_contact_face_fraction`` of it;
- for the smallest and the largest cup (:data:`MOUNTED_CHECKED`; the paper design in
  ``test_mounted.py``, the printable drives by their ``hdcad build --check`` in
  ``test_printing.py``), the mounted flexspline as ``assembly.step`` holds it (the
  B-rep lofted from its deformed sections at WG angle 0, about 15 s of CPU each): one valid solid
  whose mesh meets the CS no deeper than the mesh tolerance, and the mounted-assembly check of
  ``hdcad build --check`` (:func:`hdcad.check.mounted.check_mounted_assembly`) on it with the
  gate's WG meshes: nothing of the WG on the CS, the bearing's press fit on the band equal to the
  3D check's, the teeth engaged both ways.
"""

from pathlib import Path

import pytest

from conftest import template_design
from golden_values import BOUNDS_ABS, VOLUME_REL, differences, load, mesh_values
from hdcad.cad.mounted import mounted_flexspline, straight_sections
from hdcad.cad.tessellate import tessellate
from hdcad.check.assembly3d import run_check_3d
from hdcad.check.manifolds import overlap_depth, to_manifold
from hdcad.check.meshcheck import check_arrays
from hdcad.check.mounted import check_mounted_assembly
from hdcad.pipeline import assembly_3d

TEMPLATES = sorted((Path(__file__).parent.parent / "templates").glob("*.yaml"))
MOUNTED_CHECKED = ("cup-14-50", "cup-32-120")
"""Templates whose mounted FS B-rep the gate builds and checks against the CS (all 13 passed when
this was written). The printable templates' mounted FS is checked by the mounted-assembly check of
their ``hdcad build --check`` (``test_printing.py``), the paper design's by ``test_mounted.py`` and
the paper build."""
GATE_ANGLES = 12
"""WG angles of the gate's 3D check: a third of the default's cost. Each angle meets the CS teeth
at another tooth phase (the states φ + 2πk/Zr of one angle are the phases of all its teeth), so 12
angles still check every FS tooth at 12 phases of its engagement."""


@pytest.mark.parametrize("template", TEMPLATES, ids=[t.stem for t in TEMPLATES])
def test_template_meshes_are_closed_and_fs_clears_cs_in_3d(template):
    teeth = template_design(template)
    spec = teeth.spec
    asm = assembly_3d(teeth, angles=GATE_ANGLES, fs_body="band")
    for name, (V, F) in asm.meshes.items():
        facts = check_arrays(V, F, name)
        assert facts["passed"], facts["reason"]
    golden = load()[template.stem]["meshes"]
    actual = mesh_values(asm.meshes)
    moved = [
        d
        for name in golden
        for d in differences(actual[name]["volume_mm3"], golden[name]["volume_mm3"], VOLUME_REL, 0.0, f"{name}.volume")
        + differences(actual[name]["bounds_mm"], golden[name]["bounds_mm"], 0.0, BOUNDS_ABS, f"{name}.bounds")
    ]
    assert set(actual) == set(golden) and not moved, (
        "refresh with python tests/golden_values.py if meant: " + "; ".join(moved)
    )
    report = run_check_3d(asm)
    s = report["summary"]
    assert len(report["fs_cs_volume_mm3"]) == GATE_ANGLES
    assert s["max_fs_cs_depth_mm"] <= s["depth_tolerance_mm"], s["reason"]
    assert s["max_wg_cs_volume_mm3"] == 0.0
    assert s["passed"], s["reason"]
    assert s["contact_face_fraction"] >= spec.check.min_contact_face_fraction
    assert all(row["penetration_mm"] == 0.0 for row in s["face_width_profile"])
    if s["compensated"]:  # each section designed for its own deformation: in contact along the whole face
        assert s["contact_face_fraction"] >= 0.9
        assert s["max_play_along_face_arcsec"] <= s["designed_play_each_way_arcsec"] + 30.0
    if template.stem not in MOUNTED_CHECKED:
        return
    # the mounted FS B-rep in the same assembly, at WG angle 0 (the check's first angle)
    dims = teeth.dimensions
    sections = teeth.fs_section_outlines() or straight_sections(teeth.fs.outline, dims.z_rim, dims.z_open)
    mounted = mounted_flexspline(sections, teeth.params, teeth.coning, dims.cup, 0.0)
    assert mounted.is_valid
    fs_mesh = tessellate(mounted, s["mesh_deflection_mm"], lofted=True)
    fs = to_manifold(*fs_mesh, "mounted flexspline")
    assert overlap_depth(fs ^ asm.cs) <= s["depth_tolerance_mm"]
    # what hdcad build --check asks of the mounted assembly, with the gate's WG meshes at angle 0:
    # no clash, nothing of the WG on the CS, the press fit the 3D check's (over the band it
    # modelled), the teeth engaged both ways
    parts = {name: mesh for name, mesh in asm.meshes.items() if name != "flexspline"}
    mounted_check = check_mounted_assembly({"flexspline": fs_mesh, **parts}, report, 0.0)
    assert mounted_check["passed"], mounted_check["reason"]
    press = mounted_check["press_fit"]
    assert press is not None and press["check_3d_wg_angle_deg"] == 0.0
    assert abs(press["volume_mm3"] - press["check_3d_volume_mm3"]) <= press["allowed_difference_mm3"]
    engaged = mounted_check["engagement"]
    assert min(engaged["depth_ccw_mm"], engaged["depth_cw_mm"]) > s["depth_tolerance_mm"]
