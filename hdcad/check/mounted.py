"""The mounted assembly as the files hold it, checked against the 3D check.

``assembly.step`` and ``assembly.3mf`` carry the drive in its working state at one WG angle: the
flexspline B-rep lofted from its deformed sections (:func:`hdcad.cad.mounted.mounted_flexspline`),
the cam and the bearing turned with the WG. The 3D check (:mod:`hdcad.check.assembly3d`) reaches
its verdict on another model of the same state: the round FS mesh warped vertex by vertex. This
module meshes the mounted parts and asks of them what a CAD tool's clash detection would:

- FS∩CS no deeper than the 3D check's mesh tolerance (the teeth touch, they do not cut);
- nothing of the wave generator meets the CS, and nothing of it but the bearing's outer race
  meets the FS;
- FS∩(outer race) is the press fit the 3D check reports at that WG angle, over the part of the
  FS the check modelled (above its ``fs_model_z_min_mm``): equal within :data:`PRESS_FIT_REL` (or
  within :func:`press_fit_floor` when both are numerical contact of a line-to-line or slide fit);
- the teeth are engaged: the mounted FS turned past its largest play along the face width by the
  3D check's nudge, either way, overlaps the CS deeper than the tolerance.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import manifold3d
import numpy as np

from ..design.names import WAVE_GENERATOR_PARTS
from .check2d import ARCSEC
from .manifolds import overlap_depth, rotate_z, slab_manifold, to_manifold

Mesh = tuple[np.ndarray, np.ndarray]

PRESS_FIT_REL = 0.05
"""Largest relative difference of the mounted press fit from the 3D check's."""
NUMERICAL_SEAT_FRACTION = 0.01
"""The press-fit floor: a layer of the mesh tolerance over this fraction of the race's seat."""


SLAB_MARGIN_MM = 0.1
"""The FS is cut this far beyond the z range of the parts it is intersected with."""


def _min_radius(solid: manifold3d.Manifold) -> float:
    V = np.asarray(solid.to_mesh64().vert_properties)[:, :3]
    return float(np.hypot(V[:, 0], V[:, 1]).min()) if V.size else math.inf


def press_fit_floor(race: Mesh, depth_tolerance_mm: float) -> float:
    """[mm³] below which a press-fit volume is numerical contact: the depth tolerance times
    :data:`NUMERICAL_SEAT_FRACTION` of the race's outer seat (π · outer diameter · width)."""
    V = np.asarray(race[0], dtype=float)
    outer = 2.0 * float(np.hypot(V[:, 0], V[:, 1]).max())
    width = float(V[:, 2].max() - V[:, 2].min())
    return NUMERICAL_SEAT_FRACTION * depth_tolerance_mm * math.pi * outer * width


def reference_press_fit(check_3d: Mapping, wg_angle_deg: float) -> tuple[float, float] | None:
    """(WG angle [deg], FS∩race volume [mm³]) of the 3D check at the angle nearest ``wg_angle_deg``
    (modulo 180°: the WG's ellipse repeats), or None when the check modelled no WG."""
    volumes = check_3d.get("race_fs_volume_mm3")
    if not volumes:
        return None
    angles = np.asarray(check_3d["wg_angle_deg"], dtype=float)
    half_turn = np.round(np.abs(((angles - wg_angle_deg) + 90.0) % 180.0 - 90.0), 9)
    full_turn = np.abs(((angles - wg_angle_deg) + 180.0) % 360.0 - 180.0)
    j = int(np.lexsort((full_turn, half_turn))[0])  # nearest modulo 180°, then the nearer one
    return float(angles[j]), float(volumes[j])


