"""Dimensions of the cup-type harmonic-drive parts, and the deformed wave-generator outlines.

Pure numpy: no CAD kernel is imported here. All lengths in millimetres.

Symbols:

- d_of [mm]: FS pitch diameter, the neutral line (v = 0 of the tooth frame) before deformation.
- m [mm]: module.
- r(θ) [mm]: the deformed neutral line (:class:`hdcad.theory.kinematics.PitchCurve`); the
  neutral line keeps its normals when deformed (paper assumptions b-d), so a curve at a fixed
  normal distance *inside* the undeformed neutral line maps onto the inward normal offset of r(θ)
  by the same distance.
- FS bore: the inner cylinder of the toothed rim, diameter ``root_diameter − 2·rim_thickness``.
  The flexible bearing's outer race sits in it, so the bearing outer diameter must match it.

The default-size rules below are engineering rules of thumb for cup-type drives (the ratios of
the common catalogue drives, rounded); they are starting values, not a strength calculation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from ..errors import SpecError

ISO_CLEARANCE_HOLES = ((2.0, 2.4), (2.5, 2.9), (3.0, 3.4), (4.0, 4.5), (5.0, 5.5), (6.0, 6.6), (8.0, 9.0), (10.0, 11.0))
"""(thread, medium clearance hole diameter) after ISO 273, mm."""

_HOLE_FIT_TOLERANCE = 1e-9


def _round(value: float, step: float = 0.01) -> float:
    return round(round(value / step) * step, 6)


def _clearance_hole_for(radial_room: float) -> float:
    """Largest ISO 273 medium clearance hole not wider than 45 % of the radial room (min M2)."""
    best = ISO_CLEARANCE_HOLES[0][1]
    for _, hole in ISO_CLEARANCE_HOLES:
        if hole <= 0.45 * radial_room:
            best = hole
    return best


def _need(condition: bool, key: str, value: object, reason: str) -> None:
    if not condition:
        raise SpecError(reason, key=key, value=value)


# --------------------------------------------------------------------------------------------
# Flexspline cup
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class CupDimensions:
    """The flexspline cup as manufactured (undeformed).

    Frame: axis Z, the closed end (diaphragm outer face) at z = 0, the open end (toothed rim) at
    z = :attr:`cup_length`; the toothed rim spans z ∈ [cup_length − face_width, cup_length].

    Default rules (:meth:`default_for`, d = d_of, m = module):

    - ``rim_thickness`` (under the tooth root) = max(0.5·m, 0.012·d), or, when the bearing is
      known, (root diameter − bearing outer diameter)/2 so that the bore is the bearing seat.
      Validated: rim ≥ max(0.5·m, 0.006·d) (thinner rims crack at the root, Ivanov's range is
      0.01-0.02·d).
    - ``face_width`` = 0.15·d (b ≈ 0.1-0.2·d).
    - ``wall_thickness`` = 0.7·rim (the wall is thinner than the rim for compliance; ≤ rim).
    - ``cup_length`` = 0.8·d (cup drives use L/d ≈ 0.7-1.0; shorter cups raise the coning stress).
    - ``diaphragm_thickness`` = max(wall, 0.016·d).
    - ``hub_diameter`` = 0.4·d, ``hub_thickness`` = 0.08·d (the hub stands inside the cup).
    - ``bore_diameter`` (hub bore) = 0.16·d.
    - ``bolt_circle_diameter`` = midway between hub bore and hub rim; ``bolt_count`` = 8 (6 for
      d < 40 mm); ``bolt_hole_diameter`` = the largest ISO 273 medium clearance hole not wider
      than 45 % of the radial hub room.
    - ``fillet_radius`` (inside, wall to diaphragm) = 0.025·d; the outside corner gets
      fillet_radius + wall_thickness so the wall keeps its thickness round the bend.

    Attributes (mm unless stated):
        root_diameter: FS tooth root diameter (from the outline), defines the rim.
        face_width, rim_thickness, wall_thickness, cup_length, diaphragm_thickness,
        hub_diameter, hub_thickness, bore_diameter, bolt_circle_diameter, bolt_count [-],
        bolt_hole_diameter, fillet_radius: as named.
        pitch_diameter: d_of, kept for the validation rules.
        module: m, kept for the validation rules.
    """

    pitch_diameter: float
    module: float
    root_diameter: float
    face_width: float
    rim_thickness: float
    wall_thickness: float
    cup_length: float
    diaphragm_thickness: float
    hub_diameter: float
    hub_thickness: float
    bore_diameter: float
    bolt_circle_diameter: float
    bolt_count: int
    bolt_hole_diameter: float
    fillet_radius: float

    KEY = "flexspline.cup"

    @property
    def inner_diameter(self) -> float:
        """FS bore: root diameter − 2·rim thickness (the bearing seat)."""
        return self.root_diameter - 2.0 * self.rim_thickness

    @property
    def minimum_rim_thickness(self) -> float:
        return max(0.5 * self.module, 0.006 * self.pitch_diameter)

    @classmethod
    def default_for(
        cls,
        fs_pitch_diameter: float,
        module: float,
        root_diameter: float | None = None,
        bearing_outer_diameter: float | None = None,
        **overrides,
    ) -> "CupDimensions":
        """Defaults from d_of and m (rules in the class docstring), then ``overrides``, validated.

        Args:
            fs_pitch_diameter: d_of [mm].
            module: m [mm].
            root_diameter: FS root diameter [mm]; default d_of − 2·m.
            bearing_outer_diameter: if given, the rim is sized so that the bore equals it.
            **overrides: any field by name.
        Raises:
            SpecError: a dimension breaks a rule (key ``flexspline.cup.<field>``).
        """
        d, m = float(fs_pitch_diameter), float(module)
        root = d - 2.0 * m if root_diameter is None else float(root_diameter)
        if bearing_outer_diameter is not None:
            rim = 0.5 * (root - float(bearing_outer_diameter))
        else:
            rim = max(0.5 * m, 0.012 * d)
        rim = overrides.pop("rim_thickness", rim)
        wall = overrides.pop("wall_thickness", 0.7 * rim)
        hub_d = _round(0.4 * d)
        bore = _round(0.16 * d)
        hub_d = overrides.pop("hub_diameter", hub_d)
        bore = overrides.pop("bore_diameter", bore)
        values = dict(
            pitch_diameter=d,
            module=m,
            root_diameter=root,
            face_width=_round(0.15 * d, 0.1),
            rim_thickness=rim,
            wall_thickness=wall,
            cup_length=_round(0.8 * d, 0.1),
            diaphragm_thickness=_round(max(wall, 0.016 * d)),
            hub_diameter=hub_d,
            hub_thickness=_round(0.08 * d),
            bore_diameter=bore,
            bolt_circle_diameter=_round(0.5 * (hub_d + bore)),
            bolt_count=8 if d >= 40.0 else 6,
            bolt_hole_diameter=_clearance_hole_for(0.5 * (hub_d - bore)),
            fillet_radius=_round(0.025 * d),
        )
        values.update(overrides)
        return cls(**values).validated()

    def validated(self) -> "CupDimensions":
        """Check the rules; return self. Raises SpecError with the key path of the culprit."""
        k = self.KEY
        for name in ("face_width", "rim_thickness", "wall_thickness", "cup_length", "diaphragm_thickness",
                     "hub_diameter", "hub_thickness", "bore_diameter", "bolt_hole_diameter", "fillet_radius"):
            value = getattr(self, name)
            _need(value > 0.0 and math.isfinite(value), f"{k}.{name}", value, "must be a positive length in mm")
        rim_min = self.minimum_rim_thickness
        _need(
            self.rim_thickness >= rim_min - 1e-12,
            f"{k}.rim_thickness",
            round(self.rim_thickness, 6),
            f"the rim under the tooth root must be at least max(0.5·m, 0.006·d_of) = {rim_min:.3f} mm "
            "or the root cracks; use a smaller bearing or a thicker rim",
        )
        _need(
            self.wall_thickness <= self.rim_thickness + 1e-12,
            f"{k}.wall_thickness",
            self.wall_thickness,
            f"the cup wall may not be thicker than the rim ({self.rim_thickness:.3f} mm): it would stand "
            "proud of the tooth roots",
        )
        _need(
            self.cup_length > self.face_width + self.diaphragm_thickness + self.fillet_radius,
            f"{k}.cup_length",
            self.cup_length,
            "must exceed face width + diaphragm thickness + fillet radius",
        )
        _need(self.hub_thickness >= self.diaphragm_thickness, f"{k}.hub_thickness", self.hub_thickness,
              "the hub must be at least as thick as the diaphragm")
        _need(
            self.hub_thickness + self.fillet_radius < self.cup_length - self.face_width,
            f"{k}.hub_thickness", self.hub_thickness, "the hub reaches into the toothed rim; shorten it",
        )
        _need(self.bore_diameter < self.hub_diameter, f"{k}.bore_diameter", self.bore_diameter,
              "the hub bore must be smaller than the hub")
        room = self.inner_diameter - 2.0 * (self.fillet_radius + 0.5)
        _need(self.hub_diameter < room, f"{k}.hub_diameter", self.hub_diameter,
              f"the hub must leave room for the fillet inside the bore (< {room:.2f} mm)")
        bc, hole = self.bolt_circle_diameter, self.bolt_hole_diameter
        _need(
            self.bore_diameter + hole + 0.5 <= bc <= self.hub_diameter - hole - 0.5,
            f"{k}.bolt_circle_diameter", bc,
            "the bolt holes must keep 0.25 mm of material to the hub bore and the hub rim",
        )
        _need(isinstance(self.bolt_count, (int, np.integer)) and self.bolt_count >= 0, f"{k}.bolt_count",
              self.bolt_count, "must be a whole number ≥ 0")
        if self.bolt_count > 1:
            chord = bc * math.sin(math.pi / self.bolt_count)
            _need(chord > hole + 0.5, f"{k}.bolt_count", self.bolt_count, "bolt holes overlap their neighbours")
        flat_room = 0.5 * (self.inner_diameter - self.hub_diameter)
        _need(self.fillet_radius < min(flat_room, self.cup_length - self.face_width - self.diaphragm_thickness),
              f"{k}.fillet_radius", self.fillet_radius, "the fillet does not fit between hub, wall and rim")
        return self


# --------------------------------------------------------------------------------------------
# Circular spline ring
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class CsRingDimensions:
    """The circular-spline ring: internal teeth, a plain outer body with axial bolt holes.

    Frame: axis Z, the ring spans z ∈ [z0, z0 + face_width] (the assembly puts it on the FS rim).

    Default rules (:meth:`default_for`, d = d_of):

    - ``outer_diameter`` = root diameter + 2·max(0.12·d, 10·m) (a stiff ring: CS deflection
      adds to the WG's δ otherwise).
    - ``face_width`` = the FS face width (given) or 0.15·d.
    - ``bolt_circle_diameter`` = the middle of the body; ``bolt_count`` = 12 (8 for d < 40 mm);
      ``bolt_hole_diameter`` = the largest ISO 273 clearance hole ≤ 45 % of the body's radial room.
    - ``chamfer`` = 0.01·d (≥ 0.2 mm) on the outer edges.

    Attributes (mm): root_diameter (CS root, from the outline), outer_diameter, face_width,
    bolt_circle_diameter, bolt_count [-], bolt_hole_diameter, chamfer (0 = none).
    """

    root_diameter: float
    outer_diameter: float
    face_width: float
    bolt_circle_diameter: float
    bolt_count: int
    bolt_hole_diameter: float
    chamfer: float

    KEY = "circular_spline.ring"

    @classmethod
    def default_for(cls, fs_pitch_diameter: float, module: float, root_diameter: float,
                    face_width: float | None = None, **overrides) -> "CsRingDimensions":
        """Defaults (rules in the class docstring), then ``overrides``, validated.

        Raises:
            SpecError: key ``circular_spline.ring.<field>``.
        """
        d, m = float(fs_pitch_diameter), float(module)
        root = float(root_diameter)
        outer = overrides.pop("outer_diameter", _round(root + 2.0 * max(0.12 * d, 10.0 * m), 0.1))
        room = 0.5 * (outer - root)
        values = dict(
            root_diameter=root,
            outer_diameter=outer,
            face_width=_round(0.15 * d, 0.1) if face_width is None else float(face_width),
            bolt_circle_diameter=_round(0.5 * (root + outer)),
            bolt_count=12 if d >= 40.0 else 8,
            bolt_hole_diameter=_clearance_hole_for(room),
            chamfer=_round(max(0.2, 0.01 * d), 0.1),
        )
        values.update(overrides)
        return cls(**values).validated()

    def validated(self) -> "CsRingDimensions":
        k = self.KEY
        for name in ("outer_diameter", "face_width", "bolt_hole_diameter"):
            value = getattr(self, name)
            _need(value > 0.0 and math.isfinite(value), f"{k}.{name}", value, "must be a positive length in mm")
        _need(self.chamfer >= 0.0, f"{k}.chamfer", self.chamfer, "must be ≥ 0")
        hole, bc = self.bolt_hole_diameter, self.bolt_circle_diameter
        _need(self.outer_diameter > self.root_diameter + 2.0 * (hole + 1.0), f"{k}.outer_diameter",
              self.outer_diameter, f"leaves no room for Ø{hole} bolt holes outside the tooth roots "
              f"(need > {self.root_diameter + 2.0 * (hole + 1.0):.2f})")
        _need(self.root_diameter + hole + 1.0 <= bc <= self.outer_diameter - hole - 1.0,
              f"{k}.bolt_circle_diameter", bc, "bolt holes must keep 0.5 mm of material to the roots and the rim")
        if self.bolt_count > 1:
            chord = bc * math.sin(math.pi / self.bolt_count)
            _need(chord > hole + 0.5, f"{k}.bolt_count", self.bolt_count, "bolt holes overlap their neighbours")
        outer_room = 0.5 * (self.outer_diameter - bc - hole)
        _need(self.chamfer < min(0.5 * self.face_width, outer_room), f"{k}.chamfer", self.chamfer,
              "the chamfer would reach the bolt holes or eat half the face width")
        return self


# --------------------------------------------------------------------------------------------
# Flexible ball bearing
# --------------------------------------------------------------------------------------------
BEARING_TABLE: dict[str, tuple[float, float, float, float, int]] = {
    # designation: (bore d, outer D, width B, ball diameter, ball count)
    "3E804": (20.0, 28.0, 5.0, 2.381, 19),
    "3E805": (25.0, 35.0, 6.0, 3.175, 18),
    "3E806": (30.0, 42.0, 7.0, 3.5, 20),
    "3E807": (35.0, 47.0, 7.0, 3.5, 23),
    "3E808": (40.0, 52.0, 8.0, 3.5, 25),
    "3E809": (45.0, 60.0, 9.0, 4.5, 22),
    "3E810": (50.0, 68.0, 10.0, 5.556, 20),
    "3E812": (60.0, 80.0, 13.0, 6.35, 21),
    "3E815": (75.0, 100.0, 15.0, 7.938, 21),
    "3E818": (90.0, 120.0, 18.0, 9.525, 21),
    "3E822": (110.0, 150.0, 24.0, 12.7, 20),
    "3E824": (120.0, 160.0, 24.0, 12.7, 21),
}
"""Nominal flexible thin-section ball bearing sizes in the style of the 3E8xx (GOST 23179-type)
series used in wave generators. These are NOMINAL round numbers chosen for modelling, not any
manufacturer's data: check a real catalogue before ordering."""


@dataclass(frozen=True)
class BearingDimensions:
    """A flexible thin-section deep-groove ball bearing, undeformed.

    The races are equally thick: t = (radial section − ball diameter + 2·groove depth)/2, so the
    ball centres run on the bearing pitch circle (d + D)/2 and touch both groove bottoms.

    Attributes (mm): designation, bore_diameter d (inner race bore), outer_diameter D (outer race
    outside), width B, ball_diameter, ball_count [-], groove_depth (default 0.15·ball),
    cage (bool: model a cage), cage_thickness (radial; default 0.6 of the race gap).
    """

    designation: str
    bore_diameter: float
    outer_diameter: float
    width: float
    ball_diameter: float
    ball_count: int
    groove_depth: float
    cage: bool = True
    cage_thickness: float | None = None

    KEY = "wave_generator.bearing"

    @property
    def radial_section(self) -> float:
        return 0.5 * (self.outer_diameter - self.bore_diameter)

    @property
    def pitch_diameter(self) -> float:
        return 0.5 * (self.outer_diameter + self.bore_diameter)

    @property
    def race_thickness(self) -> float:
        return 0.5 * (self.radial_section - self.ball_diameter + 2.0 * self.groove_depth)

    @property
    def race_gap(self) -> float:
        """Radial free space between the races' shoulders."""
        return self.radial_section - 2.0 * self.race_thickness

    @property
    def cage_radial_thickness(self) -> float:
        return 0.6 * self.race_gap if self.cage_thickness is None else self.cage_thickness

    @classmethod
    def from_table(cls, designation: str, **overrides) -> "BearingDimensions":
        if designation not in BEARING_TABLE:
            raise SpecError(f"unknown bearing; known: {', '.join(BEARING_TABLE)}", key=f"{cls.KEY}.designation",
                            value=designation)
        d, big_d, width, ball, count = BEARING_TABLE[designation]
        values = dict(designation=designation, bore_diameter=d, outer_diameter=big_d, width=width,
                      ball_diameter=ball, ball_count=count, groove_depth=_round(0.15 * ball, 0.001))
        values.update(overrides)
        return cls(**values).validated()

    @classmethod
    def default_for(cls, fs_root_diameter: float, fs_pitch_diameter: float, module: float,
                    rim_thickness: float | None = None, **overrides) -> "BearingDimensions":
        """Pick the bearing whose outer race fits the FS bore.

        With ``rim_thickness`` (the user set the rim) the bore is fixed: the largest table bearing
        with root − 2·rim − 4·m ≤ D ≤ root − 2·rim, else one scaled to D = root − 2·rim.

        Rule: the largest table bearing with D ≤ root − 2·rim_min (rim_min = max(0.5·m, 0.006·d_of))
        and D ≥ root − 2·rim_max (rim_max = 3·max(0.5·m, 0.012·d_of)). If no table size falls in
        that window, a custom bearing is scaled from the nearest table size (its d/D, B/D and
        ball/radial-section ratios kept) with D = root − 2·max(0.5·m, 0.012·d_of), and its
        designation says so.
        """
        root, d_of, m = float(fs_root_diameter), float(fs_pitch_diameter), float(module)
        rim_min = max(0.5 * m, 0.006 * d_of)
        rim_rule = max(0.5 * m, 0.012 * d_of)
        d_hi, d_lo = root - 2.0 * rim_min, root - 2.0 * 3.0 * rim_rule
        if rim_thickness is not None:
            rim_rule = float(rim_thickness)
            d_hi = root - 2.0 * rim_rule - _HOLE_FIT_TOLERANCE
            d_lo = d_hi - 4.0 * m
        fitting = [name for name, row in BEARING_TABLE.items() if d_lo <= row[1] <= d_hi + _HOLE_FIT_TOLERANCE]
        if fitting:
            best = max(fitting, key=lambda name: BEARING_TABLE[name][1])
            return cls.from_table(best, **overrides)
        big_d = root - 2.0 * rim_rule
        near = min(BEARING_TABLE, key=lambda name: abs(BEARING_TABLE[name][1] - big_d))
        d0, big_d0, width0, ball0, _ = BEARING_TABLE[near]
        scale = big_d / big_d0
        d = _round(d0 * scale, 0.1)
        ball = _round(ball0 * scale, 0.001)
        pitch = 0.5 * (d + big_d)
        count = max(8, int(math.floor(math.pi * pitch / (1.6 * ball))))
        values = dict(designation=f"custom (scaled from {near})", bore_diameter=d, outer_diameter=big_d,
                      width=_round(width0 * scale, 0.1), ball_diameter=ball, ball_count=count,
                      groove_depth=_round(0.15 * ball, 0.001))
        values.update(overrides)
        return cls(**values).validated()

    def validated(self) -> "BearingDimensions":
        k = self.KEY
        for name in ("bore_diameter", "outer_diameter", "width", "ball_diameter"):
            value = getattr(self, name)
            _need(value > 0.0 and math.isfinite(value), f"{k}.{name}", value, "must be a positive length in mm")
        _need(self.outer_diameter > self.bore_diameter, f"{k}.outer_diameter", self.outer_diameter,
              "must exceed the bore diameter")
        _need(0.0 <= self.groove_depth < 0.35 * self.ball_diameter, f"{k}.groove_depth", self.groove_depth,
              "must lie in [0, 0.35·ball diameter)")
        _need(self.ball_diameter < self.radial_section, f"{k}.ball_diameter", self.ball_diameter,
              f"the balls must be smaller than the radial section ({self.radial_section:.3f} mm)")
        _need(self.race_thickness >= 0.1 * self.ball_diameter, f"{k}.ball_diameter", self.ball_diameter,
              f"leaves races of {self.race_thickness:.3f} mm (< 0.1·ball)")
        _need(isinstance(self.ball_count, (int, np.integer)) and self.ball_count >= 3, f"{k}.ball_count",
              self.ball_count, "must be a whole number ≥ 3")
        spacing = math.pi * self.pitch_diameter / self.ball_count
        _need(spacing > 1.15 * self.ball_diameter, f"{k}.ball_count", self.ball_count,
              f"balls of Ø{self.ball_diameter} touch on the pitch circle (spacing {spacing:.3f} mm; a cage "
              "needs > 1.15·ball)")
        _need(0.0 < self.cage_radial_thickness < self.race_gap, f"{k}.cage_thickness", self.cage_radial_thickness,
              f"must lie inside the race gap ({self.race_gap:.3f} mm)")
        return self

    def check_fits(self, fs_inner_diameter: float, seat_tolerance: float = 0.5) -> "BearingDimensions":
        """The outer race must fit the FS bore: D ≤ bore, and D ≥ bore − seat_tolerance (else the
        race is not supported by the rim and the cam offset would not match the bearing).

        Raises:
            SpecError: key ``wave_generator.bearing.outer_diameter``.
        """
        _need(self.outer_diameter <= fs_inner_diameter + 1e-9, f"{self.KEY}.outer_diameter", self.outer_diameter,
              f"the bearing does not fit inside the flexspline bore Ø{fs_inner_diameter:.3f} mm; choose a "
              "smaller bearing or a thinner rim")
        _need(self.outer_diameter >= fs_inner_diameter - seat_tolerance, f"{self.KEY}.outer_diameter",
              self.outer_diameter, f"the outer race would sit loose in the flexspline bore Ø{fs_inner_diameter:.3f} "
              f"mm (gap > {seat_tolerance} mm); size the rim to the bearing")
        return self


# --------------------------------------------------------------------------------------------
# Wave generator cam
# --------------------------------------------------------------------------------------------
DIN6885_KEYS = (
    # (shaft from, shaft to, key width b, hub groove depth t2) — nominal DIN 6885-1 values
    (6.0, 8.0, 2.0, 1.0), (8.0, 10.0, 3.0, 1.4), (10.0, 12.0, 4.0, 1.8), (12.0, 17.0, 5.0, 2.3),
    (17.0, 22.0, 6.0, 2.8), (22.0, 30.0, 8.0, 3.3), (30.0, 38.0, 10.0, 3.3), (38.0, 44.0, 12.0, 3.3),
    (44.0, 50.0, 14.0, 3.8), (50.0, 58.0, 16.0, 4.3), (58.0, 65.0, 18.0, 4.4),
)


@dataclass(frozen=True)
class WaveGeneratorDimensions:
    """The cam (plug) of the wave generator.

    Default rules (:meth:`default_for`): cam width = bearing width; shaft bore = 0.3·d_of rounded
    down to a whole mm, and at most 0.6 of the bearing bore (and 65 mm, the end of the DIN 6885
    table, for a keyway); bore type "keyway" with the DIN 6885
    key for that shaft (``key_width``, ``key_depth`` = hub groove depth t2 measured from the bore),
    or "flat" with a D-flat of depth 0.1·bore. The keyway / flat points to +X of the WG frame
    (the major axis is +Y).

    Attributes (mm): cam_width, shaft_bore_diameter, bore_type ("flat", "keyway", "round"),
    key_width (keyway only), key_depth (keyway groove depth, or flat depth from the bore circle).
    """

    cam_width: float
    shaft_bore_diameter: float
    bore_type: str = "keyway"
    key_width: float = 0.0
    key_depth: float = 0.0

    KEY = "wave_generator.cam"

    @classmethod
    def default_for(cls, fs_pitch_diameter: float, bearing: BearingDimensions, bore_type: str = "keyway",
                    **overrides) -> "WaveGeneratorDimensions":
        d_of = float(fs_pitch_diameter)
        rule = max(3.0, math.floor(min(0.3 * d_of, 0.6 * bearing.bore_diameter)))
        if bore_type == "keyway":
            rule = min(rule, DIN6885_KEYS[-1][1])
        bore = float(overrides.pop("shaft_bore_diameter", rule))
        key_w, key_t = 0.0, 0.0
        if bore_type == "keyway":
            rows = [row for row in DIN6885_KEYS if row[0] < bore <= row[1]]
            if not rows:
                raise SpecError("no DIN 6885 key for this shaft (6-65 mm); use bore_type 'flat'",
                                key=f"{cls.KEY}.shaft_bore_diameter", value=bore)
            key_w, key_t = rows[0][2], rows[0][3]
        elif bore_type == "flat":
            key_t = _round(0.1 * bore)
        values = dict(cam_width=bearing.width, shaft_bore_diameter=bore, bore_type=bore_type,
                      key_width=key_w, key_depth=key_t)
        values.update(overrides)
        return cls(**values).validated()

    def validated(self, cam_minimum_radius: float | None = None) -> "WaveGeneratorDimensions":
        """Check the rules; with ``cam_minimum_radius`` also the cam wall around the bore."""
        k = self.KEY
        _need(self.bore_type in ("flat", "keyway", "round"), f"{k}.bore_type", self.bore_type,
              "must be 'flat', 'keyway' or 'round'")
        for name in ("cam_width", "shaft_bore_diameter"):
            value = getattr(self, name)
            _need(value > 0.0 and math.isfinite(value), f"{k}.{name}", value, "must be a positive length in mm")
        r = 0.5 * self.shaft_bore_diameter
        if self.bore_type == "keyway":
            _need(0.0 < self.key_width < self.shaft_bore_diameter * 0.8, f"{k}.key_width", self.key_width,
                  "must be > 0 and < 0.8·bore")
            _need(self.key_depth > 0.0, f"{k}.key_depth", self.key_depth, "must be > 0")
        if self.bore_type == "flat":
            _need(0.0 < self.key_depth < 0.5 * r, f"{k}.key_depth", self.key_depth, "the flat depth must be in (0, r/2)")
        if cam_minimum_radius is not None:
            reach = r + (self.key_depth if self.bore_type == "keyway" else 0.0)
            wall = cam_minimum_radius - reach
            need = max(1.5, 0.1 * self.shaft_bore_diameter)
            _need(wall >= need, f"{k}.shaft_bore_diameter", self.shaft_bore_diameter,
                  f"leaves {wall:.2f} mm of cam wall at the minor axis (need ≥ {need:.2f} mm)")
        return self


# --------------------------------------------------------------------------------------------
# Deformed outlines
# --------------------------------------------------------------------------------------------
def offset_pitch_curve(curve, inward_offset: float, theta: np.ndarray) -> np.ndarray:
    """Points at the inward normal distance ``inward_offset`` from r(θ), WG frame, (n, 2)."""
    theta = np.asarray(theta, dtype=float)
    x, y = curve.point_wg(theta)
    nx, ny = curve.normal_wg(theta)
    return np.stack([x - inward_offset * nx, y - inward_offset * ny], axis=-1)


def minimum_curvature_radius(curve) -> float:
    """Smallest radius of curvature of r(θ) (at the major axis for the cos 2θ curve)."""
    theta = np.linspace(0.0, np.pi, 721)
    r, r1, r2 = curve.radius(theta), curve.dradius(theta), curve.d2radius(theta)
    kappa = np.abs(r * r + 2.0 * r1 * r1 - r * r2) / (r * r + r1 * r1) ** 1.5
    return float(1.0 / kappa.max())


def cam_profile(curve, inward_offset: float, n: int = 240) -> np.ndarray:
    """The wave-generator cam outline: the inward normal offset of the pitch curve.

    The offset is (distance neutral line → FS bore) + (bearing radial section), i.e.
    ``d_of/2 − FS bore/2 + (D − d)/2``; it is the exact normal offset of r(θ) (sampled), not a
    scaled ellipse.

    Args:
        curve: :class:`hdcad.theory.kinematics.PitchCurve`.
        inward_offset: [mm], > 0.
        n: number of points, uniform in θ starting on the major axis (+Y), counter-clockwise.
    Returns:
        (n, 2) array [mm] in the WG frame (not closed: the first point is not repeated).
    Raises:
        SpecError: the offset reaches the centre of curvature (the offset curve would cusp).
    """
    rho = minimum_curvature_radius(curve)
    _need(0.0 < inward_offset < 0.95 * rho, "wave_generator.bearing", round(float(inward_offset), 6),
          f"the cam offset must lie in (0, 0.95·{rho:.3f}) mm (smallest radius of curvature of the pitch "
          "curve), otherwise the cam outline folds over")
    theta = 2.0 * np.pi * np.arange(int(n)) / int(n)
    return offset_pitch_curve(curve, inward_offset, theta)


def bearing_offsets(fs_pitch_diameter: float, fs_inner_diameter: float, bearing: BearingDimensions) -> dict[str, float]:
    """Inward offsets from the neutral line of every bearing surface (mm), keyed by name."""
    base = 0.5 * (fs_pitch_diameter - fs_inner_diameter)
    t, s = bearing.race_thickness, bearing.radial_section
    gap = bearing.race_gap
    cage = bearing.cage_radial_thickness
    return {
        "outer_race_outer": base,
        "outer_race_inner": base + t,
        "ball_path": base + 0.5 * s,
        "cage_outer": base + 0.5 * s - 0.5 * cage,
        "cage_inner": base + 0.5 * s + 0.5 * cage,
        "inner_race_outer": base + t + gap,
        "inner_race_inner": base + s,
    }


def bearing_race_curves(curve, fs_inner_diameter: float, bearing: BearingDimensions, n: int = 240) -> dict[str, np.ndarray]:
    """The deformed (mounted) bearing outlines, each an inward offset of r(θ), (n, 2) WG frame.

    Keys as :func:`bearing_offsets`; ``inner_race_inner`` is the cam outline.
    """
    offsets = bearing_offsets(curve.d_of, fs_inner_diameter, bearing)
    cam_profile(curve, offsets["inner_race_inner"], 8)  # validates the largest offset
    theta = 2.0 * np.pi * np.arange(int(n)) / int(n)
    return {name: offset_pitch_curve(curve, off, theta) for name, off in offsets.items()}


def ball_centres(curve, fs_inner_diameter: float, bearing: BearingDimensions) -> np.ndarray:
    """Ball centres (count, 2), equally spaced by arc length along the deformed ball path,
    the first on the major axis (+Y)."""
    off = bearing_offsets(curve.d_of, fs_inner_diameter, bearing)["ball_path"]
    theta = np.linspace(0.0, 2.0 * np.pi, 4097)
    pts = offset_pitch_curve(curve, off, theta)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    target = s[-1] * np.arange(bearing.ball_count) / bearing.ball_count
    th = np.interp(target, s, theta)
    return offset_pitch_curve(curve, off, th)


# --------------------------------------------------------------------------------------------
# All parts together
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class DriveDimensions:
    """Every part's dimensions, mutually checked (bearing in the bore, cam wall round the bore)."""

    cup: CupDimensions
    ring: CsRingDimensions
    bearing: BearingDimensions
    wave_generator: WaveGeneratorDimensions
    notes: dict = field(default_factory=dict)


def default_drive_dimensions(fs_pitch_diameter: float, module: float, fs_root_diameter: float,
                             cs_root_diameter: float, curve=None, bore_type: str = "keyway",
                             overrides: dict | None = None) -> DriveDimensions:
    """Dimensions of all parts: bearing chosen for the FS root, rim sized to the bearing.

    Args:
        fs_pitch_diameter: d_of [mm]; module: m [mm].
        fs_root_diameter, cs_root_diameter: from the tooth outlines [mm].
        curve: the PitchCurve; if given, the cam wall around the shaft bore is checked.
        overrides: values the user set, per part (keys cup, ring, bearing, wave_generator); each
            part's rules run with them, so derived values (e.g. a key for the given bore) follow.
    Raises:
        SpecError: some part breaks a rule.
    """
    given = {key: dict(value) for key, value in (overrides or {}).items()}
    bearing = BearingDimensions.default_for(fs_root_diameter, fs_pitch_diameter, module,
                                            rim_thickness=given.get("cup", {}).get("rim_thickness"),
                                            **given.get("bearing", {}))
    cup = CupDimensions.default_for(fs_pitch_diameter, module, fs_root_diameter, bearing.outer_diameter,
                                    **given.get("cup", {}))
    bearing.check_fits(cup.inner_diameter)
    ring_given = {"face_width": cup.face_width, **given.get("ring", {})}
    ring = CsRingDimensions.default_for(fs_pitch_diameter, module, cs_root_diameter, **ring_given)
    wg = WaveGeneratorDimensions.default_for(fs_pitch_diameter, bearing, bore_type=bore_type,
                                             **given.get("wave_generator", {}))
    notes = {}
    if curve is not None:
        cam_off = bearing_offsets(curve.d_of, cup.inner_diameter, bearing)["inner_race_inner"]
        cam = cam_profile(curve, cam_off, 360)
        r_min = float(np.hypot(cam[:, 0], cam[:, 1]).min())
        wg.validated(cam_minimum_radius=r_min)
        notes["cam_offset"] = cam_off
        notes["cam_minimum_radius"] = r_min
    return DriveDimensions(cup=cup, ring=ring, bearing=bearing, wave_generator=wg, notes=notes)


def with_overrides(dims, **changes):
    """``dataclasses.replace`` followed by validation."""
    return replace(dims, **changes).validated()
