"""The meshing at transverse sections along the face width of the coned FS rim (exact 2D machinery).

Each section z has its own pitch curve (δ(z) of the coning law) and its own FS tooth: the tooth
designed for that section when the tooth is coning-compensated (``design.fs_tooth_at(z)``), or
the one straight tooth. Per named section (open end, middle, inner end) the full
:class:`~hdcad.check.check2d.MeshingCheck2D` runs (overlap booleans and its contact proof);
across the face width (``check.face_width_sections`` sections) the exact per-tooth analysis of
:func:`hdcad.theory.compensation.section_meshing` finds where the teeth interfere, come too close
or lose contact:

- ``penetration_mm``: the deepest point of any tooth inside the CS material over the cycle;
- ``tip_clearance_mm``: the smallest signed distance of the FS tip land to the CS root land and
  root fillets over the cycle (negative: the tip is inside the CS);
- ``max_backlash_arcsec``: the largest play of the whole FS (either way, output arc-seconds) over
  the WG cycle (large: the section has no flank contact).

A section carries load when its play is within ``contact_play_arcsec`` of the designed backlash;
the fraction of the face width that does is ``contact_face_fraction`` (play taken linear between
the sections).
"""

from __future__ import annotations

from ..theory.compensation import contact_face_fraction, section_meshing
from ..theory.coning import ConingLaw, local_curve
from .check2d import CheckSettings, MeshingCheck2D


class SectionAnalysis:
    """Per-section meshing of the FS teeth under the deformation δ(z) of each section.

    Args:
        design: the drive (``params``, ``cs``, ``fs_tooth_at(z)``; a :class:`hdcad.pipeline.DriveDesign`).
        coning: the coning law δ(z) of the check.
        angles: WG angles of the full 2D checks at the named sections.
        clearance_min: smallest allowed tip clearance [mm].
        contact_play_arcsec: a section is in contact when its play exceeds the designed backlash by
            no more than this.
        designed_play_each_way_arcsec: the play the teeth are designed with, each way (half the backlash; 0: none).
    """

    def __init__(
        self,
        design,
        coning: ConingLaw,
        angles: int,
        clearance_min: float,
        contact_play_arcsec: float = 30.0,
        designed_play_each_way_arcsec: float = 0.0,
    ):
        self.design, self.coning = design, coning
        self.params = design.params
        self.cs = design.cs
        self.angles = int(angles)
        self.clearance_min = clearance_min
        self.contact_play_arcsec = contact_play_arcsec
        self.designed_play_each_way_arcsec = designed_play_each_way_arcsec
        self.settings = CheckSettings(
            angles=self.angles, max_backlash_arcsec=designed_play_each_way_arcsec + contact_play_arcsec
        )

    def curve_at(self, z: float):
        return local_curve(self.params, float(self.coning.delta_at(z)))

    def scan(self, z: float) -> dict:
        """Exact per-tooth quantities at section z (no polygon booleans)."""
        curve = self.curve_at(z)
        m = section_meshing(curve, self.design.fs_tooth_at(z), self.cs)
        return {
            "z_mm": float(z),
            "delta_mm": float(curve.delta),
            "penetration_mm": m.penetration_mm,
            "tip_clearance_mm": m.tip_clearance_mm,
            "max_backlash_arcsec": float(min(m.play_arcsec, 1e12)),
        }

    def full(self, name: str, z: float) -> dict:
        """The full 2D check (overlap, clearance, backlash, contact proof) plus the scan, at z."""
        check = MeshingCheck2D(self.curve_at(z), self.design.fs_tooth_at(z), self.cs, self.settings)
        report = check.run()
        out = {"section": name, **self.scan(z)}
        s = report["summary"]
        out.update(
            {
                "max_overlap_area_mm2": s["max_overlap_area_mm2"],
                "min_clearance_mm": s["min_clearance_mm"],
                "passed_2d": s["passed"],
                "reason_2d": s["reason"],
                "contact_proved_2d": all(min(n["overlap_ccw_mm2"], n["overlap_cw_mm2"]) > 0.0 for n in report["nudge"]),
                "overlap_area_mm2": report["overlap_area_mm2"],
                "backlash_arcsec": report["backlash_arcsec"],
            }
        )
        return out

    def in_contact(self, row: dict) -> bool:
        return row["max_backlash_arcsec"] <= self.designed_play_each_way_arcsec + self.contact_play_arcsec

    def state(self, row: dict) -> str:
        """'interferes' | 'tight' (tip clearance below ``clearance_min``) | 'no_contact' | 'ok'."""
        tol = self.settings.penetration_tolerance_mm
        if row["penetration_mm"] > tol or row.get("max_overlap_area_mm2", 0.0) > self.settings.overlap_tolerance_mm2:
            return "interferes"
        if row["tip_clearance_mm"] < self.clearance_min:
            return "tight"
        if not self.in_contact(row):
            return "no_contact"
        return "ok"

    def face_fraction(self, rows: list[dict]) -> float:
        """Fraction of the face width in contact (play within the limit), linear between sections."""
        zs = [r["z_mm"] for r in rows]
        excess = [max(r["max_backlash_arcsec"] - self.designed_play_each_way_arcsec, 0.0) for r in rows]
        return contact_face_fraction(zs, excess, self.contact_play_arcsec)


def ranges(zs, flags) -> list[list[float]]:
    """[z_start, z_end] runs where flags hold (zs increasing)."""
    out: list[list[float]] = []
    start = prev = 0.0
    inside = False
    for z, f in zip(zs, flags):
        if f and not inside:
            start, inside = z, True
        if not f and inside:
            out.append([start, prev])
            inside = False
        prev = z
    if inside:
        out.append([start, prev])
    return out