def check_mounted_assembly(meshes: Mapping[str, Mesh], check_3d: Mapping, wg_angle_deg: float) -> dict:
    """Check the mounted parts' meshes (``flexspline``, ``circular_spline`` and the WG parts present)
    against each other and against the 3D check's report at the same WG angle.

    Args:
        meshes: name → (V, F) of the parts as mounted (the files' assembly), e.g. at the export
            deflections.
        check_3d: the 3D check's report (``summary``, ``wg_angle_deg``, ``race_fs_volume_mm3``).
        wg_angle_deg: the WG angle the parts are mounted at.
    Returns:
        the figures, ``passed`` and ``reason`` (every failure, ``; ``-joined).
    """
    summary = check_3d["summary"]
    tol = float(summary["depth_tolerance_mm"])
    V_cs = np.asarray(meshes["circular_spline"][0], dtype=float)
    cs = to_manifold(V_cs, meshes["circular_spline"][1], "circular spline")
    fs_whole = to_manifold(*meshes["flexspline"], "mounted flexspline")
    # the booleans need only the part of the cup that can meet each: the rim in the CS's z range,
    # the bore in the WG's (a tenth of the triangles of a cup with its diaphragm and hub)
    fs = slab_manifold(fs_whole, float(V_cs[:, 2].min()) - SLAB_MARGIN_MM, float(V_cs[:, 2].max()) + SLAB_MARGIN_MM)
    reasons: list[str] = []
    out: dict = {"wg_angle_deg": float(wg_angle_deg), "depth_tolerance_mm": tol}

    here = fs ^ cs
    out["fs_cs_volume_mm3"] = float(here.volume())
    out["fs_cs_depth_mm"] = overlap_depth(here)
    if out["fs_cs_depth_mm"] > tol:
        reasons.append(
            f"the mounted FS cuts into the CS {out['fs_cs_depth_mm'] * 1000:.1f} µm deep "
            f"(mesh tolerance {tol * 1000:.1f} µm)"
        )

    touching: dict[str, dict] = {}
    names = [name for name in WAVE_GENERATOR_PARTS if name in meshes]
    fs_wg, r_fs = fs_whole, math.inf  # the FS's bore in the WG's z range (only read with WG parts)
    if names:
        z_wg = np.concatenate([np.asarray(meshes[n][0], dtype=float)[:, 2] for n in names])
        fs_wg = slab_manifold(fs_whole, float(z_wg.min()) - SLAB_MARGIN_MM, float(z_wg.max()) + SLAB_MARGIN_MM)
        r_fs = _min_radius(fs_wg)
    r_cs = float(np.hypot(V_cs[:, 0], V_cs[:, 1]).min())
    wg = {name: to_manifold(*meshes[name], name) for name in names}
    for name, part in wg.items():
        V = np.asarray(meshes[name][0], dtype=float)
        r_part = float(np.hypot(V[:, 0], V[:, 1]).max())
        row = {}
        for other, solid, r_other in (("circular_spline", cs, r_cs), ("flexspline", fs_wg, r_fs)):
            if other == "flexspline" and name == "bearing_outer_race":
                continue  # the press fit, below
            if r_part < r_other:  # inside the other's innermost vertex: apart by radii
                row[other] = {"volume_mm3": 0.0, "depth_mm": 0.0, "radial_gap_mm": r_other - r_part}
                continue
            inter = part ^ solid
            row[other] = {"volume_mm3": float(inter.volume()), "depth_mm": overlap_depth(inter)}
            if row[other]["depth_mm"] > tol:
                reasons.append(
                    f"the mounted {name.replace('_', ' ')} meets the {other.replace('_', ' ')}: "
                    f"{row[other]['volume_mm3']:.4g} mm³, {row[other]['depth_mm'] * 1000:.1f} µm deep"
                )
        touching[name] = row
    out["wave_generator"] = touching

    reference = reference_press_fit(check_3d, wg_angle_deg)
    if "bearing_outer_race" in wg and reference is not None:
        at, expected = reference
        z_min = summary.get("fs_model_z_min_mm")
        modelled = fs_wg if z_min is None else fs_wg.trim_by_plane((0.0, 0.0, 1.0), float(z_min))
        volume = float((wg["bearing_outer_race"] ^ modelled).volume())
        floor = press_fit_floor(meshes["bearing_outer_race"], tol)
        allowed = max(PRESS_FIT_REL * expected, floor)
        out["press_fit"] = {
            "volume_mm3": volume,
            "check_3d_volume_mm3": expected,
            "check_3d_wg_angle_deg": at,
            "relative_difference": (volume - expected) / expected if expected > 0.0 else None,
            "fs_z_min_mm": z_min,
            "allowed_difference_mm3": allowed,
            "numerical_floor_mm3": floor,
        }
        if abs(volume - expected) > allowed:
            reasons.append(
                f"the bearing presses into the mounted FS by {volume:.4g} mm³, the 3D check says "
                f"{expected:.4g} mm³ at WG angle {at:g}° (allowed ±{allowed:.3g} mm³)"
            )
    else:
        out["press_fit"] = None

    # engagement: turned past its largest play by the check's nudge, the FS must meet the CS
    play = float(summary.get("max_play_along_face_arcsec") or 0.0)
    nudge = max(20.0, 2.0 * tol / r_cs / ARCSEC)  # r_cs: the CS tip circle, its innermost vertex
    proof = {"turn_arcsec": play + nudge, "play_arcsec": play, "nudge_arcsec": nudge}
    for side, sign in (("ccw", +1.0), ("cw", -1.0)):
        inter = rotate_z(fs, sign * (play + nudge) * ARCSEC) ^ cs
        proof[f"depth_{side}_mm"] = overlap_depth(inter)
        proof[f"volume_{side}_mm3"] = float(inter.volume())
        if proof[f"depth_{side}_mm"] <= tol:
            reasons.append(
                f"turned {play + nudge:.1f} arcsec {side} (its play {play:.1f} arcsec and a nudge), the "
                f"mounted FS does not meet the CS deeper than {tol * 1000:.1f} µm: the teeth are not engaged"
            )
    out["engagement"] = proof
    out["passed"] = not reasons
    out["reason"] = "; ".join(reasons)
    return out
