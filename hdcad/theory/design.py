"""Design numbers of the paper's Table 1 and the contact facts of a solved profile."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .conjugate import ConjugateFlank, solve_flanks
from .parameters import ProfileParameters


@dataclass(frozen=True)
class ContactInterval:
    """Where one flank is in contact, in the studied tooth's own motion."""

    phi: tuple[float, float]
    theta: tuple[float, float]
    v: tuple[float, float]

    @classmethod
    def of(cls, flank: ConjugateFlank) -> "ContactInterval":
        return cls(
            phi=(float(flank.phi[0]), float(flank.phi[-1])),
            theta=(float(flank.theta[0]), float(flank.theta[-1])),
            v=(float(flank.v.min()), float(flank.v.max())),
        )


def teeth_in_contact(params: ProfileParameters, intervals: list[tuple[float, float]], samples: int = 2000):
    """(min, max) number of FS teeth in contact at once over a tooth-passing period.

    Tooth k is in the same state relative to its CS space as the studied tooth at
    φ + k·2π/Zr (eq 5: one FS pitch of arc length is a WG turn of 2π/Zr relative to the CS).
    Each φ-interval is one flank at one lobe of the wave generator; the second lobe doubles it.
    """
    pitch = 2.0 * math.pi / params.cs_tooth_count
    phi = np.linspace(0.0, pitch, samples, endpoint=False)
    count = np.zeros_like(phi)
    for lo, hi in intervals:
        # number of integers k with lo ≤ φ + k·pitch ≤ hi
        count += np.floor((hi - phi) / pitch) - np.ceil((lo - phi) / pitch) + 1
    lobes = 2
    return int(count.min()) * lobes, int(count.max()) * lobes


def design_summary(params: ProfileParameters, flanks: tuple[ConjugateFlank, ConjugateFlank] | None = None) -> dict:
    """The numbers a designer reads first (mm and degrees), JSON-ready.

    Raises:
        NoConjugateFlankError: when the profile has no solution.
    """
    left, right = flanks or solve_flanks(params)
    left_c, right_c = ContactInterval.of(left), ContactInterval.of(right)
    n_min, n_max = teeth_in_contact(params, [left_c.phi, right_c.phi])

    def deg(pair):
        return [math.degrees(pair[0]), math.degrees(pair[1])]

    return {
        "flexspline_pitch_diameter": params.fs_pitch_diameter,
        "radial_deformation": params.radial_deformation,
        "major_axis_diameter": params.major_axis_diameter,
        "cs_relative_pitch_diameter": params.cs_relative_pitch_diameter,
        "cs_base_radius": params.cs_base_radius,
        "cs_reference_diameter": params.cs_reference_diameter,
        "cs_generating_pitch_diameter": params.cs_generating_pitch_diameter,
        "cs_space_width": params.cs_space_width,
        "cs_tip_diameter": params.cs_tip_diameter,
        "cs_root_diameter": 2.0 * params.cs_root_radius,
        "tooth_ratio": params.ratio,
        "reduction_ratio": params.reduction_ratio,
        "deviation_coefficient": params.deviation_coefficient,
        "arc_length_model": params.arc_length.value,
        "contact": {
            "phi_deg": deg(left_c.phi),
            "theta_deg": deg(left_c.theta),
            "v": list(left_c.v),
            "right_flank": {
                "phi_deg": deg(right_c.phi),
                "theta_deg": deg(right_c.theta),
                "v": list(right_c.v),
            },
            "teeth_in_contact": {"min": n_min, "max": n_max},
            "teeth_in_contact_fraction": [n_min / params.fs_tooth_count, n_max / params.fs_tooth_count],
        },
    }
