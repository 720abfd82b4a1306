"""The FS flank conjugate to the CS involute, by the law of gearing (eqs 21-30).

For each tooth position θ the common normal at the contact point C passes through the
instantaneous centre P (eq 15) and touches the CS base circle at E. With

- P_b = atan2(x_p, y_p): polar angle of P, clockwise from +y (eq 21);
- A = arccos(R_b/|OP|): the angle EOP (eq 22; the paper calls it P_a too);
- t = ±P_b + A + P_c: the involute roll angle at C (eqs 24-26);

the contact point is |OC| = R_b·√(1 + t²) at polar angle γ_C = P_b ± (A − atan t) (eqs 27-29),
and (30) maps it into the tooth frame. Upper signs: left flank (x < 0, FS flank u < 0).

Where the solution is taken:

- on the central branch of the motion, between the two zeros of dΨ/dθ around the major axis
  (at those zeros P passes through infinity; beyond them the tooth is leaving the mesh and the
  formal solution belongs to the far side of the pitch curve);
- where |OP| ≥ R_b, t ≥ 0 and C lies on the real CS flank, tip radius ≤ |OC| ≤ root radius.

The ends of the engagement are located by root finding and the flank is then sampled uniformly in
θ between them, so the points do not depend on the search grid.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from .errors import NoConjugateFlankError
from .involute import LEFT, RIGHT, CsToothSpace
from .kinematics import PitchCurve, ToothPose
from .parameters import ProfileParameters

_SEARCH_SAMPLES = 4001


@dataclass(frozen=True)
class ContactGeometry:
    """The law-of-gearing construction at each θ (arrays)."""

    pose: ToothPose
    x_p: np.ndarray
    y_p: np.ndarray
    roll: np.ndarray
    x_c: np.ndarray
    y_c: np.ndarray
    x_e: np.ndarray
    y_e: np.ndarray
    margin: np.ndarray
    """> 0 where C is a real contact on the CS flank; continuous in θ (used for root finding)."""


@dataclass(frozen=True)
class ConjugateFlank:
    """One FS flank: points in the tooth frame with the θ, φ and contact point that made them.

    Attributes:
        side: ``"left"`` (u < 0) or ``"right"`` (u > 0).
        theta, phi: [rad] WG-frame tooth angle and WG rotation of each point.
        u, v: [mm] the flank in the tooth frame.
        x_c, y_c: [mm] the contact point in the CS frame.
        roll: involute roll angle of the CS flank at the contact.
    """

    side: str
    theta: np.ndarray
    phi: np.ndarray
    u: np.ndarray
    v: np.ndarray
    x_c: np.ndarray
    y_c: np.ndarray
    roll: np.ndarray

    @property
    def contact_radius(self) -> np.ndarray:
        return np.hypot(self.x_c, self.y_c)


def contact_geometry(curve: PitchCurve, space: CsToothSpace, theta, flank: int) -> ContactGeometry:
    """Solve eqs 15 and 21-29 at the given θ for one flank (+1 left, −1 right)."""
    pose = curve.pose(theta)
    x_p, y_p = pose.instant_centre
    rb = space.base_radius
    rho = np.hypot(x_p, y_p)
    p_b = np.arctan2(x_p, y_p)
    with np.errstate(invalid="ignore"):
        angle_eop = np.arccos(np.clip(rb / rho, -1.0, 1.0))
    roll = flank * p_b + angle_eop + space.half_angle
    radius_c = rb * np.sqrt(1.0 + roll * roll)
    gamma_c = p_b + flank * (angle_eop - np.arctan(roll))
    gamma_e = p_b + flank * angle_eop
    scale = space.root_radius - space.tip_radius
    margin = np.minimum.reduce(
        [
            (rho - rb) / rb,
            roll,
            (radius_c - space.tip_radius) / scale,
            (space.root_radius - radius_c) / scale,
        ]
    )
    margin = np.where(np.isfinite(margin), margin, -1.0)
    return ContactGeometry(
        pose=pose,
        x_p=x_p,
        y_p=y_p,
        roll=roll,
        x_c=radius_c * np.sin(gamma_c),
        y_c=radius_c * np.cos(gamma_c),
        x_e=rb * np.sin(gamma_e),
        y_e=rb * np.cos(gamma_e),
        margin=margin,
    )


def central_branch(curve: PitchCurve) -> tuple[float, float]:
    """θ-interval around the major axis where dΨ/dθ keeps the sign it has at θ = 0.

    Raises:
        NoConjugateFlankError: if the tooth frame does not turn forward at the major axis.
    """
    dpsi0 = float(curve.pose(0.0).dpsi)
    if not dpsi0 > 0.0:
        raise NoConjugateFlankError(
            f"the tooth frame does not turn forward at the major axis (dΨ/dθ = {dpsi0:.3g} ≤ 0)",
            "flexspline deformation: raise deformation.deviation_coefficient",
        )
    grid = np.linspace(0.0, 0.5 * np.pi, 721)
    dpsi = curve.pose(grid).dpsi
    negative = np.nonzero(dpsi <= 0.0)[0]
    if negative.size == 0:
        upper = 0.5 * np.pi
    else:
        k = negative[0]
        upper = brentq(lambda t: float(curve.pose(t).dpsi), grid[k - 1], grid[k], xtol=1e-14)
    return -upper, upper  # dΨ/dθ is even in θ


def _engagement_interval(curve, space, flank, branch) -> tuple[float, float]:
    lo, hi = branch
    # stay a hair inside the branch, where P is finite
    pad = 1e-9 * (hi - lo)
    grid = np.linspace(lo + pad, hi - pad, _SEARCH_SAMPLES)
    geo = contact_geometry(curve, space, grid, flank)
    ok = geo.margin > 0.0
    if not ok.any():
        rho = np.hypot(geo.x_p, geo.y_p)
        if not (rho >= space.base_radius).any():
            raise NoConjugateFlankError(
                "the instantaneous centre P stays inside the CS base circle "
                f"(max |OP| = {np.nanmax(rho):.4f} mm ≤ R_b = {space.base_radius:.4f} mm), so no common "
                "normal through P touches the involute's base circle",
                "deformation.deviation_coefficient (λ): raise it",
            )
        rho_axis = float(np.hypot(*curve.pose(0.0).instant_centre))
        if rho_axis < space.base_radius:
            raise NoConjugateFlankError(
                "at the major axis the instantaneous centre P lies inside the CS base circle "
                f"(|OP| = {rho_axis:.4f} mm < R_b = {space.base_radius:.4f} mm), and where it leaves it "
                "the contact point falls off the real CS flank",
                "deformation.deviation_coefficient (λ): raise it",
            )
        raise NoConjugateFlankError(
            "the contact point never lies on the real CS flank between the tip radius "
            f"{space.tip_radius:.4f} mm and the root radius {space.root_radius:.4f} mm",
            "circular_spline.eccentric_distance, circular_spline.profile_shift or the CS tip diameter",
        )
    idx = np.nonzero(ok)[0]
    runs = np.split(idx, np.nonzero(np.diff(idx) > 1)[0] + 1)
    if len(runs) > 1:
        spans = ", ".join(f"{np.degrees(grid[r[0]]):.2f}°..{np.degrees(grid[r[-1]]):.2f}°" for r in runs)
        raise NoConjugateFlankError(
            f"the contact on the CS flank is interrupted (θ-runs {spans}); the FS flank would be in pieces",
            "deformation.deviation_coefficient (λ) or circular_spline.eccentric_distance",
        )
    first, last = runs[0][0], runs[0][-1]

    def margin_at(t):
        return float(contact_geometry(curve, space, np.array([t]), flank).margin[0])

    start = grid[first] if first == 0 else brentq(margin_at, grid[first - 1], grid[first], xtol=1e-15)
    end = grid[last] if last == grid.size - 1 else brentq(margin_at, grid[last], grid[last + 1], xtol=1e-15)
    if not end > start:
        raise NoConjugateFlankError(
            "the contact on the CS flank shrinks to a single position",
            "deformation.deviation_coefficient (λ) or circular_spline.eccentric_distance",
        )
    return start, end


def solve_flank(params: ProfileParameters, side: str = "left", curve: PitchCurve | None = None) -> ConjugateFlank:
    """The conjugate FS flank for one side, sampled with ``params.flank_points`` points.

    Raises:
        NoConjugateFlankError: when no conjugate flank exists (says why and what to change).
    """
    flank = {"left": LEFT, "right": RIGHT}[side]
    curve = curve or PitchCurve(params)
    space = CsToothSpace(params)
    start, end = _engagement_interval(curve, space, flank, central_branch(curve))
    theta = np.linspace(start, end, max(int(params.flank_points), 2))
    geo = contact_geometry(curve, space, theta, flank)
    u, v = geo.pose.to_tooth_frame(geo.x_c, geo.y_c)
    _check_simple(u, v, side)
    return ConjugateFlank(side, theta, geo.pose.phi, u, v, geo.x_c, geo.y_c, geo.roll)


def _check_simple(u, v, side):
    """A manufacturable flank runs one way up the tooth; a cusp means undercut."""
    dv = np.diff(v)
    if not (np.all(dv > 0) or np.all(dv < 0)):
        raise NoConjugateFlankError(
            f"the {side} conjugate flank turns back on itself (a cusp: the tooth would be undercut)",
            "deformation.deviation_coefficient (λ) or circular_spline.profile_shift",
        )


def solve_flanks(params: ProfileParameters) -> tuple[ConjugateFlank, ConjugateFlank]:
    """Left and right conjugate flanks (the right one solved with the lower signs, not mirrored)."""
    curve = PitchCurve(params)
    return solve_flank(params, "left", curve), solve_flank(params, "right", curve)
