"""3D verification of the assembled drive in its working state, at discrete WG angles.

The model (see :mod:`hdcad.check.deform3d` for the coning law and the vertex map):

- **CS**: the CAD ring as built, static (the CS frame).
- **FS**: the CAD flexspline (undeformed cup) meshed once with absolute deflection, the cup body
  trimmed away below the WG bearing and the toothed rim (only the rim region can meet the CS or
  the bearing), then deformed per WG angle φ with ``Manifold.warp_batch`` by the vectorised map
  of :class:`~hdcad.check.deform3d.FsVertexMap`: rigid teeth on the deformed pitch curve of the
  local δ(z) (coning), the rim following the neutral-line normal offset.
- **WG**: the cam and the bearing races as hdcad builds them (mounted shape: every outline an
  inward normal offset of r(θ) with the spec's δ, times ``radial_deformation_scale``; no ball
  grooves, balls or cage: they sit between the races and cannot reach the FS or the CS), turned
  by −φ (φ is clockwise).

Checks at each WG angle: the volumes FS∩CS (interference), bearing outer race ∩ FS and
WG (cam, races) ∩ CS. At sections across the face width (:mod:`hdcad.check.sections3d`): the
exact 2D machinery with the section's own δ(z). A 3D contact proof turns the warped FS by its
design-section backlash plus a nudge both ways at a few angles: the overlap must then be > 0.

Choices the model makes:

- The design section comes from ``spec.check.design_section`` (default ``open_end``).
- The coning hinge is the diaphragm's outer face, z_d = 0.
- **Bearing outer race ∩ FS is a press fit, not a failure.** The race carries the FS bore
  line-to-line where their deformations agree; a rigid (prismatic) race against a coned bore
  overlaps over the part of its width, and a WG sized for another δ than the coning law gives at
  the WG plane overlaps by half the difference at the axes. Its volume and radial depth are
  reported as ``press_fit``; a depth above ``press_fit_warning_mm`` at the WG centre plane is a
  warning (the WG and the coning law disagree on δ there), not a failure.
- **Mesh tolerance as a depth.** Two meshes each within ε of their surfaces (ε the absolute mesh
  deflection) show false overlap up to 2ε deep wherever the true surfaces touch — and conjugate
  flanks touch along their whole contact lines, over the whole face width when the tooth is
  coning-compensated, so the false overlap *volume* grows with the contact length (about 1e-3 mm³
  on the paper design at ε = 2 µm) while its *depth* does not. Each connected piece of FS∩CS is a
  thin lens; its depth is estimated as 3·V/A (a lens of depth d, width w and length L has
  V ≈ (2/3)·w·d·L and area ≈ 2·w·L) and the check fails when a piece is deeper than 2ε
  (``depth_tolerance_mm``). Interference shallower than that is below what meshes can resolve;
  the exact section analysis (per-tooth penetration to 1e-5 mm) covers it.
- Failures: FS∩CS deeper than the mesh tolerance at any angle; WG∩CS likewise; at any section a
  tooth penetration / overlap or a tip clearance below ``check.clearance_min``; no contact at the
  design section; less of the face width in contact than ``check.min_contact_face_fraction``; the
  3D contact proof (turning the FS past its backlash by more than the mesh tolerance) finds no
  overlap deeper than the tolerance at a section in contact.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass

import numpy as np

from ..design.drive import DriveDimensions
from ..design.names import TOOTHED_PARTS
from ..theory.coning import SECTIONS, ConingLaw, coning_for, local_curve, section_heights
from ..theory.kinematics import PitchCurve
from ..theory.parameters import ProfileParameters
from ..theory.wave import offset_pitch_curve
from .check2d import ARCSEC
from .deform3d import FsVertexMap
from .manifolds import overlap_depth, rotate_z, slab_manifold, to_manifold, z_extent
from .sections3d import SectionAnalysis, ranges


@dataclass(frozen=True)
class Check3DSettings:
    angles: int = 36
    """WG angles over a full turn."""
    design_section: str = "open_end"
    deflection: float | None = None
    """Absolute mesh deflection [mm] of the toothed parts; None = module/200 (2 µm at m 0.4)."""
    angular_deflection: float = 0.1
    wg_deflection_scale: float = 2.0
    """WG parts are meshed this much coarser (they are smooth and far from the teeth)."""
    coning: bool = True
    z_diaphragm: float = 0.0
    wg_scale: float = 1.0
    """The WG's deformation / the spec's δ (wave_generator.radial_deformation_scale)."""
    fs_body: str = "cup"
    """'cup': the whole CAD flexspline, trimmed; 'band': only its toothed ring (cheaper, same rim).
    Read by whoever builds the meshes; the check trims the cup below the rim and the bearing."""
    wave_generator: bool = True
    depth_tolerance_mm: float | None = None
    """Overlap no deeper than this is numerical contact; None = 2ε with ε the mesh deflection of the
    toothed parts (see the module docstring)."""
    press_fit_warning_mm: float = 1e-3
    clearance_min: float | None = None
    """Smallest allowed FS tip clearance [mm]; None = module/100 (spec.check.clearance_min)."""
    profile_levels: int = 11
    """Sections of the face-width scan."""
    contact_play_arcsec: float = 30.0
    """A section carries load when its play is within this of the designed backlash [arcsec]."""
    min_contact_face_fraction: float = 0.8
    """The check fails when a smaller fraction of the face width carries load."""
    designed_play_each_way_arcsec: float = 0.0
    """The play the teeth are designed with, each way [arcsec of the output] (half the backlash; 0: none)."""
    proof_slab_mm: float = 0.5
    """The 3D contact proof at a named section measures the nudged overlap in a slab this thick."""
    nudge_angles: int = 2
    nudge_arcsec: float = 20.0
    """The 3D contact proof turns the FS by its backlash plus this, or plus twice the depth tolerance
    seen at the CS tip radius if that is more; the overlap must then be deeper than the tolerance."""
    sections_2d: bool = True


def settings_for(spec, angles: int | None = None, **changes) -> Check3DSettings:
    """Settings from a spec's ``check`` and ``wave_generator`` sections (CLI values and ``changes`` override)."""
    check = spec.check
    base = Check3DSettings(
        angles=int(angles or check.angles_3d),
        design_section=check.design_section,
        clearance_min=spec.clearance_min(),
        designed_play_each_way_arcsec=spec.designed_play_arcsec(),
        wg_scale=float(spec.wave_generator.radial_deformation_scale),
        profile_levels=check.face_width_sections,
        contact_play_arcsec=check.contact_play_arcsec,
        min_contact_face_fraction=check.min_contact_face_fraction,
    )
    return dataclasses.replace(base, **changes)


