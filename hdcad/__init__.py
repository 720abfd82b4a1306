"""hdcad: parametric CAD generator for harmonic drives (strain wave gears).

Layers (each arrow points one way): ``spec`` (YAML → frozen parameters) → ``theory`` (pure
numpy/scipy tooth profiles) → ``design`` (part proportions) → ``cad`` (build123d solids) →
``mesh``/``check`` (trimesh, manifold3d) → files. The CLI (``hdcad.cli``) is thin.
"""

__version__ = "0.1.0"
