"""The drive's part names, as every layer calls them (solids, meshes, files, the report)."""

from __future__ import annotations

WAVE_GENERATOR_PARTS = (
    "wave_generator_cam",
    "wave_generator_retainer",
    "bearing_outer_race",
    "bearing_inner_race",
    "bearing_balls",
    "bearing_cage",
)
"""The drive's parts that turn with the wave generator's input."""

TOOTHED_PARTS = ("flexspline", "circular_spline")
"""The drive's toothed parts."""

MACHINED_PARTS = ("flexspline", "circular_spline", "wave_generator_cam", "wave_generator_retainer")
"""The parts made to a drawing (the bearing is bought)."""
