"""The pipeline spec → parameters → theory → (CAD, meshes, checks) → files, one stage a function.

The CLI calls these; each stage imports its layer lazily so that ``hdcad profile`` never loads
build123d.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .errors import SpecError
from .spec import DriveSpec, load_spec
from .theory.conjugate import ConjugateFlank, solve_flanks
from .theory.design import design_summary
from .theory.errors import NoConjugateFlankError
from .theory.parameters import ProfileParameters


@dataclass(frozen=True)
class ProfileResult:
    spec: DriveSpec
    source: str
    params: ProfileParameters
    flanks: tuple[ConjugateFlank, ConjugateFlank]
    summary: dict


def solve_profile(spec_path=None, spec: DriveSpec | None = None, source: str = "") -> ProfileResult:
    """Load (or take) a spec and solve its conjugate flanks.

    Raises:
        SpecError: invalid spec, or no conjugate flank for it (the reason names what to change).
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
    summary = {"name": spec.name, **design_summary(params, flanks)}
    return ProfileResult(spec, source, params, flanks, summary)


# ---- whole teeth and the 2D check (issue "Whole teeth") ----

MIN_TIP_LAND_MODULES = 0.2
"""Tip lands narrower than this many modules are reported (they chip and are hard to cut)."""
MIN_TEETH_IN_CONTACT = 4


@dataclass(frozen=True)
class TeethResult:
    profile: ProfileResult
    fs: object
    cs: object
    curve: object


def build_teeth(profile: ProfileResult) -> TeethResult:
    """Whole FS and CS teeth for a solved profile; adds the tooth facts and warnings to its summary.

    Raises:
        SpecError: when the tooth cannot be made (the reason names what to change).
    """
    from .theory.kinematics import PitchCurve
    from .theory.tooth import cs_tooth, fs_tooth, involute_fs_tooth

    spec, params = profile.spec, profile.params
    try:
        cs = cs_tooth(params)
        fs_spec = spec.flexspline
        if fs_spec.tooth_profile == "involute":
            fs = involute_fs_tooth(params)
        else:
            fs = fs_tooth(
                params,
                tip_height=fs_spec.tip_height,
                tip_margin=fs_spec.tip_margin,
                fillet_radius=fs_spec.root_fillet_radius,
            )
    except NoConjugateFlankError as err:
        raise SpecError(str(err), source=profile.source) from None
    facts = {**fs.outline.facts, **cs.outline.facts}
    warnings = []
    if facts["cs_tip_land"] < MIN_TIP_LAND_MODULES * params.module:
        warnings.append(
            f"CS tip land {facts['cs_tip_land']:.4f} mm is below {MIN_TIP_LAND_MODULES} m "
            f"({MIN_TIP_LAND_MODULES * params.module:.4f} mm): nearly pointed CS teeth"
        )
    tip_thickness = facts.get("fs_tooth_thickness_tip")
    if tip_thickness is not None and tip_thickness < MIN_TIP_LAND_MODULES * params.module:
        warnings.append(f"FS tooth thickness at the tip {tip_thickness:.4f} mm is below {MIN_TIP_LAND_MODULES} m")
    # contact happens only on the part of the flank below the tip: count teeth on that part
    import numpy as np

    from .theory.design import teeth_in_contact

    left = profile.flanks[0]
    top = min(fs.tip_height, float(left.v.max()))
    phi_top = float(np.interp(top, left.v, left.phi)) if np.all(np.diff(left.v) > 0) else float(left.phi[-1])
    contact = profile.summary["contact"]
    contact["teeth_in_contact_full_flank"] = contact["teeth_in_contact"]
    n_lo, n_hi = teeth_in_contact(params, [(float(left.phi[0]), phi_top), (-phi_top, -float(left.phi[0]))])
    contact["teeth_in_contact"] = {"min": n_lo, "max": n_hi}
    contact["teeth_in_contact_fraction"] = [n_lo / params.fs_tooth_count, n_hi / params.fs_tooth_count]
    contact["phi_deg_below_tip"] = [math.degrees(float(left.phi[0])), math.degrees(phi_top)]
    n_min = contact["teeth_in_contact"]["min"]
    if n_min < MIN_TEETH_IN_CONTACT:
        warnings.append(f"only {n_min} FS teeth in contact at some moments (fewer than {MIN_TEETH_IN_CONTACT})")
    profile.summary["teeth"] = facts
    profile.summary["warnings"] = warnings
    return TeethResult(profile, fs, cs, PitchCurve(params))


def check_2d(teeth: TeethResult, angles: int | None = None) -> dict:
    """The 2D meshing check over the WG cycle (overlap, clearance, backlash, contact proof)."""
    from .check.check2d import CheckSettings, MeshingCheck2D

    spec = teeth.profile.spec
    check_spec = getattr(spec, "check", None)
    n = angles or getattr(check_spec, "angles", None) or CheckSettings.angles
    dims = drive_dimensions(teeth)
    depth = 0.5 * teeth.profile.params.fs_pitch_diameter - 0.5 * dims.cup.inner_diameter
    settings = CheckSettings(angles=int(n), bore_depth=depth)
    return MeshingCheck2D(teeth.curve, teeth.fs, teeth.cs, settings).run()


