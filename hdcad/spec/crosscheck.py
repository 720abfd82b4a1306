"""Checks of a spec that involve several sections (tooth room, part dimensions).

They run inside :class:`~hdcad.spec.model.DriveSpec`'s model validator, after the per-key checks
and the tooth-count / λ checks, and raise :class:`~hdcad.errors.SpecError` naming the key path the
user should change.

The part rules are those of :mod:`hdcad.design` (the same combiner dimensions the parts of the
build). The FS root diameter is taken from the rule of :func:`hdcad.theory.tooth.fs_root_height`
with its default bottom clearance, as the tooth generator makes it.
"""

from __future__ import annotations

from typing import Any

from ..design.drive import drive_dimensions
from ..errors import SpecError
from ..theory.tooth import fs_root_height
from .errors import cross_field_error


def nominal_fs_root_diameter(params, root_clearance: float | None = None) -> float:
    """FS root diameter by the rule of :func:`hdcad.theory.tooth.fs_root_height` (bottom clearance 0.25·m
    unless given)."""
    return params.fs_pitch_diameter + 2.0 * fs_root_height(params, root_clearance)


def check_tooth(spec) -> None:
    """The FS tip must pass the CS root at the major axis, where the tooth stands radially in the
    middle of a CS space: tip_height ≤ CS root radius − major-axis radius (a necessary condition;
    the tooth generator finds the exact limit over the whole cycle)."""
    fs = spec.flexspline
    params = spec.profile_parameters()
    room = params.cs_root_radius - 0.5 * params.major_axis_diameter
    if fs.tip_height is not None:
        if fs.tip_height > room + 1e-12:
            raise cross_field_error(
                "flexspline.tip_height",
                fs.tip_height,
                f"the FS tip would hit the CS root at the major axis: tip_height must be at "
                f"most {room:.4f} mm (CS root radius {params.cs_root_radius:.4f} − major-axis radius "
                f"{0.5 * params.major_axis_diameter:.4f}); lower it or leave it out to have it computed",
            )
        if fs.root_fillet_radius is not None and fs.root_fillet_radius > 2.0 * spec.module:
            raise cross_field_error(
                "flexspline.root_fillet_radius",
                fs.root_fillet_radius,
                f"must be at most 2 modules ({2 * spec.module:.4f} mm); a bigger fillet eats the flank",
            )
    elif room <= fs.tip_margin:
        raise _no_room_error(spec, params, room)


ROOM_MODULES = 2.0
"""Room between the major axis and the CS root, in modules, that the suggested eccentric distance
gives (the paper's design has 2.0 m: CS root radius 32.64 mm − major-axis radius 31.83 mm, m 0.4)."""


def _no_room_error(spec, params, room: float):
    """The FS tooth has no room under the CS root: name the key that causes it.

    The room is CS root radius − major-axis radius, with major-axis diameter λ·d_or and
    d_or = m·Zr − 2·h_r (docs/theory.md §3, eqs 4 and 20): each mm of eccentric distance h_r gives λ mm of
    room. A spec that leaves h_r (and the profile shift) at the default 0 puts the deformed FS
    neutral line at or beyond the CS root, which is the usual cause; the message then blames
    ``circular_spline.eccentric_distance`` and says what value gives a tooth room.
    """
    cs, fs = spec.circular_spline, spec.flexspline
    m = spec.module
    lam = params.deviation_coefficient
    h_r = cs.eccentric_distance
    wanted = h_r + (ROOM_MODULES * m - room) / lam
    where = (
        f"the FS neutral line at the major axis (radius {0.5 * params.major_axis_diameter:.4f} mm) "
        f"{'reaches past' if room <= 0 else 'comes within ' + format(room, '.4f') + ' mm of'} the CS root circle "
        f"(radius {params.cs_root_radius:.4f} mm), which leaves no room for an FS tooth"
    )
    fix = (
        f"circular_spline.eccentric_distance ≈ {wanted:.4g} mm ({wanted / m:.2f} m) gives {ROOM_MODULES:g} modules "
        "of room (the paper's design uses h_r = 2.6 m with profile_shift 1.0)"
    )
    if "eccentric_distance" not in cs.model_fields_set:
        unset = " and circular_spline.profile_shift" if "profile_shift" not in cs.model_fields_set else ""
        return cross_field_error(
            "circular_spline.eccentric_distance",
            h_r,
            f"left at its default 0{unset and ' (as is' + unset[4:] + ')'}: {where}; {fix}; "
            "or start from `hdcad new --size S --ratio R`",
        )
    if room > 0 and "tip_margin" in fs.model_fields_set:
        return cross_field_error(
            "flexspline.tip_margin",
            fs.tip_margin,
            f"is larger than the room for the FS tooth: {where}; lower the margin, or make room: {fix}",
        )
    return cross_field_error(
        "circular_spline.eccentric_distance",
        h_r,
        f"is too small for this deformation: {where}; {fix}; or lower deformation.deviation_coefficient "
        "(λ) or raise circular_spline.tip_diameter",
    )


def check_parts(spec) -> None:
    """Fit the parts to each other with the rules the build uses (:func:`hdcad.design.drive.drive_dimensions`).

    Raises:
        SpecError: naming the spec key of the part that does not fit.
    """
    params = spec.profile_parameters()
    # a printed cup's wall in whole lines is judged with the teeth (the design), so that a drive too
    # fine to print is refused for its module first, not for the rim that follows from it
    options: dict[str, Any] = {**spec.dimension_options(), "wall_line_width": None}
    try:
        drive_dimensions(
            params, nominal_fs_root_diameter(params, spec.root_clearance()), 2.0 * params.cs_root_radius, **options
        )
    except SpecError as err:
        raise cross_field_error(err.key, err.value, err.reason) from None
    except (ArithmeticError, TypeError) as err:  # a value the rules cannot even compute with
        raise cross_field_error(
            "flexspline.cup", None, f"the part dimensions cannot be computed ({err}); check the values you set"
        ) from None
