"""Mesh files (STL, 3MF) from numpy triangle meshes; no CAD kernel here."""

from .files import read_3mf, write_3mf, write_stl

__all__ = ["read_3mf", "write_3mf", "write_stl"]
