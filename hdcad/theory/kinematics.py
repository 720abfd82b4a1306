"""Kinematics of the elliptically deformed flexspline (eqs 5-19 of the seed paper).

Frames (THEORY.md §3):

- x-y: circular-spline (CS) frame, origin at the CS centre; +y through the centre of the CS
  tooth space that the studied FS tooth occupies at φ = 0.
- X-Y: wave-generator (WG) frame, Y along the major axis; it coincides with x-y at φ = 0.
- M-u-v: the tooth frame, origin M on the neutral line, v along the outward normal of the
  pitch curve (the tooth axis), u = v turned by −90°.

Symbols (each defined once here):

- θ [rad]: polar angle of the tooth origin M in the WG frame, counter-clockwise from the major
  axis; θ < 0 is the approach side.
- φ [rad]: rotation of the WG relative to the CS, clockwise positive.
- r(θ) = d/2 + (δ/2)·cos 2θ [mm]: the deformed pitch curve (eq 8), d = d_of with the paper's
  arc length (eq 12).
- μ [rad]: tilt of the pitch-curve normal from the radius, tan μ = −r'/r (eq 14).
- Ψ [rad]: orientation of the tooth axis v in the CS frame, counter-clockwise from +y (eq 13).
- P = (x_p, y_p) [mm]: instantaneous centre of the tooth frame relative to the CS (eq 15).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.optimize import brentq

from .parameters import ArcLengthModel, ProfileParameters

_FOURIER_SAMPLES = 256  # samples per period for the spectral arc length (exact to round-off)


@dataclass(frozen=True)
class ToothPose:
    """Pose of the tooth frame in the CS frame and its θ-derivatives (arrays over θ)."""

    theta: np.ndarray
    phi: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    psi: np.ndarray
    dx_m: np.ndarray
    dy_m: np.ndarray
    dpsi: np.ndarray
    dphi: np.ndarray

    @property
    def instant_centre(self) -> tuple[np.ndarray, np.ndarray]:
        """(x_p, y_p) of eq 15: x_p = x_m − dy_m/dΨ, y_p = y_m + dx_m/dΨ.

        Infinite where dΨ/dθ = 0 (the tooth translates for an instant).
        """
        with np.errstate(divide="ignore", invalid="ignore"):
            return self.x_m - self.dy_m / self.dpsi, self.y_m + self.dx_m / self.dpsi

    def to_tooth_frame(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """CS-frame points to (u, v) in the tooth frame (eq 30)."""
        dx, dy = x - self.x_m, y - self.y_m
        c, s = np.cos(self.psi), np.sin(self.psi)
        return dx * c + dy * s, dy * c - dx * s

    def to_cs_frame(self, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Tooth-frame points (u, v) to the CS frame (inverse of eq 30)."""
        c, s = np.cos(self.psi), np.sin(self.psi)
        return self.x_m + u * c - v * s, self.y_m + u * s + v * c