# ---- solids and files (issue "Solid models") ----


def drive_dimensions(teeth: TeethResult):
    """Part dimensions: the rules of :mod:`hdcad.design.parts` run with what the spec sets.

    Raises:
        SpecError: the parts do not fit together (rim too thin, bearing larger than the bore, ...).
    """
    from .design.parts import default_drive_dimensions

    params, spec = teeth.profile.params, teeth.profile.spec
    return default_drive_dimensions(
        params.fs_pitch_diameter,
        params.module,
        teeth.profile.summary["teeth"]["fs_root_diameter"],
        2.0 * params.cs_root_radius,
        teeth.curve,
        bore_type=spec.wave_generator.bore_type,
        overrides=spec.part_overrides(),
    )


def wave_generator_curve(teeth: TeethResult, dims):
    """The pitch curve the cam and bearing are built on: the coning law's δ at the WG centre plane.

    The cup cones from its diaphragm (z = 0), so the WG at the middle of the rim imposes the δ
    that makes the design section (``check.design_section``) see the spec's δ, times
    ``wave_generator.radial_deformation_scale``.
    """
    from .theory.coning import local_curve, wave_generator_deformation

    spec, params = teeth.profile.spec, teeth.profile.params
    z_open = dims.cup.cup_length
    delta = wave_generator_deformation(
        params.radial_deformation,
        z_open - dims.cup.face_width,
        z_open,
        spec.check.design_section,
        spec.wave_generator.radial_deformation_scale,
    )
    return local_curve(params, delta)


def build_outputs(teeth: TeethResult, out_root, check_report: dict | None = None) -> dict:
    """Build every solid of the drive and write STEP, STL, 3MF and report.json to out_root/<name>/.

    Writing is atomic: the part files go to a temp folder that is renamed into place, and
    report.json is written last through a temp file.

    Raises:
        KernelError: a kernel step failed (says what was being built and a hint).
        SpecError: the part dimensions do not fit together.
    """
    import json
    import platform
    import time
    from pathlib import Path

    import build123d
    import OCP

    from . import __version__
    from .cad.assembly import PRINTABLE_PARTS, build_parts
    from .cad.export import export_all
    from .fileio import write_text_atomic
    from .spec import spec_hash

    profile = teeth.profile
    params = profile.params
    dims = drive_dimensions(teeth)
    wg_curve = wave_generator_curve(teeth, dims)
    build_info: dict = {"wave_generator_radial_deformation": wg_curve.delta}
    t0 = time.perf_counter()
    parts = build_parts(
        teeth.fs.outline, teeth.cs.outline, wg_curve, dims.cup, dims.ring, dims.bearing, dims.wave_generator,
        report=build_info,
    )
    build_s = time.perf_counter() - t0
    target = Path(out_root) / profile.spec.name
    export_info: dict = {}
    spec = profile.spec
    formats = set(spec.outputs.formats)
    files = export_all(
        parts,
        target,
        deflection=spec.mesh.deflection_for(params.module),
        angular_deflection=math.radians(spec.mesh.angular_deflection_deg),
        printable=PRINTABLE_PARTS if "3mf" in formats else (),
        stl="stl" in formats,
        step="step" in formats,
        report=export_info,
    )
    target.chmod(0o755)
    report = {
        "name": profile.spec.name,
        "source": profile.source,
        "spec_hash": spec_hash(profile.spec),
        "versions": {
            "hdcad": __version__,
            "build123d": build123d.__version__,
            "ocp": getattr(OCP, "__version__", "8.x"),
            "python": platform.python_version(),
        },
        "design": profile.summary,
        "dimensions": {k: getattr(dims, k).__dict__ for k in ("cup", "ring", "bearing", "wave_generator")},
        "build": {"seconds_total": build_s, **build_info},
        "export": export_info,
        "files": sorted(files),
        "checks": {"check_2d": check_report["summary"]} if check_report else {},
    }
    write_text_atomic(target / "report.json", json.dumps(report, indent=2, default=str))
    return report


# ---- the assembled drive in 3D (issue "3D verification of the assembled drive") ----


def check_3d(teeth: TeethResult, angles: int | None = None, **settings) -> dict:
    """The 3D check of the assembly in its working state (interference volumes, press fit, coned sections).

    Args:
        angles: WG angles over a full turn (default spec.check.angles_3d, 36).
        settings: overrides of :class:`hdcad.check.assembly3d.Check3DSettings` fields.
    Returns:
        the report; ``report["summary"]["passed"]`` and ``["reason"]`` give the verdict.
    Raises:
        KernelError: building or meshing a part failed.
    """
    from .check.assembly3d import run_check_3d, settings_for

    return run_check_3d(teeth, drive_dimensions(teeth), settings_for(teeth.profile.spec, angles, **settings))


def check_meshes(folder) -> dict:
    """trimesh checks of every STL in folder (watertight, consistent winding, volume > 0, one body)."""
    from .check.meshcheck import check_stl_files

    return check_stl_files(folder)
