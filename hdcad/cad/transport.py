"""Solids across a process boundary, exactly.

build123d's own pickling fails on a coloured shape (``Quantity_ColorRGBA`` does not pickle) and
stores a bare location in float32. Here a shape travels as OCCT's binary B-rep (``BinTools``:
every coordinate, parameter and location in float64, the TShapes shared as in the original) with
its build123d class, label and colour: the shape unpacked on the other side is the same B-rep
(without any triangulation: the receiver meshes what it needs).
"""

from __future__ import annotations

import io
from dataclasses import dataclass

import build123d as bd
from OCP.BinTools import BinTools, BinTools_FormatVersion_CURRENT
from OCP.TopoDS import TopoDS_Shape

from ..errors import KernelError

_CLASSES = {cls.__name__: cls for cls in (bd.Solid, bd.Compound, bd.Shell, bd.Face, bd.Wire, bd.Edge)}


@dataclass(frozen=True)
class PackedShape:
    """A build123d shape as bytes: its class name, binary B-rep, label and RGBA colour (or None)."""

    kind: str
    brep: bytes
    label: str
    rgba: tuple[float, float, float, float] | None


def pack_shape(shape: bd.Shape) -> PackedShape:
    kind = next((name for name, cls in _CLASSES.items() if isinstance(shape, cls)), None)
    if kind is None:
        raise KernelError(
            f"packing a {type(shape).__name__} for another process", "pack a Solid or a Compound", "unsupported class"
        )
    stream = io.BytesIO()
    BinTools.Write_s(shape.wrapped, stream, False, False, BinTools_FormatVersion_CURRENT)  # no meshes
    rgba = None if shape.color is None else tuple(float(c) for c in shape.color)
    return PackedShape(kind, stream.getvalue(), shape.label, rgba)  # type: ignore[arg-type]


def unpack_shape(packed: PackedShape) -> bd.Shape:
    topo = TopoDS_Shape()
    BinTools.Read_s(topo, io.BytesIO(packed.brep))
    if topo.IsNull():
        raise KernelError(f"reading {packed.label or 'a shape'} from another process", "rebuild", "empty B-rep")
    shape = _CLASSES[packed.kind](bd.downcast(topo))
    shape.label = packed.label
    if packed.rgba is not None:
        shape.color = bd.Color(*packed.rgba)
    return shape


def pack_shapes(parts: dict[str, bd.Shape]) -> dict[str, PackedShape]:
    return {name: pack_shape(shape) for name, shape in parts.items()}


def unpack_shapes(packed: dict[str, PackedShape | bd.Shape]) -> dict[str, bd.Shape]:
    """The shapes of :func:`pack_shapes`; a value that is a shape already is passed through."""
    return {name: unpack_shape(p) if isinstance(p, PackedShape) else p for name, p in packed.items()}
