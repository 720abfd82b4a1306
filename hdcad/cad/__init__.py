"""build123d solids of the harmonic drive (the only package that imports build123d / OCP).

- :mod:`.rings`: toothed rings from a PitchOutline (fit once, rotate, one wire, one extrude).
- :mod:`.flexspline`, :mod:`.circular_spline`, :mod:`.wave_generator`: the parts.
- :mod:`.assembly`: :func:`build_parts` places them all.
- :mod:`.tessellate`: absolute-deflection meshes as numpy (V, F).
- :mod:`.export`: :func:`export_all` writes STEP, assembly STEP, STL and 3MF atomically.
"""

from .assembly import PART_COLOURS, PRINTABLE_PARTS, assembly, build_parts
from .export import export_all
from .tessellate import mesh_volume, tessellate

__all__ = ["PART_COLOURS", "PRINTABLE_PARTS", "assembly", "build_parts", "export_all", "mesh_volume", "tessellate"]
