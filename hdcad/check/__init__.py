"""Check layer: interference, clearance and backlash (manifold3d, scipy); no CAD kernel here."""
