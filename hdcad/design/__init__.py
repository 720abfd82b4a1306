"""Part dimensions of the harmonic drive (pure numpy, no CAD kernel).

:mod:`hdcad.design.parts` holds frozen dataclasses for the flexspline cup, the circular-spline
ring, the flexible wave-generator bearing and the cam, with defaults that scale from the FS pitch
diameter, plus the deformed cam and race outlines as numpy point arrays.
"""

from .parts import (
    BEARING_TABLE,
    BearingDimensions,
    CsRingDimensions,
    CupDimensions,
    DriveDimensions,
    WaveGeneratorDimensions,
    bearing_race_curves,
    cam_profile,
    default_drive_dimensions,
    offset_pitch_curve,
)

__all__ = [
    "BEARING_TABLE",
    "BearingDimensions",
    "CsRingDimensions",
    "CupDimensions",
    "DriveDimensions",
    "WaveGeneratorDimensions",
    "bearing_race_curves",
    "cam_profile",
    "default_drive_dimensions",
    "offset_pitch_curve",
]
