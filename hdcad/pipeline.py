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
