"""Triangle meshes of B-rep shapes with an ABSOLUTE chord deflection (cad-tech §4).

build123d 0.13's ``tessellate``/``export_stl`` mesh with relative deflection (2-12 % volume error
on 62 mm rings); here ``BRepMesh_IncrementalMesh(shape, deflection, False, angular, True)`` is
called directly, the per-face nodes are collected with their locations and orientation, and the
vertices are merged exactly (shared edge nodes are bitwise identical because BRepMesh discretises
each edge once). Degenerate triangles (sphere poles: repeated vertex after the merge, or zero
area) are dropped.
"""

from __future__ import annotations

import numpy as np
from OCP.BRep import BRep_Tool
from OCP.BRepMesh import BRepMesh_IncrementalMesh
from OCP.BRepTools import BRepTools
from OCP.TopAbs import TopAbs_FACE, TopAbs_REVERSED
from OCP.TopExp import TopExp_Explorer
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS

from ..errors import KernelError

DEFAULT_DEFLECTION = 0.002
"""Absolute chord deflection [mm] (cad-tech: 13k triangles per ring, −0.04 % volume)."""
DEFAULT_ANGULAR_DEFLECTION = 0.1
"""Angular deflection [rad]."""


def tessellate(shape, deflection: float = DEFAULT_DEFLECTION,
               angular_deflection: float = DEFAULT_ANGULAR_DEFLECTION) -> tuple[np.ndarray, np.ndarray]:
    """Mesh a shape (Solid or Compound, build123d or TopoDS).

    Args:
        shape: build123d Shape or TopoDS_Shape.
        deflection: absolute linear deflection [mm], > 0.
        angular_deflection: [rad], > 0.
    Returns:
        V (n, 3) float64 [mm], F (m, 3) int64, outward-oriented, vertices merged.
    Raises:
        KernelError: BRepMesh fails or leaves a face untriangulated.
    """
    topo = getattr(shape, "wrapped", shape)
    if not (deflection > 0.0 and angular_deflection > 0.0):
        raise ValueError("deflection and angular_deflection must be > 0")
    BRepTools.Clean_s(topo)  # drop a triangulation made with other parameters
    mesher = BRepMesh_IncrementalMesh(topo, float(deflection), False, float(angular_deflection), True)
    mesher.Perform()
    if not mesher.IsDone():
        raise KernelError("meshing the shape", "try a coarser deflection", "BRepMesh_IncrementalMesh not done")
    verts, faces, offset = [], [], 0
    placed = []  # (unlocated face, nodes, triangles) of located faces: balls share one TShape
    explorer = TopExp_Explorer(topo, TopAbs_FACE)
    while explorer.More():
        face = TopoDS.Face(explorer.Current())
        loc = TopLoc_Location()
        tri = BRep_Tool.Triangulation_s(face, loc)
        if tri is None:
            raise KernelError("meshing a face", "try a coarser deflection", "face left without triangulation")
        local = None
        if not loc.IsIdentity():
            bare = face.Located(TopLoc_Location())
            local = next(((p, i) for b, p, i in placed if b.IsSame(bare)), None)
        if local is None:
            nn, nt = tri.NbNodes(), tri.NbTriangles()
            pts = np.array([tri.Node(i).Coord() for i in range(1, nn + 1)], dtype=float).reshape(nn, 3)
            idx = np.array([tri.Triangle(i).Get() for i in range(1, nt + 1)], dtype=np.int64).reshape(nt, 3) - 1
            if not loc.IsIdentity():
                placed.append((bare, pts, idx))
        else:
            pts, idx = local
        if not loc.IsIdentity():
            trsf = loc.Transformation()
            rot = np.array([[trsf.Value(r, c) for c in (1, 2, 3)] for r in (1, 2, 3)])
            shift = np.array([trsf.Value(r, 4) for r in (1, 2, 3)])
            pts = pts @ rot.T + shift
        if face.Orientation() == TopAbs_REVERSED:
            idx = idx[:, ::-1]
        verts.append(pts)
        faces.append(idx + offset)
        offset += pts.shape[0]
        explorer.Next()
    if not verts:
        raise KernelError("meshing the shape", "the shape has no faces", "empty shape")
    V = np.concatenate(verts)
    F = np.concatenate(faces)
    V, inverse = np.unique(V, axis=0, return_inverse=True)
    F = inverse.reshape(-1)[F]
    keep = (F[:, 0] != F[:, 1]) & (F[:, 1] != F[:, 2]) & (F[:, 0] != F[:, 2])
    F = F[keep]
    area2 = np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    F = F[area2 > 1e-18]
    used = np.unique(F)
    remap = np.full(V.shape[0], -1, dtype=np.int64)
    remap[used] = np.arange(used.size)
    return V[used], remap[F]


def mesh_volume(V: np.ndarray, F: np.ndarray) -> float:
    """Signed volume of a closed triangle mesh (divergence theorem)."""
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)
