"""The mounted-assembly check on a synthetic drive whose answers are known in closed form.

A 40-tooth "flexspline" of trapezoid teeth on a bore, a ring whose tooth spaces are exactly the
FS teeth (flanks touching, zero play), a race pressed 0.05 mm into the bore and a cam inside it.
"""

from __future__ import annotations

import math

import manifold3d
import numpy as np
import pytest

from hdcad.check.check2d import ARCSEC
from hdcad.check.mounted import check_mounted_assembly, press_fit_floor, reference_press_fit

TEETH = 40
R_BORE, R_ROOT, R_TIP = 8.0, 10.0, 11.0
RACE_PRESS = 0.05
SEGMENTS = 1440
TOLERANCE = 0.002


def fs_outline(tip: float = R_TIP, width: float = 1.0, sink: float = 0.0) -> manifold3d.CrossSection:
    """The FS transverse outline: root circle with trapezoid teeth (tip width ``width``/2 of the
    root's), every radius less ``sink``."""
    points = []
    pitch = 2.0 * math.pi / TEETH
    for k in range(TEETH):
        a = k * pitch
        root_half, tip_half = 0.3 * pitch * width, 0.15 * pitch * width
        for da, r in (
            (-0.5 * pitch, R_ROOT),
            (-root_half, R_ROOT),
            (-tip_half, tip),
            (tip_half, tip),
            (root_half, R_ROOT),
        ):
            points.append(((r - sink) * math.cos(a + da), (r - sink) * math.sin(a + da)))
    return manifold3d.CrossSection([points])


def circle(r: float) -> manifold3d.CrossSection:
    return manifold3d.CrossSection.circle(r, SEGMENTS)


def mesh(solid: manifold3d.Manifold) -> tuple[np.ndarray, np.ndarray]:
    m = solid.to_mesh64()
    return np.array(m.vert_properties, dtype=float)[:, :3].copy(), np.array(m.tri_verts, dtype=np.int64)


def extrude(section: manifold3d.CrossSection, z0: float, z1: float) -> manifold3d.Manifold:
    return manifold3d.Manifold.extrude(section, z1 - z0).translate((0.0, 0.0, z0))


def drive(fs_tip: float = R_TIP, fs_width: float = 1.0, fs_sink: float = 0.0, cam_radius: float = 6.0) -> dict:
    fs = extrude(fs_outline(fs_tip, fs_width, fs_sink) - circle(R_BORE), 0.0, 10.0)
    cs = extrude(circle(14.0) - fs_outline(), 2.0, 8.0)
    race = extrude(circle(R_BORE + RACE_PRESS) - circle(7.0), 3.0, 7.0)
    cam = extrude(circle(cam_radius) - circle(2.0), 3.0, 7.0)
    return {
        "flexspline": mesh(fs),
        "circular_spline": mesh(cs),
        "bearing_outer_race": mesh(race),
        "wave_generator_cam": mesh(cam),
    }


def press_volume() -> float:
    """π·((R + p)² − R²)·width of the 1440-gons (their area is n/2·r²·sin(2π/n))."""
    k = 0.5 * SEGMENTS * math.sin(2.0 * math.pi / SEGMENTS)
    return k * ((R_BORE + RACE_PRESS) ** 2 - R_BORE**2) * 4.0


def report(press: float | None = None, play_arcsec: float = 0.0) -> dict:
    return {
        "wg_angle_deg": [0.0, 90.0, 180.0, 270.0],
        "race_fs_volume_mm3": [press_volume() if press is None else press] * 4,
        "summary": {"depth_tolerance_mm": TOLERANCE, "max_play_along_face_arcsec": play_arcsec},
    }


def test_a_sound_drive_passes_with_its_press_fit_and_engaged_teeth():
    out = check_mounted_assembly(drive(), report(), 0.0)
    assert out["passed"], out["reason"]
    assert out["fs_cs_depth_mm"] <= TOLERANCE
    assert out["press_fit"]["volume_mm3"] == pytest.approx(press_volume(), rel=1e-3)
    assert abs(out["press_fit"]["relative_difference"]) < 1e-3
    # turned by the nudge 2·tol/r_tip (r_tip: the ring's innermost radius, the FS root here) the
    # flanks overlap by about r·θ·cos(flank angle): deeper than the tolerance both ways
    nudge = out["engagement"]["nudge_arcsec"]
    assert nudge == pytest.approx(max(20.0, 2.0 * TOLERANCE / R_ROOT / ARCSEC), rel=1e-3)
    for side in ("ccw", "cw"):
        assert out["engagement"][f"depth_{side}_mm"] > TOLERANCE
    assert out["wave_generator"]["wave_generator_cam"]["flexspline"]["volume_mm3"] == 0.0


def test_teeth_cutting_into_the_ring_are_caught():
    out = check_mounted_assembly(drive(fs_tip=R_TIP + 0.3, fs_width=1.05), report(), 0.0)
    assert not out["passed"]
    assert "cuts into the CS" in out["reason"]
    assert out["fs_cs_depth_mm"] > TOLERANCE


def test_disengaged_teeth_are_caught():
    """The FS teeth sunk inside the ring's tip circle (a round FS in a drive that needs it deformed)."""
    out = check_mounted_assembly(drive(fs_sink=1.2), report(), 0.0)
    assert not out["passed"]
    assert "the teeth are not engaged" in out["reason"]
    assert out["fs_cs_volume_mm3"] == pytest.approx(0.0, abs=1e-9)


def test_a_press_fit_other_than_the_3d_checks_is_caught():
    out = check_mounted_assembly(drive(), report(press=1.2 * press_volume()), 0.0)
    assert not out["passed"]
    assert "the 3D check says" in out["reason"]
    assert out["press_fit"]["relative_difference"] == pytest.approx(-1.0 / 6.0, rel=1e-2)


def test_a_cam_that_reaches_the_fs_is_caught():
    out = check_mounted_assembly(drive(cam_radius=8.5), report(), 0.0)
    assert not out["passed"]
    assert "wave generator cam meets the flexspline" in out["reason"]


def test_the_reference_press_fit_is_the_nearest_angle_modulo_half_a_turn():
    rep = {"wg_angle_deg": [0.0, 90.0, 180.0, 270.0], "race_fs_volume_mm3": [1.0, 2.0, 3.0, 4.0]}
    assert reference_press_fit(rep, 95.0) == (90.0, 2.0)
    assert reference_press_fit(rep, 260.0) == (270.0, 4.0)  # 90° is as near modulo 180°, but 270° is nearer
    assert reference_press_fit(rep, 359.0)[1] in (1.0, 3.0)  # 0° and 180°: the same state of the ellipse
    assert reference_press_fit({"wg_angle_deg": [0.0], "race_fs_volume_mm3": None}, 0.0) is None


def test_the_numerical_floor_is_a_tolerance_layer_over_a_hundredth_of_the_seat():
    race = drive()["bearing_outer_race"]
    floor = press_fit_floor(race, TOLERANCE)
    assert floor == pytest.approx(0.01 * TOLERANCE * math.pi * 2.0 * (R_BORE + RACE_PRESS) * 4.0, rel=1e-6)
