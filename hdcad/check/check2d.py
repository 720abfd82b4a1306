"""The 2D meshing check over the WG cycle with manifold3d ``CrossSection`` booleans.

At each WG angle φ:

- ``overlap_area_mm2``: area of (deformed FS tooth ring with its bore) ∩ (CS ring), manifold3d;
- ``min_clearance_mm``: the smallest Euclidean distance between the FS and CS outlines near the
  engagement (0 where teeth touch), from a k-d tree on the densified CS outline;
- ``backlash_arcsec``: how far the FS can turn either way, rigidly about the CS centre, before it
  touches the CS: (counter-clockwise, clockwise) in arc-seconds of the output. Exact per tooth
  from the angular gaps of :func:`hdcad.theory.meshing.tooth_margins`.

Contact is proved, not assumed (after py_gearworks): at sampled angles the FS is nudged by the
backlash plus ``nudge_arcsec`` each way, and the overlap must then be positive.

Cost (each step exact; the figures are the paper design's at 360 angles): the booleans use pie
slices of the FS over its engaged runs of teeth against CS sectors (:meth:`MeshingCheck2D.windows`).
The CS ring repeats every pitch 2π/Zr, so a sector over pitches j0..j1 is the sector over
0..(j1 − j0) turned by j0 pitches: the pie is turned back by j0 pitches instead and meets one of a
few cached sectors (building a 5,900-vertex sector took as long as the boolean, and the sector
under the moving engagement changes at every angle). Pie vertices inside the disc of the
engagement radius (the CS tip circle less the clearance range, where no CS material is) are
dropped but for the two ends of each run inside it: the chord that replaces such a run stays in
that convex disc, so the intersection does not change (2,962 → 1,713 vertices). The engaged teeth
of many angles are placed in one vectorised step (:meth:`MeshingCheck2D.chains`). The clearance
query first bounds the distance by four times the previous angle's clearance (at least 1 % of the
clearance range), which returns the same minimum when any point is that close and prunes the k-d
tree search (a second query with the full range runs when none is); the points are turned back to
their nearest CS space, so the tree holds three pitches of the CS outline, not all of it. Tooth
states φ + 2πk/Zr recur across the angles (at 360 angles and Zr = 162 only 6,412 of the 57,600
are distinct), so the per-tooth margins are evaluated once per distinct state.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import manifold3d
import numpy as np
from scipy.spatial import cKDTree

from ..theory.kinematics import PitchCurve
from ..theory.meshing import (
    deformed_bore,
    deformed_fs_outline,
    engaged_chains,
    tooth_margins,
    tooth_state_phis,
)
from ..theory.tooth import CsTooth, FsTooth, place_points

ARCSEC = math.pi / (180.0 * 3600.0)


@dataclass(frozen=True)
class CheckSettings:
    angles: int = 360
    """WG angles over a full revolution."""
    overlap_tolerance_mm2: float = 1e-6
    """Overlap below this is numerical contact, not interference."""
    penetration_tolerance_mm: float = 1e-5
    """Per-tooth penetration (exact, from the angular gaps) above this is interference."""
    max_backlash_arcsec: float = 60.0
    """A WG angle with more play than this on either side counts as 'no contact'."""
    nudge_arcsec: float = 2.0
    nudge_angles: int = 12
    """How many of the angles get the nudge test (evenly spread)."""
    flank_points: int = 31
    cs_flank_points: int | None = None
    """None: the outline's own resolution. CS flank chords bulge into the space (air), so a coarse
    CS polygon shows false overlap at exact contact (31 points gave 2e-6 mm² at m = 1.25)."""
    arc_points: int = 5
    bore_depth: float | None = None
    """Neutral line to FS bore [mm] (the pipeline passes the cup's); None = 1.5 × (neutral line to root) + 0.5·m."""


def _cross_section(contours):
    return manifold3d.CrossSection([np.ascontiguousarray(c, dtype=np.float64) for c in contours])


class MeshingCheck2D:
    """Holds the static CS ring and computes the per-angle quantities."""

    def __init__(self, curve: PitchCurve, fs: FsTooth, cs: CsTooth, settings: CheckSettings = CheckSettings()):
        self.curve, self.cs, self.settings = curve, cs, settings
        # the check's own polygon resolution: chords of ≤ 0.03 mm on nearly straight flanks
        # stay within about 0.05 µm of the curve
        frame = fs.outline.polyline(settings.flank_points, settings.arc_points)
        frame = np.vstack([frame, fs.outline.segments[-1].end]) - [0.0, 0.5 * curve.params.fs_pitch_diameter]
        self.fs = dataclasses.replace(fs, tooth_frame=frame)
        self.fs_exact = fs  # full resolution, for the per-tooth gaps and penetration
        params = curve.params
        inner = cs.outline.ring_polygon(settings.cs_flank_points, settings.arc_points)
        r_out = cs.boundary_radius[-1] + 2.0 * params.module
        self._r_out = r_out
        pitch = cs.outline.polyline(settings.cs_flank_points, settings.arc_points)
        self._cs_pitch = np.vstack([pitch, cs.outline.segments[-1].end])
        self._cs_pitch_angle = 2.0 * math.pi / cs.outline.tooth_count
        self._sectors: dict[int, manifold3d.CrossSection] = {}
        ring_angle = np.linspace(0, 2 * math.pi, 720, endpoint=False)
        outer = np.column_stack([-r_out * np.sin(ring_angle), r_out * np.cos(ring_angle)])
        self.cs_section = _cross_section([outer, inner[::-1]])  # outer CCW, toothed hole CW
        self.bore_depth = (
            settings.bore_depth
            if settings.bore_depth is not None
            else 1.5 * max(fs.root_height, 0.0) + 0.5 * params.module
        )
        # the densified CS outline of pitches −1..1 about +y: the outline repeats every pitch, so a
        # point turned back by the whole pitches to its nearest space centre has the same nearest
        # samples there (the clearance range, 0.25 m, is far less than a pitch at the CS tip)
        dense = _densify(np.vstack([inner, inner[:1]]), 0.002)
        near_space = np.abs(np.arctan2(-dense[:, 0], dense[:, 1])) <= 1.5 * self._cs_pitch_angle
        self._tree = cKDTree(dense[near_space])
        self.clearance_range = 0.25 * params.module
        """Clearances larger than this are reported as None (nothing that close)."""
        self._engage_radius = cs.boundary_radius[0] - self.clearance_range
        r0 = curve.radius(0.0)
        self._reach = float(np.hypot(self.fs.tooth_frame[:, 0], self.fs.tooth_frame[:, 1] + r0).max() - r0)
        """Largest distance of a check-frame tooth point beyond its pitch point's radius, as in
        :func:`hdcad.theory.meshing.engaged_teeth` [mm]."""

    def fs_section(self, phi: float, rotation: float = 0.0):
        outer = deformed_fs_outline(self.curve, self.fs, phi, rotation)
        bore = deformed_bore(self.curve, self.bore_depth, phi, rotation=rotation)
        return _cross_section([outer, bore]), outer

    def overlap_area(self, phi: float, rotation: float = 0.0) -> float:
        """FS ∩ CS area at WG angle φ (windowed where that is exact, else the full rings)."""
        windows = self.windows(phi, rotation)
        if windows is None:
            section, _ = self.fs_section(phi, rotation)
            return float((section ^ self.cs_section).area())
        pairs, _ = windows
        return float(sum((pie ^ sector).area() for pie, sector in pairs))

    def engaged(self, phis: np.ndarray) -> np.ndarray:
        """Which FS teeth can reach the engagement radius at each WG angle, (len(phis), Zf) bool.

        The bound of :func:`hdcad.theory.meshing.engaged_teeth` (r(θ_k) + the tooth's reach),
        evaluated for all angles at once.
        """
        params = self.curve.params
        theta = self.curve.theta_of_phi(
            tooth_state_phis(np.asarray(phis, dtype=float), params.fs_tooth_count, params.cs_tooth_count)
        )
        return self.curve.radius(theta) + self._reach >= self._engage_radius

    def windows(self, phi: float, rotation: float = 0.0):
        """([(FS pie, CS sector) per engaged run], engaged FS points), or None.

        Teeth that cannot reach the CS tip circle (less the clearance range) cannot overlap the CS
        or come within the clearance range, so the booleans need only pie slices of the FS over
        the engaged runs (closed through the centre, all of it FS material or bore inside the CS
        tip circle) against CS sectors one pitch wider. Each pie is turned back by the whole CS
        pitches j0 at which its sector starts and paired with the cached sector from pitch 0 (see
        the module docstring); the engaged FS points are returned in place. Exact; None when a run
        is too long for a pie slice (then the full rings are used).
        """
        engaged = self.engaged(np.array([phi]))[0]
        return self._windows_of(engaged_chains(self.curve, self.fs, phi, engaged, rotation))

    def _windows_of(self, chains: list[np.ndarray]):
        """:meth:`windows` from the engaged chains of one angle."""
        zf = self.fs.outline.tooth_count
        if not chains or any(len(c) > (zf // 3) * len(self.fs.tooth_frame) for c in chains):
            return None if chains else ([], np.empty((0, 2)))
        pairs = []
        pitch = self._cs_pitch_angle
        for chain in chains:
            a0 = math.atan2(-chain[0, 0], chain[0, 1])
            a1 = a0 + (math.atan2(-chain[-1, 0], chain[-1, 1]) - a0) % (2.0 * math.pi)
            j0, j1 = math.floor(a0 / pitch) - 1, math.ceil(a1 / pitch) + 1
            pairs.append((self._pie(chain, -j0 * pitch), self._cs_sector(j1 - j0)))
        return pairs, np.vstack(chains)

    def chains(self, phis: np.ndarray, engaged: np.ndarray) -> list[list[np.ndarray]]:
        """:func:`hdcad.theory.meshing.engaged_chains` for several WG angles at once: per angle, the
        FS outline over each cyclic run of engaged teeth (rows of ``engaged``), counter-clockwise.

        The same placement (tooth k at φ: pose(θ(φ + 2πk/Zr)) turned by 2πk/Zr) with one Newton
        solve and one placement for every engaged tooth of every angle.
        """
        zf, zr = self.fs.outline.tooth_count, self.curve.params.cs_tooth_count
        rows, ks = np.nonzero(engaged)
        turn = 2.0 * math.pi * ks / zr
        pose = self.curve.pose(self.curve.theta_of_phi(np.asarray(phis, dtype=float)[rows] + turn))
        pts = self.fs.tooth_frame
        x, y = place_points(pose, pts[:, 0], pts[:, 1])
        c, s = np.cos(turn)[:, None], np.sin(turn)[:, None]
        x, y = x * c - y * s, x * s + y * c
        bounds = np.searchsorted(rows, np.arange(len(phis) + 1))
        out = []
        for j in range(len(phis)):
            lo, hi = bounds[j], bounds[j + 1]
            row = engaged[j]
            at = {int(k): lo + i for i, k in enumerate(ks[lo:hi])}
            starts = [k for k in at if not row[(k - 1) % zf]] or ([0] if at else [])
            chains = []
            for k0 in starts:
                run = [k0]
                while row[(run[-1] + 1) % zf] and len(run) < zf:
                    run.append((run[-1] + 1) % zf)
                idx = [at[k] for k in run]
                body = np.column_stack([x[idx, :-1].ravel(), y[idx, :-1].ravel()])
                chains.append(np.vstack([body, [x[idx[-1], -1], y[idx[-1], -1]]]))
            out.append(chains)
        return out

    def _pie(self, chain: np.ndarray, turn: float) -> manifold3d.CrossSection:
        """The pie slice of one engaged run (closed through the centre) turned by ``turn`` [rad],
        without the vertices inside the engagement disc but the ends of each run inside it."""
        inside = np.hypot(chain[:, 0], chain[:, 1]) < self._engage_radius
        keep = ~inside
        keep[1:] |= ~inside[:-1]
        keep[:-1] |= ~inside[1:]
        keep[0] = keep[-1] = True
        pts = chain[keep]
        c, s = math.cos(turn), math.sin(turn)
        turned = np.column_stack([pts[:, 0] * c - pts[:, 1] * s, pts[:, 0] * s + pts[:, 1] * c])
        return _cross_section([np.vstack([turned, [[0.0, 0.0]]])])

    def _cs_sector(self, span: int) -> manifold3d.CrossSection:
        """CS material from pitch 0 to pitch ``span`` as a CrossSection (cached: the CS does not move)."""
        if span not in self._sectors:
            self._sectors[span] = _cross_section([self._cs_sector_polygon(0, span)])
        return self._sectors[span]

    def _cs_sector_polygon(self, j0: int, j1: int) -> np.ndarray:
        """CS material from pitch j0 to pitch j1 (counter-clockwise), up to the outer radius."""
        js = np.arange(j0, j1 + 1)
        ang = js[:, None] * self._cs_pitch_angle
        x, y = self._cs_pitch[None, :-1, 0], self._cs_pitch[None, :-1, 1]
        c, s = np.cos(ang), np.sin(ang)
        inner = np.column_stack([(x * c - y * s).ravel(), (x * s + y * c).ravel()])
        last = self._cs_pitch[-1]
        a_end = ang[-1, 0]
        inner = np.vstack(
            [
                inner,
                [
                    last[0] * math.cos(a_end) - last[1] * math.sin(a_end),
                    last[0] * math.sin(a_end) + last[1] * math.cos(a_end),
                ],
            ]
        )
        a_first = math.atan2(-inner[0, 0], inner[0, 1])
        a_last = a_first + (math.atan2(-inner[-1, 0], inner[-1, 1]) - a_first) % (2.0 * math.pi)
        arc = np.linspace(a_last, a_first, max(8, int((a_last - a_first) / 0.01)))
        outer = np.column_stack([-self._r_out * np.sin(arc), self._r_out * np.cos(arc)])
        return np.vstack([inner, outer])[::-1]  # counter-clockwise

    def min_clearance(self, outer: np.ndarray, guess: float | None = None) -> float:
        """Smallest distance [mm] of the FS points beyond the engagement radius to the densified CS
        outline (each point turned back to the space nearest to it); inf when none is within the
        clearance range.

        Args:
            guess: a likely clearance (e.g. the previous angle's): the k-d tree is first queried
                within 4 × guess (at least 1 % of the clearance range), which gives the same
                minimum when any point is that close and is searched several times faster.
        """
        near = outer[np.hypot(outer[:, 0], outer[:, 1]) > self._engage_radius]
        if near.size == 0:
            return math.inf
        back = np.round(np.arctan2(-near[:, 0], near[:, 1]) / self._cs_pitch_angle) * self._cs_pitch_angle
        c, s = np.cos(back), np.sin(back)
        near = np.column_stack([near[:, 0] * c + near[:, 1] * s, near[:, 1] * c - near[:, 0] * s])
        first = max(4.0 * guess if guess is not None and math.isfinite(guess) else 0.0, 0.01 * self.clearance_range)
        if first < self.clearance_range:
            dist, _ = self._tree.query(near, distance_upper_bound=first)
            if np.isfinite(dist).any():
                return float(dist.min())
        dist, _ = self._tree.query(near, distance_upper_bound=self.clearance_range)
        return float(dist.min())

    def backlash(self, phis: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(ccw, cw) play [rad] and penetration [mm] per angle: the extremes over the teeth of
        :func:`hdcad.theory.meshing.tooth_margins`, each distinct tooth state evaluated once."""
        params = self.curve.params
        states = tooth_state_phis(phis, params.fs_tooth_count, params.cs_tooth_count)
        flat = states.ravel()
        # states equal to within 1e-12 rad (the same state reached from different angles) share one evaluation
        _, first, inverse = np.unique(np.round(flat * 1e12), return_index=True, return_inverse=True)
        ccw, cw, pen = tooth_margins(self.curve, self.fs_exact, self.cs, flat[first])
        inverse = inverse.reshape(states.shape)
        return ccw[inverse].min(axis=1), cw[inverse].min(axis=1), pen[inverse].max(axis=1)

    def run(self) -> dict:
        s = self.settings
        phis = np.linspace(0.0, 2 * math.pi, s.angles, endpoint=False)
        areas, clearances = np.empty(s.angles), np.empty(s.angles)
        engaged = self.engaged(phis)
        # the engaged teeth of a block of angles are placed at once; the block keeps that below
        # about 2 million points
        block = max(1, 2_000_000 // (engaged.shape[1] * len(self.fs.tooth_frame)))
        guess = None
        for b0 in range(0, s.angles, block):
            for j, chains in enumerate(self.chains(phis[b0 : b0 + block], engaged[b0 : b0 + block]), start=b0):
                windows = self._windows_of(chains)
                if windows is None:
                    section, outer = self.fs_section(phis[j])
                    areas[j] = (section ^ self.cs_section).area()
                else:
                    pairs, outer = windows
                    areas[j] = sum((pie ^ sector).area() for pie, sector in pairs)
                clearances[j] = guess = self.min_clearance(outer, guess)
        ccw, cw, penetration = self.backlash(phis)
        nudges = []
        for j in np.linspace(0, s.angles - 1, min(s.nudge_angles, s.angles)).astype(int):
            row = {"wg_angle_deg": math.degrees(phis[j])}
            for name, play, sign in (("ccw", ccw[j], +1), ("cw", cw[j], -1)):
                turn = sign * (max(play, 0.0) + s.nudge_arcsec * ARCSEC)
                row[f"overlap_{name}_mm2"] = self.overlap_area(float(phis[j]), turn) if math.isfinite(play) else 0.0
            nudges.append(row)
        return self._report(phis, areas, clearances, ccw, cw, penetration, nudges)

    def _report(self, phis, areas, clearances, ccw, cw, penetration, nudges) -> dict:
        s = self.settings
        backlash = np.column_stack([ccw, cw]) / ARCSEC
        max_area = float(areas.max())
        reasons = []
        if max_area > s.overlap_tolerance_mm2:
            j = int(areas.argmax())
            reasons.append(
                f"the FS interferes with the CS: overlap {max_area:.4g} mm² at WG angle {math.degrees(phis[j]):.2f}°"
            )
        max_pen = float(penetration.max())
        if max_pen > s.penetration_tolerance_mm and max_area <= s.overlap_tolerance_mm2:
            j = int(penetration.argmax())
            reasons.append(
                f"the FS enters the CS by {max_pen * 1000:.3f} µm at WG angle {math.degrees(phis[j]):.2f}° "
                "(an overlap too thin to show as area)"
            )
        play = np.nan_to_num(np.maximum(backlash, 0.0), posinf=1e12)
        worst = float(play.max())
        if worst > s.max_backlash_arcsec:
            j = int(np.unravel_index(play.argmax(), play.shape)[0])
            side = "counter-clockwise" if play[j, 0] >= play[j, 1] else "clockwise"
            reasons.append(
                f"the FS makes no contact {side} at WG angle {math.degrees(phis[j]):.2f}° "
                f"(play {min(worst, 1e9):.1f} arcsec > {s.max_backlash_arcsec} arcsec)"
            )
        unproven = [n for n in nudges if min(n["overlap_ccw_mm2"], n["overlap_cw_mm2"]) <= 0.0]
        if unproven and not reasons:
            reasons.append(f"nudging the FS past its backlash made no overlap at {len(unproven)} angle(s)")
        finite = lambda a: [None if not math.isfinite(x) else float(x) for x in a]  # noqa: E731
        return {
            "wg_angle_deg": [math.degrees(p) for p in phis],
            "overlap_area_mm2": [float(a) for a in areas],
            "min_clearance_mm": finite(clearances),
            "backlash_arcsec": [finite(row) for row in backlash],
            "penetration_mm": [float(p) for p in penetration],
            "nudge": nudges,
            "summary": {
                "angles": s.angles,
                "max_overlap_area_mm2": max_area,
                "max_penetration_mm": max_pen,
                "min_clearance_mm": float(np.min(clearances)),
                "max_backlash_arcsec": min(worst, 1e12),
                "max_tip_height": self.fs.tip_height_limit,
                "tip_height": self.fs.tip_height,
                "passed": not reasons,
                "reason": "; ".join(reasons) if reasons else None,
            },
        }


def _densify(polyline: np.ndarray, spacing: float) -> np.ndarray:
    """Points along a polyline at most ``spacing`` apart (the vertices included, the last excluded)."""
    seg = np.diff(polyline, axis=0)
    n = np.maximum(np.ceil(np.hypot(seg[:, 0], seg[:, 1]) / spacing).astype(int), 1)
    t = np.concatenate([np.arange(k) / k for k in n])
    start = np.repeat(polyline[:-1], n, axis=0)
    return start + t[:, None] * np.repeat(seg, n, axis=0)
