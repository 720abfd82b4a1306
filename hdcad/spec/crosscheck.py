"""Checks of a spec that involve several sections (tooth room, part dimensions).

They run inside :class:`~hdcad.spec.model.DriveSpec`'s model validator, after the per-key checks
and the tooth-count / λ checks, and raise :class:`~hdcad.errors.SpecError` naming the key path the
user should change.

The part rules are those of :mod:`hdcad.design.parts` (the same code builds the parts). They are
checked only for the parts the user dimensioned in the spec. The FS root diameter is taken from
the rule of :func:`hdcad.theory.tooth.fs_tooth` with its default bottom clearance:
``d_of + 2·((CS tip radius − major-axis radius) − 0.25·m)``; the build checks again.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import SpecError
from .errors import cross_field_error

# helper-1's part classes name their sections after the parts; the spec names them after the keys
_KEY_MAP = (
    ("circular_spline.ring.", "circular_spline.body."),
    ("wave_generator.cam.", "wave_generator."),
)


def _spec_key(key: str) -> str:
    for theirs, ours in _KEY_MAP:
        if key.startswith(theirs):
            return ours + key[len(theirs):]
    return key


def nominal_fs_root_diameter(params) -> float:
    """FS root diameter by the rule of hdcad.theory.tooth.fs_tooth (bottom clearance 0.25·m)."""
    v_root = (params.cs_tip_radius - 0.5 * params.major_axis_diameter) - 0.25 * params.module
    return params.fs_pitch_diameter + 2.0 * v_root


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
        raise cross_field_error(
            "flexspline.tip_margin",
            fs.tip_margin,
            f"leaves no FS tooth: the room between the major axis and the CS root is {room:.4f} mm; "
            "raise circular_spline.tip_diameter or lower deformation.deviation_coefficient",
        )


def _bearing_leaves_a_rim(bearing, fs_root: float, d_of: float, m: float, key: str) -> None:
    """A bearing too big for the FS: say so on the bearing, not on the rim it squeezes away."""
    rim = 0.5 * (fs_root - bearing.outer_diameter)
    rim_min = max(0.5 * m, 0.006 * d_of)
    if rim < rim_min:
        value = bearing.designation if key == "designation" else bearing.outer_diameter
        raise SpecError(
            f"the bearing (outer diameter {bearing.outer_diameter:g} mm) does not fit the flexspline bore: it "
            f"leaves a rim of {rim:.3f} mm under the tooth root (nominal root Ø{fs_root:.3f} mm), at least "
            f"{rim_min:.3f} mm is needed; choose a bearing with an outer diameter ≤ {fs_root - 2 * rim_min:.2f} mm",
            key=f"wave_generator.bearing.{key}",
            value=value,
        )


def check_parts(spec) -> None:
    """Validate the parts the user dimensioned with the rules of :mod:`hdcad.design.parts`."""
    over = spec.part_overrides()
    if not any(over.values()):
        return
    try:
        from ..design import parts
    except ImportError:  # the part rules are not there yet: nothing more to check
        return
    params = spec.profile_parameters()
    d_of, m = params.fs_pitch_diameter, spec.module
    fs_root = nominal_fs_root_diameter(params)
    bore_type = spec.wave_generator.bore_type
    try:
        bearing = None
        if over["bearing"]:
            extra = dict(over["bearing"])
            designation = extra.pop("designation", None)
            if designation is not None:
                bearing = parts.BearingDimensions.from_table(designation, **extra)
            else:
                bearing = parts.BearingDimensions.default_for(fs_root, d_of, m, **extra)
            if "rim_thickness" not in over["cup"]:
                _bearing_leaves_a_rim(bearing, fs_root, d_of, m, "designation" if designation and "outer_diameter" not in extra else "outer_diameter")
        cup = parts.CupDimensions.default_for(
            d_of, m, fs_root, bearing.outer_diameter if bearing is not None else None, **over["cup"]
        )
        if bearing is not None:
            bearing.check_fits(cup.inner_diameter)
        if over["ring"]:
            parts.CsRingDimensions.default_for(
                d_of, m, 2.0 * params.cs_root_radius, face_width=cup.face_width, **over["ring"]
            )
        if over["wave_generator"] or bore_type != "keyway" or bearing is not None:
            if bearing is None:
                bearing = parts.BearingDimensions.default_for(fs_root, d_of, m)
                cup = parts.CupDimensions.default_for(d_of, m, fs_root, bearing.outer_diameter, **over["cup"])
            cam = parts.WaveGeneratorDimensions.default_for(d_of, bearing, bore_type=bore_type, **over["wave_generator"])
            from ..theory.kinematics import PitchCurve

            curve = PitchCurve(params)
            offset = parts.bearing_offsets(curve.d_of, cup.inner_diameter, bearing)["inner_race_inner"]
            outline = parts.cam_profile(curve, offset, 360)
            cam.validated(cam_minimum_radius=float(np.hypot(outline[:, 0], outline[:, 1]).min()))
    except SpecError as err:
        raise cross_field_error(_spec_key(err.key), err.value, err.reason) from None
    except (ArithmeticError, TypeError) as err:  # a value the rules cannot even compute with
        raise cross_field_error(
            "flexspline.cup", None, f"the part dimensions cannot be computed ({err}); check the values you set"
        ) from None
    if not math.isfinite(d_of):  # pragma: no cover - guarded by the per-key bounds
        raise cross_field_error("module", spec.module, "gives a non-finite pitch diameter")
