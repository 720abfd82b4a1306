"""All solids of the drive, built and placed in one frame.

Frame (the CS frame at φ = 0): axis Z; the FS diaphragm's outer face at z = 0 and its open end
at z = cup_length; the CS ring spans the toothed rim, z ∈ [cup_length − face_width, cup_length];
the wave generator (cam, bearing) is centred on the rim's middle, z = cup_length − face_width/2,
with its major axis on +Y. The FS tooth and the CS tooth space are on +y, as at φ = 0.

The flexspline is modelled as manufactured (round); the wave generator in its mounted
(deformed) shape. In the assembly the bearing therefore overlaps the round FS bore by up to δ/2
at the major axis: this is the deformation the FS undergoes when mounted, not a modelling error.
"""

from __future__ import annotations

import time

import build123d as bd

from ..design.parts import BearingDimensions, CsRingDimensions, CupDimensions, WaveGeneratorDimensions
from .circular_spline import circular_spline
from .flexspline import flexspline
from .rings import FIT_TOLERANCE, fit_pitch, require_valid
from .wave_generator import bearing_parts, cam

PART_COLOURS = {
    "flexspline": (0.78, 0.78, 0.80),
    "circular_spline": (0.35, 0.45, 0.62),
    "wave_generator_cam": (0.86, 0.55, 0.20),
    "bearing_outer_race": (0.62, 0.62, 0.64),
    "bearing_inner_race": (0.62, 0.62, 0.64),
    "bearing_balls": (0.92, 0.92, 0.95),
    "bearing_cage": (0.80, 0.68, 0.30),
}
"""RGB (0-1) of each part in the assembly STEP."""

PRINTABLE_PARTS = ("flexspline", "circular_spline", "wave_generator_cam")
"""Parts that make sense to 3D-print (the bearing is bought)."""


def build_parts(fs_outline, cs_outline, curve, cup: CupDimensions, ring: CsRingDimensions,
                bearing: BearingDimensions, wg: WaveGeneratorDimensions, *, tolerance: float = FIT_TOLERANCE,
                grooves: bool = True, check: bool = True, report: dict | None = None) -> dict[str, bd.Shape]:
    """Build every part in place.

    Args:
        fs_outline, cs_outline: PitchOutlines (external FS, internal CS).
        curve: the PitchCurve (r(θ)) the wave generator is offset from.
        cup, ring, bearing, wg: the part dimensions (hdcad.design.parts).
        tolerance: flank fit tolerance [mm].
        grooves: cut ball grooves into the races.
        check: BRepCheck every part (about 0.5 s per toothed part).
        report: if a dict, receives build seconds per part and the fit errors [mm].
    Returns:
        {"flexspline", "circular_spline", "wave_generator_cam", "bearing_outer_race",
        "bearing_inner_race", "bearing_balls", "bearing_cage" (if bearing.cage)} → Shape, each
        with ``label`` and ``color`` set.
    Raises:
        KernelError: a kernel step failed or a part is invalid.
        SpecError: the dimensions do not fit together.
    """
    bearing.check_fits(cup.inner_diameter)
    seconds, parts = {}, {}

    def timed(name, make):
        t0 = time.perf_counter()
        result = make()
        seconds[name] = time.perf_counter() - t0
        return result

    fs_pitch = timed("fit_fs", lambda: fit_pitch(fs_outline, tolerance))
    cs_pitch = timed("fit_cs", lambda: fit_pitch(cs_outline, tolerance))
    parts["flexspline"] = timed("flexspline", lambda: flexspline(fs_outline, cup, tolerance, fs_pitch))
    z_rim = cup.cup_length - cup.face_width
    parts["circular_spline"] = timed("circular_spline",
                                     lambda: circular_spline(cs_outline, ring, z_rim, tolerance, cs_pitch,
                                                             validate=not check))
    z_mid = cup.cup_length - 0.5 * cup.face_width
    parts["wave_generator_cam"] = timed("wave_generator_cam",
                                        lambda: cam(curve, cup.inner_diameter, bearing, wg, z_mid))
    parts.update(timed("bearing", lambda: bearing_parts(curve, cup.inner_diameter, bearing, z_mid, grooves=grooves)))
    for name, shape in parts.items():
        shape.label = name
        shape.color = bd.Color(*PART_COLOURS.get(name, (0.7, 0.7, 0.7)))
    if check:
        t0 = time.perf_counter()
        for name, shape in parts.items():
            require_valid(shape, f"building the {name}", "report the spec; try a coarser fit tolerance")
        seconds["check"] = time.perf_counter() - t0
    if report is not None:
        report["seconds"] = seconds
        report["fit_error_mm"] = {"flexspline": fs_pitch.fit_errors, "circular_spline": cs_pitch.fit_errors}
        report["max_fit_error_mm"] = max(fs_pitch.max_fit_error, cs_pitch.max_fit_error)
    return parts


def assembly(parts: dict[str, bd.Shape], label: str = "harmonic_drive") -> bd.Compound:
    """A Compound whose children are the labelled, coloured parts (for the assembly STEP)."""
    children = []
    for name, shape in parts.items():
        # a new wrapper, never the part itself: adopting the part as a child would re-parent it,
        # after which writing the part on its own fails (build123d export_step)
        child = bd.Compound(shape.wrapped) if isinstance(shape, bd.Compound) else bd.Compound([shape])
        child.label = name
        child.color = shape.color or bd.Color(*PART_COLOURS.get(name, (0.7, 0.7, 0.7)))
        children.append(child)
    return bd.Compound(label=label, children=children)
