"""The pipeline spec → parameters → theory → (CAD, meshes, checks) → files, one stage a function.

The CLI calls these; each stage imports its layer lazily so that ``hdcad profile`` never loads
build123d.
"""

from __future__ import annotations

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


def _fs_option(spec: DriveSpec, key: str, default):
    return getattr(spec.flexspline, key, default) if getattr(spec.flexspline, key, None) is not None else default


def build_teeth(profile: ProfileResult) -> TeethResult:
    """Whole FS and CS teeth for a solved profile; adds the tooth facts and warnings to its summary.

    Raises:
        SpecError: when the tooth cannot be made (the reason names what to change).
    """
    from .theory.kinematics import PitchCurve
    from .theory.tooth import cs_tooth, fs_tooth, involute_fs_tooth

    spec, params = profile.spec, profile.params
    try:
        cs = cs_tooth(params, _fs_option(spec, "cs_root_fillet_radius", None))
        if _fs_option(spec, "tooth_profile", "conjugate") == "involute":
            fs = involute_fs_tooth(params)
        else:
            fs = fs_tooth(
                params,
                tip_height=_fs_option(spec, "tip_height", None),
                tip_margin=_fs_option(spec, "tip_margin", 0.02),
                fillet_radius=_fs_option(spec, "root_fillet_radius", None),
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
    n_min = profile.summary["contact"]["teeth_in_contact"]["min"]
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
    settings = CheckSettings(angles=int(n))
    return MeshingCheck2D(teeth.curve, teeth.fs, teeth.cs, settings).run()
