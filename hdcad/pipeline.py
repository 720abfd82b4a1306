"""The stages of hdcad, one function each: spec → :class:`DriveDesign` → checks, solids, files.

:func:`design_drive` computes everything the math says about a drive once (the conjugate flanks,
the whole teeth, the part dimensions, the wave generator's pitch curve, the summary and its
warnings) into one frozen :class:`DriveDesign`; every later stage takes it. The CLI and the batch
runner call these functions directly. Each stage imports its layer lazily, so that ``hdcad
profile`` never loads build123d and a check never builds what a build already built.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from .design.drive import DriveDimensions, drive_dimensions
from .design.kit import KitDimensions
from .design.materials import (
    CIRCULAR_SPLINE_MATERIAL,
    FLEXSPLINE_MATERIAL,
    PRINTED_MATERIAL,
    WAVE_GENERATOR_MATERIAL,
    Material,
    material,
)
from .design.process import ProcessLimits, process_limits
from .design.rating import RatingSettings, choose_joint, gear_torque_nm, rating_inputs, tooth_facts
from .design.strength import rate_drive
from .errors import SpecError
from .spec import DriveSpec, load_spec
from .theory.clearance import with_flank_clearance
from .theory.compensation import CompensatedFlexsplineTooth, SectionChainError, compensated_tooth
from .theory.coning import ConingLaw, coning_for, local_curve
from .theory.conjugate import ConjugateFlank, solve_flanks
from .theory.design import design_summary, tooth_warnings
from .theory.errors import NoConjugateFlankError
from .theory.kinematics import PitchCurve
from .theory.outline import PitchOutline
from .theory.parameters import ProfileParameters
from .theory.tooth import CsTooth, FsTooth, cs_tooth, fs_tooth, involute_fs_tooth

if TYPE_CHECKING:  # only for annotations: the CAD layer is imported when a stage needs it
    from .cad.assembly import BuiltDrive

Mesh = tuple[Any, Any]
"""(V (n, 3) float64 mm, F (m, 3) int64): a merged, outward-oriented triangle mesh."""


@dataclass(frozen=True)
class DriveDesign:
    """Everything the math says about one drive, computed once (mm, radians inside).

    Attributes:
        spec: the validated spec; source: where it came from (a path or the embedded default).
        params: the profile parameters of the theory.
        flanks: the left and right conjugate FS flanks (solver output, tooth frame).
        curve: the deformed pitch curve of the design section (the spec's δ).
        fs, cs: the whole FS tooth and CS tooth space (labelled outlines).
        dimensions: every part's dimensions, fitted to each other.
        coning: δ(z) along the cup axis (the design section gets the spec's δ).
        summary: the design summary (JSON-ready; Table 1 numbers, contact, tooth facts).
        warnings: plain sentences about what a designer should look at.
    """

    spec: DriveSpec
    source: str
    params: ProfileParameters
    flanks: tuple[ConjugateFlank, ConjugateFlank]
    curve: PitchCurve
    fs: FsTooth
    cs: CsTooth
    dimensions: DriveDimensions
    coning: ConingLaw
    summary: dict = field(repr=False)
    warnings: tuple[str, ...] = ()
    fs_sections: CompensatedFlexsplineTooth | None = field(default=None, repr=False)
    """The coning-compensated tooth (one per design section along the face width), or None for a
    straight tooth (``fs`` along the whole face width)."""
    kit: KitDimensions | None = field(default=None, repr=False)
    """The printable kit that drives a printed drive (motor mount, coupling, output flange, housing)."""
    _thinned: dict = field(default_factory=dict, repr=False, compare=False)

    @property
    def name(self) -> str:
        return self.spec.name

    @cached_property
    def wg_curve(self) -> PitchCurve:
        """The pitch curve the cam and bearing are built on: the coning law's δ at the WG centre plane."""
        return local_curve(self.params, self.dimensions.wg_radial_deformation)

    def fs_tooth_at(self, z: float) -> FsTooth:
        """The FS tooth of the transverse section at z [mm] (designed for that section when compensated,
        with the print's flank clearance)."""
        if self.fs_sections is None:
            return self.fs
        z = float(z)
        if z not in self._thinned:
            self._thinned[z] = _thinned(self.fs_sections.tooth_at(z), self.spec, self.params)
        return self._thinned[z]

    def fs_root_radius(self):
        """The FS root radius: a number, or (z levels, radii) [mm] when it changes along the face width."""
        if self.fs_sections is None:
            return 0.5 * self.fs.outline.facts["fs_root_diameter"]
        zs = self.fs_sections.z_levels
        return zs, self.fs_sections.root_radius_at(zs)

    def fs_section_outlines(self) -> list[tuple[float, PitchOutline]] | None:
        """(z, outline) of the design sections the FS rim is lofted through, or None (a prism)."""
        if self.fs_sections is None:
            return None
        return [(sec.z, self.fs_tooth_at(sec.z).outline) for sec in self.fs_sections.sections]

    def summary_dict(self) -> dict:
        """The summary with the name and the warnings, as ``hdcad profile --json`` prints it."""
        return {"name": self.name, **self.summary, "warnings": list(self.warnings)}


def process_of(spec: DriveSpec, part: str) -> ProcessLimits:
    """What the spec's manufacturing process of ``part`` ("flexspline", "circular_spline") can make
    (a printed drive's parts default to fdm with the print's line width)."""
    p = getattr(spec.manufacturing, part)
    printed = spec.print is not None
    process = p.process or ("fdm" if printed else "machined")
    line_width = (
        p.line_width if p.line_width is not None else (spec.print.line_width if spec.print is not None else None)
    )
    return process_limits(
        process,
        spec.module,
        tool_tip_radius=p.tool_tip_radius,
        wire_diameter=p.wire_diameter,
        spark_gap=p.spark_gap,
        line_width=line_width,
    )


def _fillet(given: float | None, limits: ProcessLimits, part: str, source: str) -> float | None:
    """The root fillet to make: the spec's (checked against the process) or the smallest the process makes."""
    if given is None:
        return limits.min_root_fillet if limits.min_root_fillet > 0.0 else None
    if given < limits.min_root_fillet - 1e-12:
        raise SpecError(
            f"{limits.process} cannot make a root fillet smaller than {limits.why}; use at least "
            f"{limits.min_root_fillet:.4f} mm, leave it out to get that, or change manufacturing.{part}",
            key=f"{part}.root_fillet_radius",
            value=given,
            source=source,
        )
    return given


def _teeth(spec: DriveSpec, params: ProfileParameters, left: ConjugateFlank, source: str):
    """The whole FS and CS teeth with the root fillets and tip lands the processes can make.

    Returns (fs, cs, fs_fillet, cs_fillet): the teeth and the fillet radii they were made with
    (None: the tooth generator's rule).
    """
    fs_limits, cs_limits = process_of(spec, "flexspline"), process_of(spec, "circular_spline")
    fs_fillet = _fillet(spec.flexspline.root_fillet_radius, fs_limits, "flexspline", source)
    cs_fillet = _fillet(spec.circular_spline.root_fillet_radius, cs_limits, "circular_spline", source)
    part = "circular_spline"
    try:
        cs = cs_tooth(params, cs_fillet)
        part = "flexspline"
        fs_spec = spec.flexspline
        if fs_spec.tooth_profile == "involute":
            fs = involute_fs_tooth(params)
        else:
            fs = fs_tooth(
                params,
                tip_height=fs_spec.tip_height,
                tip_margin=spec.tip_margin(),
                root_clearance=spec.root_clearance(),
                fillet_radius=fs_fillet,
                cs=cs,
                active=left,
            )
        fs = _thinned(fs, spec, params)
    except NoConjugateFlankError as err:
        fillet = cs_fillet if part == "circular_spline" else fs_fillet
        if fillet is not None and "fillet" in err.reason:
            limits = cs_limits if part == "circular_spline" else fs_limits
            raise SpecError(
                f"{err.reason} (the {limits.process} process needs at least {limits.why})",
                key=f"manufacturing.{part}.process",
                value=limits.process,
                source=source,
            ) from None
        raise SpecError(str(err), source=source) from None
    _check_makeable(spec, fs, cs, fs_limits, cs_limits, source)
    return fs, cs, fs_fillet, cs_fillet


def _thinned(fs: FsTooth, spec: DriveSpec, params: ProfileParameters) -> FsTooth:
    """The FS tooth with the print's flank clearance (designed backlash), or as it is."""
    if spec.print is None or spec.print.flank_clearance == 0.0:
        return fs
    try:
        return with_flank_clearance(fs, spec.print.flank_clearance, params.fs_pitch_diameter)
    except ValueError as err:
        raise SpecError(str(err), key="print.flank_clearance", value=spec.print.flank_clearance) from None


def _check_makeable(
    spec: DriveSpec, fs: FsTooth, cs: CsTooth, fs_limits: ProcessLimits, cs_limits: ProcessLimits, source: str
) -> None:
    """The tip lands and tooth thicknesses the processes need (fdm: a tip land of one line, a tooth of
    two lines at mid-height); a printed drive that misses one is refused with the smallest module
    that would print (the teeth scale with the module)."""
    f, c = fs.outline.facts, cs.outline.facts
    rows = (
        (
            "circular_spline",
            "tip land",
            c["cs_tip_land"],
            cs_limits.min_tip_land,
            cs_limits,
            "circular_spline.tip_diameter (larger: the internal teeth thicken outwards) or profile_shift (smaller)",
        ),
        (
            "circular_spline",
            "tooth thickness at mid-height",
            c.get("cs_tooth_thickness_mid_height"),
            cs_limits.min_tooth_thickness,
            cs_limits,
            "the module",
        ),
        (
            "flexspline",
            "tip land",
            f.get("fs_tooth_thickness_tip"),
            fs_limits.min_tip_land,
            fs_limits,
            "flexspline.tip_margin (larger: a lower tip is thicker) or the module",
        ),
        (
            "flexspline",
            "tooth thickness at mid-height",
            f.get("fs_tooth_thickness_mid_height"),
            fs_limits.min_tooth_thickness,
            fs_limits,
            "the module",
        ),
    )
    short = [
        (part, what, have, need, limits, fix)
        for part, what, have, need, limits, fix in rows
        if have is not None and need > 0.0 and have < need - 1e-12
    ]
    if not short:
        return
    part, what, have, need, limits, fix = short[0]
    rule = limits.tip_why if what == "tip land" else limits.why
    if limits.process == "fdm":
        scale = max(n / h for _, _, h, n, _, _ in short)
        smallest = math.ceil(spec.module * scale / 0.05) * 0.05
        raise SpecError(
            f"does not print with {limits.why}: the {part.replace('_', ' ')} {what} is {have:.3f} mm, less than "
            f"{need:.3f} mm"
            + "".join(
                f"; the {p.replace('_', ' ')} {w} is {h:.3f} mm (needs {n:.3f})" for p, w, h, n, _, _ in short[1:]
            )
            + f"; the smallest module that prints is about {smallest:.2f} mm (every tooth length scales with it)",
            key="module",
            value=spec.module,
            source=source,
        )
    raise SpecError(
        f"the {part.replace('_', ' ')} {what} {have:.4f} mm is thinner than {limits.process} makes (at least "
        f"{need:.4f} mm: {rule}); change {fix}",
        key=f"manufacturing.{part}.process",
        value=limits.process,
        source=source,
    )


def design_drive(
    spec_path: str | Path | None = None, *, spec: DriveSpec | None = None, source: str = ""
) -> DriveDesign:
    """Load (or take) a spec and compute its design: flanks, teeth, dimensions, summary, warnings.

    Raises:
        SpecError: invalid spec, no conjugate flank, no whole tooth, or parts that do not fit (the
            reason names what to change).
    """
    if spec is None:
        spec, source = load_spec(spec_path)
    params = spec.profile_parameters()
    try:
        flanks = solve_flanks(params)
    except NoConjugateFlankError as err:
        raise SpecError(
            f"{err} (now deformation.deviation_coefficient = {params.deviation_coefficient}, "
            f"circular_spline.eccentric_distance = {params.eccentric_distance})",
            source=source,
        ) from None
    fs, cs, fs_fillet, cs_fillet = _teeth(spec, params, flanks[0], source)
    try:
        dims = drive_dimensions(
            params, fs.outline.facts["fs_root_diameter"], 2.0 * params.cs_root_radius, **spec.dimension_options()
        )
    except SpecError as err:
        raise SpecError(err.reason, key=err.key, value=err.value, source=source) from None
    coning = coning_for(
        params.radial_deformation,
        dims.z_rim,
        dims.z_open,
        spec.check.design_section,
        spec.wave_generator.radial_deformation_scale,
    )
    sections = _compensated(spec, params, coning, dims, source, fs_fillet, cs_fillet)
    summary = design_summary(params, flanks, fs, cs)
    if sections is not None:
        summary["coning_compensation"] = compensation_summary(sections)
    dims, rating = _rated(spec, params, flanks[0], fs, cs, coning, dims, sections, source)
    summary["strength"] = rating.to_dict()
    kit = _kit(spec, dims, source)
    warnings = tuple(tooth_warnings(params, summary)) + rating.warnings
    return DriveDesign(
        spec, source, params, flanks, PitchCurve(params), fs, cs, dims, coning, summary, warnings, sections, kit
    )


def _kit(spec: DriveSpec, dims: DriveDimensions, source: str) -> KitDimensions | None:
    """The kit of a printed drive (None when the drive is machined or the spec turns the kit off)."""
    if spec.print is None or not spec.print.kit:
        return None
    try:
        return KitDimensions.default_for(
            dims, motor=spec.print.motor, line_width=spec.print.line_width, xy_compensation=spec.print.xy_compensation
        )
    except SpecError as err:
        raise SpecError(err.reason, key=err.key, value=err.value, source=source) from None


def part_material(spec: DriveSpec, part: str) -> Material:
    """The material of ``part`` (flexspline, circular_spline, wave_generator): the spec's, else the
    default: steels for a machined drive, PETG for a printed one."""
    name = getattr(spec.materials, part)
    if name is None:
        defaults = {
            "flexspline": FLEXSPLINE_MATERIAL,
            "circular_spline": CIRCULAR_SPLINE_MATERIAL,
            "wave_generator": WAVE_GENERATOR_MATERIAL,
        }
        name = PRINTED_MATERIAL if spec.print is not None else defaults[part]
    return material(name)


def rating_settings(spec: DriveSpec) -> RatingSettings:
    """The spec's materials and rating section as the rating's settings."""
    r = spec.rating
    return RatingSettings(
        part_material(spec, "flexspline"),
        part_material(spec, "circular_spline"),
        r.fatigue_safety,
        r.ratcheting_safety,
        r.slip_safety,
        r.bolt_property_class,
        r.joint_friction_coefficient,
    )


def _loaded_face_fraction(params, coning, dims, fs, cs, sections) -> float:
    """The part of the face width whose sections mesh within the contact play (1 when compensated)."""
    if sections is not None:
        return 1.0
    from .theory.compensation import contact_face_fraction, section_meshing

    zs = np.linspace(dims.z_rim, dims.z_open, 5)
    play = [section_meshing(local_curve(params, float(coning.delta_at(z))), fs, cs).play_arcsec for z in zs]
    return contact_face_fraction(zs, play, 30.0)


def _rated(spec, params, left, fs, cs, coning, dims, sections, source):
    """The strength rating, with a bolt joint that carries less than the teeth (the smaller of the
    flank-pressure and ratcheting limits) sized up for it, unless the spec sets its bolts."""
    settings = rating_settings(spec)
    teeth = [s.tooth for s in sections.sections] if sections is not None else [fs]
    z_levels = list(sections.z_levels) if sections is not None else [dims.z_open]
    facts = tooth_facts(params, left, teeth, params.cs_tip_radius, coning, z_levels)
    fraction = _loaded_face_fraction(params, coning, dims, fs, cs, sections)

    def rate(d):
        return rate_drive(rating_inputs(params, d.cup, d.ring, coning, facts, settings, fraction))

    rating = rate(dims)
    if not spec.rating.size_joints:
        return dims, rating
    torque = gear_torque_nm(rating)
    over = spec.part_overrides()
    joint_keys = ("bolt_count", "bolt_circle_diameter", "bolt_hole_diameter")
    changes: dict[str, dict] = {"cup": {}, "ring": {}}
    # the rules' joints stay where they carry the teeth's torque; weaker ones are sized up
    if rating.limits_nm["output_joint"] < torque and not any(k in over["cup"] for k in joint_keys):
        choice = choose_joint(torque, dims.cup.bore_diameter, dims.cup.hub_diameter, settings)
        if choice is not None:
            changes["cup"] = {
                "bolt_count": choice.count,
                "bolt_circle_diameter": choice.bolt_circle_diameter,
                "bolt_hole_diameter": choice.hole_diameter,
            }
    if rating.limits_nm["cs_joint"] < torque and not any(k in over["ring"] for k in joint_keys):
        # the CS carries the output torque plus the input torque: T·Zr/Zf
        cs_torque = torque * params.cs_tooth_count / params.fs_tooth_count
        ring = dims.ring
        choice = choose_joint(cs_torque, ring.root_diameter + 1.0, ring.outer_diameter - 2.0 * ring.chamfer, settings)
        if choice is not None:
            changes["ring"] = {
                "bolt_count": choice.count,
                "bolt_circle_diameter": choice.bolt_circle_diameter,
                "bolt_hole_diameter": choice.hole_diameter,
            }
    if not (changes["cup"] or changes["ring"]):
        return dims, rating
    merged = {key: {**value, **changes.get(key, {})} for key, value in over.items()}
    try:
        sized = drive_dimensions(
            params,
            fs.outline.facts["fs_root_diameter"],
            2.0 * params.cs_root_radius,
            **{**spec.dimension_options(), "overrides": merged},
        )
    except SpecError:  # the sized joint does not fit the part: keep the rule's (the rating warns)
        return dims, rating
    return sized, rate(sized)


def _compensated(
    spec: DriveSpec,
    params: ProfileParameters,
    coning: ConingLaw,
    dims: DriveDimensions,
    source: str,
    fs_fillet: float | None,
    cs_fillet: float | None,
) -> CompensatedFlexsplineTooth | None:
    fs = spec.flexspline
    if fs.compensation == "none":
        return None
    try:
        return compensated_tooth(
            params,
            coning,
            dims.z_rim,
            dims.z_open,
            sections=fs.compensation_sections,
            tip_margin=spec.tip_margin(),
            root_clearance=spec.root_clearance(),
            fillet_radius=fs_fillet,
            cs_fillet_radius=cs_fillet,
        )
    except (NoConjugateFlankError, SectionChainError) as err:
        raise SpecError(
            f"the coning-compensated tooth cannot be made: {err}",
            key="flexspline.coning_compensation",
            value="conjugate",
            source=source,
        ) from None


def compensation_summary(sections: CompensatedFlexsplineTooth) -> dict:
    """Per design section: z, δ(z), λ(z), how it was solved, tip height, play, penetration, tip clearance."""
    return {
        "sections": [
            {
                "z_mm": s.z,
                "delta_mm": s.delta,
                "deviation_coefficient": s.deviation_coefficient,
                "method": s.method,
                "radial_shift_mm": s.radial_shift,
                "tip_height_mm": s.tip_height,
                "root_diameter_mm": s.tooth.outline.facts["fs_root_diameter"],
                "play_arcsec": s.play_arcsec,
                "penetration_mm": s.penetration_mm,
                "tip_clearance_mm": s.tip_clearance_mm,
                "note": s.note,
            }
            for s in sections.sections
        ],
    }


# ---- the 2D meshing check ----


def check_2d(design: DriveDesign, angles: int | None = None) -> dict:
    """The 2D meshing check over the WG cycle (overlap, clearance, backlash, contact proof).

    A printed drive is judged with its designed play: contact is lost when the play exceeds it by
    more than the check's margin, and the summary reports the designed and the measured backlash.
    """
    from .check.check2d import ARCSEC, CheckSettings, MeshingCheck2D

    n = angles or design.spec.check.angles
    depth = 0.5 * design.params.fs_pitch_diameter - 0.5 * design.dimensions.cup.inner_diameter
    designed = design.spec.designed_play_arcsec()
    settings = CheckSettings(
        angles=int(n), bore_depth=depth, max_backlash_arcsec=designed + CheckSettings.max_backlash_arcsec
    )
    report = MeshingCheck2D(design.curve, design.fs, design.cs, settings).run()
    s = report["summary"]
    total = [a + b for a, b in (row for row in report["backlash_arcsec"] if None not in row)]
    r_pitch = 0.5 * design.params.fs_pitch_diameter
    s["designed_backlash_arcsec"] = 2.0 * designed  # both ways: the total play of the output
    s["designed_play_each_way_arcsec"] = designed
    s["designed_backlash_mm"] = 2.0 * designed * ARCSEC * r_pitch
    if total:
        s["backlash_total_arcsec"] = [min(total), max(total)]
        s["backlash_total_mm_at_pitch_line"] = [min(total) * ARCSEC * r_pitch, max(total) * ARCSEC * r_pitch]
    s["clearance_min_mm"] = design.spec.clearance_min()
    return report


# ---- solids and meshes ----


def build_solids(
    design: DriveDesign,
    *,
    fs_body: str = "cup",
    grooves: bool = True,
    balls: bool = True,
    cage: bool = True,
    wave_generator: bool = True,
    wg_curve: PitchCurve | None = None,
    check: bool = True,
    kit: bool = True,
) -> BuiltDrive:
    """The solids of the drive (build123d), each built once.

    Args:
        fs_body, grooves, balls, cage, wave_generator: what to model (see
            :func:`hdcad.cad.assembly.build_parts`); the defaults build every part.
        kit: with a printed drive's kit (motor mount, coupling, output flange, housing, output bearing).
        wg_curve: the pitch curve the WG is built on (default: the design's).
        check: BRepCheck every part.
    Raises:
        KernelError: a kernel step failed (says what was being built and a hint).
    """
    from .cad.assembly import build_parts

    dims = design.dimensions
    built = build_parts(
        design.fs.outline,
        design.cs.outline,
        wg_curve or design.wg_curve,
        dims.cup,
        dims.ring,
        dims.bearing,
        dims.wave_generator,
        fs_sections=design.fs_section_outlines(),
        fs_body=fs_body,
        grooves=grooves,
        balls=balls,
        cage=cage,
        wave_generator=wave_generator,
        check=check,
    )
    if kit and design.kit is not None:
        from .cad.kit import bought_parts, kit_parts

        t0 = time.perf_counter()
        built.parts.update(kit_parts(design.kit, dims, check=check))
        built.parts.update(bought_parts(design.kit, check=check))
        built.seconds["kit"] = time.perf_counter() - t0
    return built


BOUGHT_PART_DEFLECTION = 1e-3
"""Chord deflection of bought parts' meshes (the balls) / their own size: they are for display and
mass, not for the tooth checks, so the module's micrometre deflection would only bloat the files
(0.001 of the ball diameter keeps the ball's mesh volume within 0.3 %)."""


def export_deflections(design: DriveDesign, names) -> dict[str, float]:
    """The STL deflection of each part [mm]: the spec's (or the module's) times the part's scale;
    the balls at :data:`BOUGHT_PART_DEFLECTION` of their diameter."""
    from .cad.export import part_deflection

    lin = design.spec.mesh.deflection_for(design.params.module)
    out = {name: part_deflection(name, lin) for name in names}
    if "bearing_balls" in out:
        out["bearing_balls"] = max(
            out["bearing_balls"], BOUGHT_PART_DEFLECTION * design.dimensions.bearing.ball_diameter
        )
    return out


# ---- the assembled drive in 3D ----


def assembly_3d(
    design: DriveDesign,
    meshes: dict[str, Mesh] | None = None,
    angles: int | None = None,
    mesh_deflection: dict[str, float] | None = None,
    **settings,
):
    """The meshes of the assembled drive, ready for the 3D check (:class:`hdcad.check.assembly3d.Assembly3D`).

    Args:
        meshes: part meshes already made (e.g. by ``hdcad build``) and ``mesh_deflection`` their
            deflections; a part whose deflection is not the check's is meshed again from the solids.
            Without meshes the parts the check reads are built here (no grooves, balls or cage).
        angles: WG angles over a full turn (default spec.check.angles_3d, 36).
        settings: overrides of :class:`hdcad.check.assembly3d.Check3DSettings` fields.
    Raises:
        KernelError: building or meshing a part failed.
    """
    from .check.assembly3d import Assembly3D, coning_law, mesh_deflections, settings_for

    s = settings_for(design.spec, angles, **settings)
    wanted = mesh_deflections(design.params, s, retainer=design.dimensions.wave_generator.retention == "plate")
    given = meshes or {}
    have = mesh_deflection or {}
    reuse = {
        name: given[name]
        for name, lin in wanted.items()
        if name in given and math.isclose(have.get(name, math.nan), lin, rel_tol=1e-9)
    }
    if set(reuse) != set(wanted):
        from .cad.export import mesh_parts

        coning = coning_law(design.params, design.dimensions, s)
        wg = local_curve(design.params, float(coning.delta_at(design.dimensions.z_wave_generator)))
        built = build_solids(
            design,
            fs_body=s.fs_body,
            grooves=False,
            balls=False,
            cage=False,
            wave_generator=s.wave_generator,
            wg_curve=wg,
            check=False,
            kit=False,
        )
        todo = {name: built.parts[name] for name in wanted if name not in reuse}
        made = mesh_parts(todo, {name: wanted[name] for name in todo}, s.angular_deflection, built.lofted)
        reuse.update(made)
    return Assembly3D(design, reuse, s)


def check_3d(
    design: DriveDesign,
    meshes: dict[str, Mesh] | None = None,
    angles: int | None = None,
    mesh_deflection: dict[str, float] | None = None,
    **settings,
) -> dict:
    """The 3D check of the assembly in its working state (interference volumes, press fit, coned
    sections); arguments as :func:`assembly_3d`.

    Returns:
        the report; ``report["summary"]["passed"]`` and ``["reason"]`` give the verdict.
    Raises:
        KernelError: building or meshing a part failed.
    """
    from .check.assembly3d import run_check_3d

    return run_check_3d(assembly_3d(design, meshes, angles, mesh_deflection, **settings))


def face_width_profile(design: DriveDesign, levels: int | None = None) -> list[dict]:
    """Play, penetration and tip clearance at ``levels`` sections from the rim's inner end to the
    open end (default spec.check.face_width_sections), each section under its own δ(z) of the
    3D check's coning law, with the tooth the design makes there (exact per-tooth analysis, no
    meshes: :meth:`hdcad.check.sections3d.SectionAnalysis.scan`)."""
    from .check.assembly3d import coning_law, settings_for
    from .check.sections3d import SectionAnalysis

    s = settings_for(design.spec)
    coning = coning_law(design.params, design.dimensions, s)
    clearance = s.clearance_min if s.clearance_min is not None else design.params.module / 100.0
    sections = SectionAnalysis(
        design, coning, s.angles, clearance, s.contact_play_arcsec, s.designed_play_each_way_arcsec
    )
    zs = np.linspace(design.dimensions.z_rim, design.dimensions.z_open, max(levels or s.profile_levels, 2))
    rows = []
    for z in zs:
        row = sections.scan(float(z))
        row["state"] = sections.state(row)
        rows.append(row)
    return rows


def straight_variant(design: DriveDesign) -> DriveDesign:
    """The same drive with the straight FS tooth (``flexspline.coning_compensation: none``)."""
    from .spec.loading import spec_to_dict, validate_spec_dict

    data = spec_to_dict(design.spec)
    data["flexspline"]["coning_compensation"] = "none"
    return design_drive(spec=validate_spec_dict(data, design.source or "<straight variant>"), source=design.source)


def face_width_comparison(design: DriveDesign, levels: int | None = None) -> dict[str, list[dict]]:
    """:func:`face_width_profile` of the design and, when its FS tooth is coning-compensated, of the
    straight tooth for comparison: ``{"compensated": rows, "straight": rows}`` (or only ``"straight"``)."""
    if design.fs_sections is None:
        return {"straight": face_width_profile(design, levels)}
    return {
        "compensated": face_width_profile(design, levels),
        "straight": face_width_profile(straight_variant(design), levels),
    }


def check_meshes(folder) -> dict:
    """trimesh checks of every STL in folder (watertight, consistent winding, volume > 0, one body)."""
    from .check.meshcheck import check_stl_files

    return check_stl_files(folder)


# ---- the whole build ----


@dataclass
class BuildResult:
    """What :func:`build` wrote: the report (as in report.json) and the folder."""

    report: dict
    folder: Path
    checks_passed: bool = True
    failures: list[str] = field(default_factory=list)


BEARING_PARTS = ("bearing_outer_race", "bearing_inner_race", "bearing_balls", "bearing_cage")
"""The flexible bearing's parts: their part files are the bearing as bought (round); the assembly
and the 3D check have it as mounted on the cam."""


def build(
    design: DriveDesign,
    out_root: str | Path,
    *,
    check: bool = False,
    angles_3d: int | None = None,
    progress=None,
    wg_angle_deg: float | None = None,
    formats=None,
    keep_existing: bool = False,
    background: bool | None = None,
) -> BuildResult:
    """Build every solid once, write the files and report.json to ``out_root/<name>/``.

    The whole folder is written at once (:func:`hdcad.fileio.staged_folder`): a failure leaves the
    folder as it was, and a rebuild leaves no file of the earlier build behind. With ``check`` the
    2D check, the 3D check (on the meshes the build made) and the STL mesh checks run too and go
    into report.json.

    The part files hold each part as made or bought (the FS round, the bearing round); the
    assembly (``assembly.step``, and ``assembly.3mf`` with the meshes in place) holds the drive as
    mounted at the WG angle ``wg_angle_deg`` (default ``outputs.assembly_wg_angle_deg``): the FS
    deformed by the WG with the coning law, the bearing on the cam, the teeth engaged.

    Args:
        progress: ``progress(stage: str)`` called as each stage starts (for a progress display).
        formats: the output formats to write (default ``outputs.formats``).
        keep_existing: keep the files of an earlier build that this one does not write (``hdcad
            report`` renews report.html and report.json beside the other files).
        background: write the tooth profiles, the drawings and the STEP files in a second process
            while this one meshes, checks and writes the rest (:mod:`hdcad.background`; default: on
            a machine with two cores or more). The files are the same either way.
    Raises:
        KernelError: a kernel step failed (says what was being built and a hint).
        SpecError: the output folder cannot be written.
    """
    from .background import BackgroundJobs
    from .design.fits import drive_fits, fits_document, retention_tolerances
    from .design.names import MACHINED_PARTS
    from .fileio import staged_folder, write_text_atomic
    from .mesh.files import write_3mf, write_stl
    from .outputs import (
        bill_of_materials,
        part_properties,
        printed_parts,
        write_plates,
        write_profiles,
        write_report_html,
    )
    from .report.document import report_document

    def stage(name: str) -> None:
        if progress is not None:
            progress(name)

    spec = design.spec
    formats = set(spec.outputs.formats if formats is None else formats)
    target = Path(out_root) / design.name
    checks: dict = {}
    failures: list[str] = []
    timings: dict[str, float] = {}
    report_2d = report_3d = None
    t_start = time.perf_counter()
    kept: tuple[str, ...] = ()
    if keep_existing and target.is_dir():
        kept = tuple(p.name for p in target.iterdir() if p.name not in ("report.json", "report.html"))
    # the jobs' block is left (its running job waited for) before the staging folder is removed
    with staged_folder(target, keep=("figures", *kept)) as folder, BackgroundJobs(background) as jobs:
        files: dict[str, Path] = {}
        side: dict[str, Any] = {}  # stage → its job's future: (files written, seconds)
        if formats & {"dxf", "svg"}:
            stage("tooth profiles")
            side["profiles"] = jobs.submit(
                "writing the tooth profiles", _timed_job, write_profiles, design, folder, formats
            )
        checked: dict[str, Any] = {}  # check → its job's future: (report, seconds)
        if check:
            stage("2D check")
            checked["check_2d"] = jobs.submit("the 2D check", _timed_job, check_2d, design)
        # the CAD and check layers are imported once the background process is started (importing
        # build123d takes about 3 s, which the background process's own start-up then overlaps)
        from .cad.export import mesh_parts, tessellate_parts
        from .cad.mounted import bearing_as_bought, mounted_parts
        from .cad.transport import pack_shapes
        from .check.mounted import check_mounted_assembly

        stage("solids")
        t0 = time.perf_counter()
        built = build_solids(design)
        timings["solids"] = time.perf_counter() - t0
        jobs.raise_failed()

        def shipped(parts: dict) -> dict:
            return pack_shapes(parts) if jobs.enabled else parts

        if "drawings" in formats:
            stage("shop drawings")
            drawn = {p: built.parts[p] for p in MACHINED_PARTS if p in built.parts}
            side["drawings"] = jobs.submit(
                "drawing the shop sheets", _timed_job, _drawings, design, shipped(drawn), folder
            )
        dims = design.dimensions
        wg_angle = spec.outputs.assembly_wg_angle_deg if wg_angle_deg is None else float(wg_angle_deg)
        mounted_timings: dict = {}
        mounted: dict = {}
        part_files = dict(built.parts)
        if formats & {"step", "stl", "3mf"}:  # the files: the assembly as mounted, the bearing as bought
            stage("mounted assembly")
            t0 = time.perf_counter()
            mounted = mounted_parts(design, built, math.radians(wg_angle), timings=mounted_timings)
            bought = bearing_as_bought(dims.bearing, dims.z_wave_generator)
            part_files = {
                name: bought.get(name, shape) if name in BEARING_PARTS else shape for name, shape in built.parts.items()
            }
            timings["mounted"] = time.perf_counter() - t0
        if "step" in formats:
            stage("STEP files")
            side["step"] = jobs.submit(
                "writing the STEP files", _timed_job, _step_files, shipped(part_files), shipped(mounted), folder
            )
        printable = printed_parts(design, built) if "3mf" in formats else []
        mesh_names = list(part_files) if "stl" in formats else printable
        angular = math.radians(spec.mesh.angular_deflection_deg)
        stage("meshes")
        t0 = time.perf_counter()
        deflections = export_deflections(design, mesh_names)
        meshes, mesh_info = tessellate_parts({n: part_files[n] for n in mesh_names}, deflections, angular, built.lofted)
        # the 3D check reads the bearing races as mounted on the cam: those meshes, not the bought ones
        check_meshes_in = {n: m for n, m in meshes.items() if n not in BEARING_PARTS}
        if check:
            races = [
                n
                for n in ("bearing_outer_race", "bearing_inner_race", "wave_generator_retainer")
                if n in built.parts and n not in check_meshes_in
            ]
            made = mesh_parts(
                {n: built.parts[n] for n in races}, export_deflections(design, races), angular, built.lofted
            )
            check_meshes_in.update(made)
        assembly_meshes = None
        if mounted and ("3mf" in formats or check):  # assembly.3mf, the mounted-assembly check
            assembly_meshes = mounted_meshes(design, built, mounted, check_meshes_in, math.radians(wg_angle), angular)
        timings["tessellate"] = time.perf_counter() - t0
        jobs.raise_failed()
        t0 = time.perf_counter()
        if "stl" in formats:
            stage("STL files")
            for name, (V, F) in meshes.items():
                files[f"{name}.stl"] = write_stl(folder / f"{name}.stl", V, F)
        if assembly_meshes is not None and "3mf" in formats:
            files["assembly.3mf"] = write_3mf(folder / "assembly.3mf", assembly_meshes)
        if printable:
            stage("print plates")
            files.update(write_plates(design, meshes, printable, folder))
        timings["mesh_files"] = time.perf_counter() - t0
        if check and "stl" in formats:
            stage("mesh checks")
            checked["meshes"] = jobs.submit("checking the STL files", _timed_job, check_meshes, folder)
        if check:
            stage("3D check")
            t0 = time.perf_counter()
            report_3d = check_3d(
                design, check_meshes_in, angles_3d, mesh_deflection=export_deflections(design, list(check_meshes_in))
            )
            timings["check_3d"] = time.perf_counter() - t0
            checks["check_3d"] = report_3d["summary"]
            checks["check_3d_per_angle"] = {
                k: report_3d[k] for k in ("wg_angle_deg", "fs_cs_volume_mm3", "race_fs_volume_mm3", "wg_cs_volume_mm3")
            }
            if not report_3d["summary"]["passed"]:
                failures.append(f"3D check: {report_3d['summary']['reason']}")
            if assembly_meshes is not None:
                stage("mounted assembly check")
                t0 = time.perf_counter()
                checks["mounted_assembly"] = check_mounted_assembly(assembly_meshes, report_3d, wg_angle)
                timings["check_mounted"] = time.perf_counter() - t0
                if not checks["mounted_assembly"]["passed"]:
                    failures.append(f"mounted assembly: {checks['mounted_assembly']['reason']}")
        t0 = time.perf_counter()
        for name, future in side.items():  # the background jobs' files (their own seconds)
            written, timings[name] = jobs.result(future)
            files.update(written)
        if "check_2d" in checked:
            report_2d, timings["check_2d"] = jobs.result(checked["check_2d"])
            checks["check_2d"] = report_2d["summary"]
            if not report_2d["summary"]["passed"]:
                failures.insert(0, f"2D check: {report_2d['summary']['reason']}")
        if "meshes" in checked:
            checks["meshes"], timings["mesh_checks"] = jobs.result(checked["meshes"])
            if not checks["meshes"]["summary"]["passed"]:
                failures.append(f"mesh check: {checks['meshes']['summary']['reason']}")
        if jobs.enabled and (side or checked):
            timings["background_wait"] = time.perf_counter() - t0
        order = ("check_2d", "check_3d", "check_3d_per_angle", "mounted_assembly", "meshes")
        checks = {key: checks[key] for key in order if key in checks}  # report.json's order
        names = sorted(set(files) | {k for k in kept if (target / k).is_file()}) + (
            ["report.html"] if "html" in formats else []
        )
        timings["total"] = time.perf_counter() - t_start
        extra = {
            "parts": part_properties(design, part_files),
            "bill_of_materials": bill_of_materials(design),
            "fits": fits_document(drive_fits(design.dimensions), retention_tolerances(design.dimensions)),
        }
        if mounted:
            extra["assembly"] = {
                "state": "mounted",
                "wg_angle_deg": wg_angle,
                "flexspline_faces": len(mounted["flexspline"].faces()),
                "bearing_part_files": "as bought (round)",
                "seconds": mounted_timings,
            }
        if design.kit is not None:
            extra["kit"] = design.kit.to_dict()
        report = report_document(design, built.info(), mesh_info, names, checks, timings, extra)
        if "html" in formats:
            stage("HTML report")
            t0 = time.perf_counter()
            write_report_html(design, built, folder, report, names, report_2d, report_3d)
            timings["report_html"] = time.perf_counter() - t0
        timings["total"] = time.perf_counter() - t_start  # report.json has every stage, the HTML's too
        write_text_atomic(folder / "report.json", report_text(report))
    return BuildResult(report, target, not failures, failures)


def _timed_job(fn, *args) -> tuple[Any, float]:
    """Background job of :func:`build`: ``fn(*args)`` and its seconds."""
    t0 = time.perf_counter()
    return fn(*args), time.perf_counter() - t0


def _drawings(design: DriveDesign, parts: dict, folder: Path) -> dict[str, Path]:
    """The shop drawings of ``parts`` (solids, or solids packed by :mod:`hdcad.cad.transport`)."""
    from .cad.transport import unpack_shapes
    from .outputs import write_drawings

    return write_drawings(design, unpack_shapes(parts), folder)


def _step_files(parts: dict, mounted: dict, folder: Path) -> dict[str, Path]:
    """One STEP per part and the mounted ``assembly.step`` (solids, or packed solids)."""
    from .cad.export import write_step_files
    from .cad.transport import unpack_shapes

    return write_step_files(unpack_shapes(parts), folder, assembly_parts=unpack_shapes(mounted) or None)


def mounted_meshes(design: DriveDesign, built, mounted: dict, known: dict, wg_angle: float, angular: float) -> dict:
    """Meshes of the mounted parts (``mounted``, from :func:`hdcad.cad.mounted.mounted_parts` at
    WG angle ``wg_angle`` [rad]) at the export deflections, in their order.

    A part the WG turns is the mesh of the part as built turned by −φ about Z (a rigid turn of its
    vertices), a part that stays is its mesh as built: both from ``known`` (meshes of
    ``built.parts``) where it has them; only the rest is tessellated (the deformed FS, the parts
    ``known`` lacks).
    """
    from .cad.export import mesh_parts
    from .cad.mounted import WG_PART_NAMES

    c, s = math.cos(-wg_angle), math.sin(-wg_angle)
    turn = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    todo = {
        name: built.parts[name] if name in WG_PART_NAMES else shape
        for name, shape in mounted.items()
        if name == "flexspline" or name not in known
    }
    made = mesh_parts(todo, export_deflections(design, list(todo)), angular, frozenset({"flexspline"}))
    out = {}
    for name in mounted:
        V, F = made[name] if name in made else known[name]
        out[name] = (V @ turn.T if name in WG_PART_NAMES and wg_angle else V, F)
    return out


def report_text(report: dict) -> str:
    import json

    return json.dumps(report, indent=2, default=str)