WG_PARTS = ("wave_generator_cam", "bearing_outer_race", "bearing_inner_race")
"""The wave-generator parts that can reach the FS or the CS (balls and cage sit between the races)."""
RETAINER = "wave_generator_retainer"
"""The plate that holds the bearing on the cam (checked with the WG when the design has one)."""
CAM_PARTS = ("wave_generator_cam", RETAINER)
"""The solid WG parts inside the FS that must not touch it (the outer race presses into it by design)."""


def coning_law(params: ProfileParameters, dims: DriveDimensions, settings: Check3DSettings) -> ConingLaw:
    """The coning law δ(z) of the check (design section, WG scale and on/off from the settings)."""
    return coning_for(
        params.radial_deformation,
        dims.z_rim,
        dims.z_open,
        settings.design_section,
        settings.wg_scale,
        settings.coning,
        settings.z_diaphragm,
    )


def mesh_deflections(params: ProfileParameters, settings: Check3DSettings, retainer: bool = False) -> dict[str, float]:
    """The absolute mesh deflection [mm] the check wants for each part it reads (``retainer``: the
    design has a retaining plate on the cam)."""
    lin = settings.deflection if settings.deflection is not None else params.module / 200.0
    out = {name: lin for name in TOOTHED_PARTS}
    if settings.wave_generator:
        out.update({name: lin * settings.wg_deflection_scale for name in WG_PARTS + ((RETAINER,) if retainer else ())})
    return out