class PitchCurve:
    """The deformed FS neutral line r(θ) and the relation φ(θ) between WG angle and tooth position.

    Args:
        params: the profile parameters; uses d_of, δ, i and the arc-length model.

    With :attr:`ArcLengthModel.PAPER` (default) the arc length is ∫ r dθ and d = d_of (eqs 11-12, 17-19):
    φ = (1/i)·(θ + δ/(2·d_of)·sin 2θ). With :attr:`ArcLengthModel.EXACT`, s = ∫ √(r² + r'²) dθ is
    integrated spectrally and d is solved so that the neutral line keeps the length π·d_of.
    In both, s = (d_or/2)·φ (eq 5).
    """

    def __init__(self, params: ProfileParameters):
        self.params = params
        self.delta = params.radial_deformation
        self.ratio = params.ratio
        self.d_of = params.fs_pitch_diameter
        self.d_or = params.cs_relative_pitch_diameter
        self.model = ArcLengthModel(params.arc_length)
        if self.model is ArcLengthModel.PAPER:
            self.mean_diameter = self.d_of
        else:
            self.mean_diameter = self._solve_exact_mean_diameter()

    # ---- r(θ) and its derivatives ----
    def radius(self, theta):
        return 0.5 * self.mean_diameter + 0.5 * self.delta * np.cos(2.0 * theta)

    def dradius(self, theta):
        return -self.delta * np.sin(2.0 * theta)

    def d2radius(self, theta):
        return -2.0 * self.delta * np.cos(2.0 * theta)

    def point_wg(self, theta) -> tuple[np.ndarray, np.ndarray]:
        """(X, Y) of the pitch curve in the WG frame (θ counter-clockwise from +Y)."""
        r = self.radius(theta)
        return -r * np.sin(theta), r * np.cos(theta)

    def normal_wg(self, theta) -> tuple[np.ndarray, np.ndarray]:
        """Unit outward normal of the pitch curve in the WG frame (angle θ + μ from +Y)."""
        a = theta + self.mu(theta)
        return -np.sin(a), np.cos(a)

    def mu(self, theta):
        """μ with tan μ = −r'/r (eq 14)."""
        return np.arctan(-self.dradius(theta) / self.radius(theta))

    def dmu(self, theta):
        r, r1, r2 = self.radius(theta), self.dradius(theta), self.d2radius(theta)
        g = -r1 / r
        dg = -(r2 * r - r1 * r1) / (r * r)
        return dg / (1.0 + g * g)

    # ---- arc length and φ(θ) ----
    def _speed(self, theta, mean_diameter=None):
        """|d(point)/dθ| = √(r² + r'²) for a trial mean diameter."""
        d = self.mean_diameter if mean_diameter is None else mean_diameter
        r = 0.5 * d + 0.5 * self.delta * np.cos(2.0 * theta)
        return np.sqrt(r * r + self.dradius(theta) ** 2)

    def _solve_exact_mean_diameter(self) -> float:
        grid = np.linspace(0.0, np.pi, _FOURIER_SAMPLES, endpoint=False)

        def length_error(d):  # mean speed × 2π − π·d_of
            return 2.0 * np.pi * float(np.mean(self._speed(grid, d))) - np.pi * self.d_of

        lo, hi = self.d_of - 2.0 * abs(self.delta) - 1e-9, self.d_of + 1e-9
        return brentq(length_error, lo, hi, xtol=1e-14, rtol=1e-15)

    @cached_property
    def _speed_fourier(self) -> tuple[float, np.ndarray]:
        """Cosine coefficients of the even, π-periodic speed: c0 + Σ c_k cos 2kθ."""
        n = _FOURIER_SAMPLES
        grid = np.arange(n) * np.pi / n
        coeffs = np.fft.rfft(self._speed(grid)).real / n
        return float(coeffs[0]), 2.0 * coeffs[1 : n // 2]

    def arc_length(self, theta):
        """s(θ) from the major axis along the pitch curve [mm]."""
        theta = np.asarray(theta, dtype=float)
        if self.model is ArcLengthModel.PAPER:
            return 0.5 * self.mean_diameter * theta + 0.25 * self.delta * np.sin(2.0 * theta)
        c0, ck = self._speed_fourier
        k = np.arange(1, ck.size + 1)
        return c0 * theta + np.sin(2.0 * np.multiply.outer(theta, k)) @ (ck / (2.0 * k))

    def darc_length(self, theta):
        theta = np.asarray(theta, dtype=float)
        if self.model is ArcLengthModel.PAPER:
            return self.radius(theta)
        return self._speed(theta)

    def phi(self, theta):
        """φ(θ) = s(θ)/(d_or/2) (eqs 5, 17-19)."""
        return self.arc_length(theta) / (0.5 * self.d_or)

    def dphi(self, theta):
        return self.darc_length(theta) / (0.5 * self.d_or)

    def theta_of_phi(self, phi):
        """Inverse of φ(θ), vectorised Newton iteration (φ is strictly increasing)."""
        phi = np.asarray(phi, dtype=float)
        theta = phi * self.ratio
        for _ in range(30):
            step = (self.phi(theta) - phi) / self.dphi(theta)
            theta = theta - step
            if np.all(np.abs(step) < 1e-15):
                break
        return theta

    # ---- pose of the tooth frame ----
    def pose(self, theta) -> ToothPose:
        """Tooth origin M, orientation Ψ (eq 13) and their θ-derivatives."""
        theta = np.asarray(theta, dtype=float)
        r, dr = self.radius(theta), self.dradius(theta)
        phi, dphi = self.phi(theta), self.dphi(theta)
        beta, dbeta = theta - phi, 1.0 - dphi
        sb, cb = np.sin(beta), np.cos(beta)
        return ToothPose(
            theta=theta,
            phi=phi,
            x_m=-r * sb,
            y_m=r * cb,
            psi=beta + self.mu(theta),
            dx_m=-dr * sb - r * cb * dbeta,
            dy_m=dr * cb - r * sb * dbeta,
            dpsi=dbeta + self.dmu(theta),
            dphi=dphi,
        )


def centrodes(curve: PitchCurve, theta) -> dict[str, np.ndarray]:
    """The two rolling-contact curves (Figs 3, 6): P in the CS frame and in the tooth frame.

    Also the loci used in the figures: L_m (M in the CS frame is trivial) and L_o' (eq 16, the
    undeformed FS centre seen from the tooth frame, centred with d_of/2 as THEORY.md §2 says).
    """
    pose = curve.pose(theta)
    x_p, y_p = pose.instant_centre
    u_p, v_p = pose.to_tooth_frame(x_p, y_p)
    u_o, v_o = pose.to_tooth_frame(np.zeros_like(pose.theta), np.zeros_like(pose.theta))
    mu = curve.mu(pose.theta)
    r = curve.radius(pose.theta)
    return {
        "theta": pose.theta,
        "phi": pose.phi,
        "x_p": x_p,
        "y_p": y_p,
        "u_p": u_p,
        "v_p": v_p,
        "u_cs_centre": u_o,
        "v_cs_centre": v_o,
        "x_o_prime": -r * np.sin(mu),
        "y_o_prime": -r * np.cos(mu) + 0.5 * curve.d_of,
    }