class Assembly3D:
    """The meshes of the assembled drive and their working state at any WG angle.

    Args:
        design: the drive (``params``, ``fs``, ``cs``, ``dimensions``; e.g. a
            :class:`hdcad.pipeline.DriveDesign`).
        meshes: part name → (V, F), the undeformed parts as meshed by the CAD layer at
            :func:`mesh_deflections` (at least the flexspline and the circular spline; the WG parts
            when ``settings.wave_generator``); other parts are ignored.
        settings: :class:`Check3DSettings`.
    """

    def __init__(
        self, design, meshes: dict[str, tuple[np.ndarray, np.ndarray]], settings: Check3DSettings = Check3DSettings()
    ):
        self.design, self.settings = design, settings
        params = self.params = design.params
        dims = self.dims = design.dimensions
        cup = dims.cup
        self.z_open, self.z_rim, self.z_wg = dims.z_open, dims.z_rim, dims.z_wave_generator
        self.heights = section_heights(self.z_rim, self.z_open)
        self.coning = coning_law(params, dims, settings)
        self.face_width = cup.face_width
        self.seconds: dict[str, float] = {}
        lin = mesh_deflections(params, settings)["flexspline"]
        self.deflection = lin
        self.depth_tolerance = settings.depth_tolerance_mm if settings.depth_tolerance_mm is not None else 2.0 * lin
        wg_parts = WG_PARTS + ((RETAINER,) if RETAINER in meshes else ())
        wanted = TOOTHED_PARTS + (wg_parts if settings.wave_generator else ())
        missing = [name for name in wanted if name not in meshes]
        if missing:
            raise ValueError(f"the 3D check needs the meshes of {', '.join(missing)}")
        meshes = {name: meshes[name] for name in wanted}
        self.meshes = meshes
        """{part: (V, F)} of the undeformed parts as meshed (for mesh checks)."""
        self.triangles = {name: int(F.shape[0]) for name, (V, F) in meshes.items()}
        t0 = time.perf_counter()
        self.cs = to_manifold(*meshes["circular_spline"], "circular spline")
        fs = to_manifold(*meshes["flexspline"], "flexspline")
        z_lo = self.z_rim
        if "bearing_outer_race" in meshes:  # down to the cam's shoulder below the bearing
            z_lo = min(z_lo, self.z_wg - 0.5 * dims.bearing.width - dims.wave_generator.shoulder_width)
        z_cut = z_lo - 0.5
        if z_cut > 0.0:
            fs = fs.trim_by_plane((0.0, 0.0, 1.0), z_cut)
        self.fs0 = fs
        self.fs_z_min = float(fs.bounding_box()[2])
        """The lowest z of the FS body the check models [mm] (what lies below it is not checked)."""
        fs_mesh = fs.to_mesh64()
        self.triangles["flexspline_trimmed"] = int(np.asarray(fs_mesh.tri_verts).shape[0])
        self._fs_vertices = np.asarray(fs_mesh.vert_properties)[:, :3].astype(float)
        self._root_radius = design.fs_root_radius()
        self.fs_map = FsVertexMap(params, self.coning, self._root_radius, self._fs_vertices)
        self.wg = {
            name: to_manifold(V, F, name.replace("_", " ")) for name, (V, F) in meshes.items() if name in wg_parts
        }
        # WG ∩ CS is zero by radii when every WG vertex is inside the CS's innermost vertex
        r_wg = max(
            (float(np.hypot(V[:, 0], V[:, 1]).max()) for name, (V, F) in meshes.items() if name in wg_parts),
            default=0.0,
        )
        V_cs = meshes["circular_spline"][0]
        self.wg_cs_radial_gap = float(np.hypot(V_cs[:, 0], V_cs[:, 1]).min()) - r_wg
        self._wg_inside_cs = self.wg_cs_radial_gap > 0.0
        self.seconds["prepare"] = time.perf_counter() - t0

    @property
    def wg_curve(self) -> PitchCurve:
        """The pitch curve the WG is built on: δ of the coning law at the WG centre plane (so the
        design section gets the spec's δ × radial_deformation_scale), as ``hdcad build`` builds it."""
        return local_curve(self.params, float(self.coning.delta_at(self.z_wg)))

    # ---- working state ----
    def fs_at(self, phi: float, rotation: float = 0.0):
        """The warped FS at WG angle φ [rad], turned rigidly by ``rotation`` [rad] (CCW) about Z."""

        def warp(V):
            if V.shape != self._fs_vertices.shape or not np.array_equal(V, self._fs_vertices):
                self._fs_vertices = np.array(V, dtype=float)  # manifold3d reordered: map these
                self.fs_map = FsVertexMap(self.params, self.coning, self._root_radius, self._fs_vertices)
            return self.fs_map(phi)

        fs = self.fs0.warp_batch(warp)
        return rotate_z(fs, rotation) if rotation else fs

    def wg_at(self, phi: float) -> dict:
        return {name: rotate_z(m, -phi) for name, m in self.wg.items()}

    # ---- press fit of the bearing outer race in the FS bore (analytic, WG frame) ----
    def press_fit_depth(self, levels: int = 9) -> dict:
        """Radial overlap of the race's outer surface and the FS bore across the bearing width [mm]."""
        dims = self.dims
        base = dims.bearing.offsets(self.params.fs_pitch_diameter, dims.bearing.outer_diameter)["outer_race_outer"]
        theta = np.linspace(0.0, 2 * math.pi, 2881)
        race = offset_pitch_curve(self.wg_curve, base, theta)
        a_race = np.unwrap(np.arctan2(-race[:, 0], race[:, 1]))
        r_race = np.hypot(race[:, 0], race[:, 1])
        zs = np.linspace(self.z_wg - 0.5 * dims.bearing.width, self.z_wg + 0.5 * dims.bearing.width, levels)
        depth = []
        for z in zs:
            bore = offset_pitch_curve(local_curve(self.params, float(self.coning.delta_at(z))), base, theta)
            a_b = np.unwrap(np.arctan2(-bore[:, 0], bore[:, 1]))
            r_b = np.interp(a_race, a_b, np.hypot(bore[:, 0], bore[:, 1]), period=2 * math.pi)
            depth.append(float(np.max(r_race - r_b)))
        centre = depth[levels // 2]
        return {
            "z_mm": [float(z) for z in zs],
            "depth_mm": depth,
            "max_depth_mm": max(max(depth), 0.0),
            "depth_at_wg_centre_mm": centre,
        }

    # ---- the check ----
    def run(self, sections: SectionAnalysis | None = None) -> dict:
        s = self.settings
        phis = np.linspace(0.0, 2 * math.pi, s.angles, endpoint=False)
        n = s.angles
        fs_cs, fs_cs_depth, race_fs = np.zeros(n), np.zeros(n), np.zeros(n)
        self.cam_fs, self.cam_fs_depth = np.zeros(n), np.zeros(n)
        wg_cs, wg_cs_depth = np.zeros(n), np.zeros(n)
        fs_cs_z: list = [None] * n
        t0 = time.perf_counter()
        for j, phi in enumerate(phis):
            fs = self.fs_at(phi)
            inter = fs ^ self.cs
            fs_cs[j] = inter.volume()
            fs_cs_depth[j] = overlap_depth(inter)
            if fs_cs_depth[j] > self.depth_tolerance:
                fs_cs_z[j] = z_extent(inter)
            if self.wg:
                wg = self.wg_at(phi)
                race_fs[j] = (wg["bearing_outer_race"] ^ fs).volume()
                touching = [wg[name] ^ fs for name in CAM_PARTS if name in wg]
                self.cam_fs[j] = sum(t.volume() for t in touching)
                self.cam_fs_depth[j] = max((overlap_depth(t) for t in touching), default=0.0)
                if not self._wg_inside_cs:
                    pieces = [m ^ self.cs for m in wg.values()]
                    wg_cs[j] = sum(p.volume() for p in pieces)
                    wg_cs_depth[j] = max(overlap_depth(p) for p in pieces)
        self.seconds["angles"] = time.perf_counter() - t0
        design = None
        section_rows, profile = {}, []
        if sections is not None:
            t0 = time.perf_counter()
            for name in SECTIONS:
                row = sections.full(name, self.heights[name])
                row["state"] = sections.state(row)
                row["design"] = name == s.design_section
                section_rows[name] = row
            design = section_rows[s.design_section]
            zs = np.linspace(self.z_rim, self.z_open, max(s.profile_levels, 2))
            for z in zs:
                row = sections.scan(float(z))
                row["state"] = sections.state(row)
                profile.append(row)
            self.contact_face_fraction = sections.face_fraction(profile)
            self.seconds["sections_2d"] = time.perf_counter() - t0
        nudges = self._nudges(phis, section_rows, fs_cs) if design is not None else []
        press = self.press_fit_depth() if self.wg else None
        return self._report(
            phis, fs_cs, fs_cs_depth, fs_cs_z, race_fs, wg_cs, wg_cs_depth, section_rows, profile, nudges, press
        )

    @property
    def nudge_arcsec(self) -> float:
        """How far past its backlash the 3D contact proof turns the FS [arcsec]."""
        r_tip = self.design.cs.boundary_radius[0]
        return max(self.settings.nudge_arcsec, 2.0 * self.depth_tolerance / r_tip / ARCSEC)

    def _nudges(self, phis, sections, fs_cs) -> list[dict]:
        """Turn the FS past each named section's backlash both ways: the overlap with the CS in a slab
        at that section must then be deeper than the mesh tolerance (contact proved there, in 3D)."""
        s = self.settings
        out = []
        for j in np.linspace(0, len(phis) - 1, min(s.nudge_angles, len(phis))).astype(int):
            for name, row in sections.items():
                ccw, cw = row["backlash_arcsec"][j] if row.get("backlash_arcsec") else (None, None)
                z = float(np.clip(row["z_mm"], self.z_rim + 0.5 * s.proof_slab_mm, self.z_open - 0.5 * s.proof_slab_mm))
                slab = slab_manifold(self.cs, z - 0.5 * s.proof_slab_mm, z + 0.5 * s.proof_slab_mm)
                rec = {
                    "wg_angle_deg": math.degrees(phis[j]),
                    "section": name,
                    "z_mm": z,
                    "nudge_arcsec": self.nudge_arcsec,
                    "needed_depth_mm": self.depth_tolerance,
                }
                for side, play, sign in (("ccw", ccw, +1), ("cw", cw, -1)):
                    if play is None:
                        rec[f"overlap_{side}_mm3"] = rec[f"depth_{side}_mm"] = None
                        continue
                    turn = sign * (max(play, 0.0) + self.nudge_arcsec) * ARCSEC
                    inter = self.fs_at(phis[j], turn) ^ slab
                    rec[f"overlap_{side}_mm3"] = float(inter.volume())
                    rec[f"depth_{side}_mm"] = overlap_depth(inter)
                out.append(rec)
        return out

    def _report(
        self, phis, fs_cs, fs_cs_depth, fs_cs_z, race_fs, wg_cs, wg_cs_depth, sections, profile, nudges, press
    ) -> dict:
        s = self.settings
        tol = self.depth_tolerance
        reasons, warnings = [], []
        deg = [math.degrees(p) for p in phis]
        if fs_cs_depth.max() > tol:
            j = int(fs_cs_depth.argmax())
            z0, z1 = fs_cs_z[j] or (float("nan"), float("nan"))
            reasons.append(
                f"3D: the FS interferes with the CS: {fs_cs[j]:.4g} mm³, "
                f"{fs_cs_depth[j] * 1000:.1f} µm deep "
                f"(mesh tolerance {tol * 1000:.1f} µm) at WG angle {deg[j]:.1f}° "
                f"(z {z0:.2f}..{z1:.2f} mm; rim {self.z_rim:.2f}..{self.z_open:.2f} mm)"
            )
        if self.wg and wg_cs_depth.max() > tol:
            j = int(wg_cs_depth.argmax())
            reasons.append(f"3D: the wave generator meets the CS: {wg_cs[j]:.4g} mm³ at WG angle {deg[j]:.1f}°")
        if self.wg and self.cam_fs_depth.max() > tol:
            j = int(self.cam_fs_depth.argmax())
            reasons.append(
                f"3D: the cam or its retaining plate meets the FS: {self.cam_fs[j]:.4g} mm³, "
                f"{self.cam_fs_depth[j] * 1000:.1f} µm deep at WG angle {deg[j]:.1f}°"
            )
        for name, row in sections.items():
            where = (
                f"at the {name.replace('_', ' ')} section "
                f"(z = {row['z_mm']:.2f} mm, δ(z) = {row['delta_mm']:.4f} mm, "
                f"design section {s.design_section})"
            )
            coning = "" if row["design"] else ": coning moves the mesh away from the design section"
            if row["state"] == "interferes":
                reasons.append(
                    f"{where}: the FS interferes with the CS "
                    f"(penetration {row['penetration_mm'] * 1000:.2f} µm, "
                    f"overlap {row['max_overlap_area_mm2']:.4g} mm²){coning}"
                )
            elif row["state"] == "tight":
                # lowering the tip radially by Δ opens the tip corner's distance to the CS flank by
                # only a part of Δ (about 0.3 Δ on the paper design): four times the deficit, whole µm
                deficit = self._clearance_min() - row["tip_clearance_mm"]
                raise_by = max(math.ceil(4000.0 * deficit - 1e-9), 1) / 1000.0
                reasons.append(
                    f"{where}: too little clearance: the FS tip clears the CS by "
                    f"{row['tip_clearance_mm'] * 1000:.2f} µm < "
                    f"{self._clearance_min() * 1000:.2f} µm{coning}; raise flexspline.tip_margin by "
                    f"{raise_by:.3f} mm (or lower check.clearance_min)"
                )
            elif row["state"] == "no_contact" and row["design"]:
                reasons.append(
                    f"{where}: the FS makes no contact "
                    f"(play {min(row['max_backlash_arcsec'], 1e9):.1f} arcsec "
                    f"> {s.designed_play_each_way_arcsec + s.contact_play_arcsec:g} arcsec)"
                )
        if sections:
            fraction = self.contact_face_fraction
            if fraction < s.min_contact_face_fraction:
                loaded = ranges([r["z_mm"] for r in profile], [r["state"] == "ok" for r in profile])
                where = ", ".join(f"z {a:.2f}..{b:.2f} mm" for a, b in loaded) or "nowhere"
                fix = (
                    "set flexspline.coning_compensation: conjugate (each section designed for its own δ(z))"
                    if not self.compensated
                    else "check the coning law and the design section"
                )
                reasons.append(
                    f"only {fraction:.0%} of the face width carries load (play within "
                    f"{s.contact_play_arcsec:g} arcsec: {where}) < check.min_contact_face_fraction "
                    f"{s.min_contact_face_fraction:g}: the cup cones, so a straight tooth touches at one "
                    f"end only; {fix}"
                )
            if fs_cs_depth.max() <= tol:
                unproven = sorted(
                    {
                        r["section"]
                        for r in nudges
                        if sections[r["section"]]["state"] == "ok"
                        and any(
                            v is not None and v <= r["needed_depth_mm"] for k, v in r.items() if k.startswith("depth_")
                        )
                    }
                )
                if unproven:
                    reasons.append(
                        f"3D: turning the FS past its backlash made no overlap at the "
                        f"{', '.join(n.replace('_', ' ') for n in unproven)} section(s) "
                        "(contact not proven in 3D)"
                    )
        if press is not None and abs(press["depth_at_wg_centre_mm"]) > s.press_fit_warning_mm:
            d_wg = float(self.coning.delta_at(self.z_wg))
            warnings.append(
                f"the WG is built for δ = {self.settings.wg_scale * self.params.radial_deformation:.4f} mm "
                f"but the coning law "
                f"(design section {s.design_section}) gives δ(z_WG = {self.z_wg:.2f} mm) = {d_wg:.4f} mm: the bearing "
                f"presses the FS bore {press['depth_at_wg_centre_mm'] * 1000:.1f} µm at its centre plane"
            )
        states = [r["state"] for r in profile]
        zs = [r["z_mm"] for r in profile]
        along = {state: ranges(zs, [x == state for x in states]) for state in ("interferes", "tight", "no_contact")}
        for name, row in sections.items():
            if row["state"] == "no_contact" and not row["design"]:
                warnings.append(
                    f"the teeth lose contact at the {name.replace('_', ' ')} section "
                    f"(δ(z) = {row['delta_mm']:.4f} mm, "
                    f"play {min(row['max_backlash_arcsec'], 1e9):.1f} arcsec)"
                )
        for row in sections.values():  # keep the report short: per-angle lists only for the design section
            if not row["design"]:
                row.pop("overlap_area_mm2", None)
                row.pop("backlash_arcsec", None)
        max_fs_cs = float(fs_cs.max())
        summary = {
            "angles": s.angles,
            "design_section": s.design_section,
            "design_section_z_mm": self.heights[s.design_section],
            "coning": s.coning,
            "delta_at_sections_mm": {k: float(self.coning.delta_at(z)) for k, z in self.heights.items()},
            "wg_deformation_scale": s.wg_scale,
            "depth_tolerance_mm": tol,
            "max_fs_cs_depth_mm": float(fs_cs_depth.max()),
            "mesh_deflection_mm": self.deflection,
            "fs_model_z_min_mm": self.fs_z_min,
            "clearance_min_mm": self._clearance_min(),
            "max_fs_cs_volume_mm3": max_fs_cs,
            "max_wg_cs_volume_mm3": float(wg_cs.max()) if self.wg else None,
            "max_cam_fs_volume_mm3": float(self.cam_fs.max()) if self.wg else None,
            "max_wg_cs_depth_mm": float(wg_cs_depth.max()) if self.wg else None,
            "wg_cs_radial_gap_mm": self.wg_cs_radial_gap if self.wg else None,
            "press_fit": None
            if press is None
            else {
                "max_volume_mm3": float(race_fs.max()),
                "max_depth_mm": press["max_depth_mm"],
                "depth_at_wg_centre_mm": press["depth_at_wg_centre_mm"],
            },
            "sections": {
                k: {key: v for key, v in row.items() if key not in ("overlap_area_mm2", "backlash_arcsec")}
                for k, row in sections.items()
            },
            "along_face_width": along,
            "compensated": self.compensated,
            "contact_face_fraction": self.contact_face_fraction if sections else None,
            "min_contact_face_fraction": s.min_contact_face_fraction,
            "contact_play_arcsec": s.contact_play_arcsec,
            "designed_backlash_arcsec": 2.0 * s.designed_play_each_way_arcsec,
            "designed_play_each_way_arcsec": s.designed_play_each_way_arcsec,
            "max_play_along_face_arcsec": max((r["max_backlash_arcsec"] for r in profile), default=None),
            "face_width_profile": [
                {
                    k: r[k]
                    for k in ("z_mm", "delta_mm", "penetration_mm", "tip_clearance_mm", "max_backlash_arcsec", "state")
                }
                for r in profile
            ],
            "triangles": self.triangles,
            "seconds": dict(self.seconds),
            "warnings": warnings,
            "passed": not reasons,
            "reason": "; ".join(reasons) if reasons else None,
        }
        return {
            "wg_angle_deg": deg,
            "fs_cs_volume_mm3": [float(v) for v in fs_cs],
            "fs_cs_depth_mm": [float(v) for v in fs_cs_depth],
            "race_fs_volume_mm3": [float(v) for v in race_fs] if self.wg else None,
            "wg_cs_volume_mm3": [float(v) for v in wg_cs] if self.wg else None,
            "sections": sections,
            "face_width_profile": profile,
            "nudge": nudges,
            "summary": summary,
        }

    @property
    def compensated(self) -> bool:
        return getattr(self.design, "fs_sections", None) is not None

    def _clearance_min(self) -> float:
        return self.settings.clearance_min if self.settings.clearance_min is not None else self.params.module / 100.0


def run_check_3d(asm: Assembly3D) -> dict:
    """The 3D check and the section checks of an assembly; the report (see :class:`Assembly3D`)."""
    t0 = time.perf_counter()
    settings, design = asm.settings, asm.design
    clearance = settings.clearance_min if settings.clearance_min is not None else design.params.module / 100.0
    sections = (
        SectionAnalysis(
            design,
            asm.coning,
            settings.angles,
            clearance,
            settings.contact_play_arcsec,
            settings.designed_play_each_way_arcsec,
        )
        if settings.sections_2d
        else None
    )
    report = asm.run(sections)
    report["summary"]["seconds"]["total"] = time.perf_counter() - t0 + asm.seconds.get("prepare", 0.0)
    return report
