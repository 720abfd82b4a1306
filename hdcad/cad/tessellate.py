"""Triangle meshes of B-rep shapes with an ABSOLUTE chord deflection.

build123d 0.13's ``tessellate``/``export_stl`` mesh with relative deflection (2-12 % volume error
on 62 mm rings); here ``BRepMesh_IncrementalMesh`` is called directly with absolute deflection,
the per-face nodes are collected with their locations and orientation, and the vertices are
merged exactly (shared edge nodes are bitwise identical because BRepMesh discretises each edge
once). Degenerate triangles (sphere poles: repeated vertex after the merge, or zero area) are
dropped.

Speed (benchmarks/README.md):

- Meshing runs in two passes over the same shape: first OCCT's Delabella algorithm, which
  triangulates the large planar tooth-ring faces (about 12k boundary nodes each) 5-10× faster
  than the default Watson algorithm but leaves some faces (surfaces of linear extrusion, e.g. the
  tooth flanks) untriangulated; then the default (Watson) pass, which keeps the faces that
  already have a triangulation of the requested deflection and meshes only the rest, reusing
  the edge discretisation (so the mesh stays closed). The merged mesh is then checked to be
  closed and consistently oriented (every directed edge once, its reverse once); if it is not,
  the shape is re-meshed with the Watson algorithm alone (the former behaviour).
- Nodes and triangles are read with ``np.fromiter`` over the OCP accessors (there is no buffer
  accessor of ``Poly_Triangulation`` in OCP 8), and the exact merge hashes the float64 bit
  patterns (one 1-D sort instead of ``np.unique(axis=0)``), verified bitwise.
"""

from __future__ import annotations

import itertools
from operator import methodcaller

import numpy as np
from OCP.BRep import BRep_Tool
from OCP.BRepMesh import BRepMesh_IncrementalMesh
from OCP.BRepTools import BRepTools
from OCP.IMeshTools import IMeshTools_MeshAlgoType_Delabella, IMeshTools_MeshAlgoType_Watson, IMeshTools_Parameters
from OCP.TopAbs import TopAbs_FACE, TopAbs_REVERSED
from OCP.TopExp import TopExp_Explorer
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS, TopoDS_Face
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from ..errors import KernelError

DEFAULT_DEFLECTION = 0.002
"""Absolute chord deflection [mm]."""
DEFAULT_ANGULAR_DEFLECTION = 0.1
"""Angular deflection [rad]."""

FAST_PLANAR_PASS = True
"""Mesh with a Delabella pass before the Watson pass (see the module docstring)."""

_COORD = methodcaller("Coord")
_GET = methodcaller("Get")


LOFTED_INTERIOR_ANGLE = 0.5
"""Angular deflection [rad] inside the faces of lofted parts (see :func:`tessellate`)."""


def _mesh(topo, deflection: float, angular_deflection: float, algo, lofted: bool = False) -> bool:
    params = IMeshTools_Parameters()
    params.Deflection = float(deflection)
    params.Angle = float(angular_deflection)
    if lofted:
        params.AngleInterior = max(float(angular_deflection), LOFTED_INTERIOR_ANGLE)
    params.Relative = False
    params.InParallel = True
    params.MeshAlgo = algo
    return BRepMesh_IncrementalMesh(topo, params).IsDone()


def _face_arrays(tri) -> tuple[np.ndarray, np.ndarray]:
    nn, nt = tri.NbNodes(), tri.NbTriangles()
    pts = np.fromiter(
        itertools.chain.from_iterable(map(_COORD, map(tri.Node, range(1, nn + 1)))), dtype=np.float64, count=3 * nn
    ).reshape(nn, 3)
    idx = (
        np.fromiter(
            itertools.chain.from_iterable(map(_GET, map(tri.Triangle, range(1, nt + 1)))), dtype=np.int64, count=3 * nt
        ).reshape(nt, 3)
        - 1
    )
    return pts, idx


def _collect(topo) -> tuple[np.ndarray, np.ndarray]:
    """Every face's triangulation in the shape's frame, outward-oriented, not merged."""
    verts, faces, offset = [], [], 0
    placed: list[tuple[TopoDS_Face, np.ndarray, np.ndarray]] = []
    # (unlocated face, nodes, triangles) of located faces: balls share one TShape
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
            pts, idx = _face_arrays(tri)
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
    return np.concatenate(verts), np.concatenate(faces)


def merge_exact(V: np.ndarray, F: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Merge bitwise-equal vertices (−0.0 = 0.0); vertices keep their first-occurrence order."""
    V = np.ascontiguousarray(V, dtype=np.float64) + 0.0  # + 0.0 turns −0.0 into 0.0
    bits = V.view(np.uint64)
    key = (
        (bits[:, 0] * np.uint64(0x9E3779B97F4A7C15))
        ^ (bits[:, 1] * np.uint64(0xC2B2AE3D27D4EB4F))
        ^ (bits[:, 2] * np.uint64(0x165667B19E3779F9))
    )
    _, first, inverse = np.unique(key, return_index=True, return_inverse=True)
    if not np.array_equal(V[first][inverse], V):  # a hash collision (never seen): exact fallback
        _, first, inverse = np.unique(V, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.reshape(-1)
    order = np.argsort(first, kind="stable")  # first-occurrence order
    rank = np.empty_like(order)
    rank[order] = np.arange(order.size)
    return V[first[order]], rank[inverse][F]


MERGE_DISTANCE = 1e-9
"""[mm] Vertices closer than this are one when bitwise merging leaves the mesh open: the nodes of
a face placed by a location (a transformed copy) can differ from its neighbour's shared edge
nodes in the last bits (3.6e-15 mm seen on an elliptical race's end face); the finest feature a
part has is thousands of times larger."""


def merge_close(V: np.ndarray, F: np.ndarray, distance: float) -> tuple[np.ndarray, np.ndarray]:
    """Merge vertices within ``distance`` of each other (each cluster onto its first vertex)."""
    pairs = cKDTree(V).query_pairs(distance, output_type="ndarray")
    if pairs.size == 0:
        return V, F
    n = V.shape[0]
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    first = np.full(label.max() + 1, n, dtype=np.int64)
    np.minimum.at(first, label, np.arange(n))
    return V, first[label][F]


def _clean(V: np.ndarray, F: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Drop degenerate triangles (repeated vertex or zero area) and unreferenced vertices."""
    keep = (F[:, 0] != F[:, 1]) & (F[:, 1] != F[:, 2]) & (F[:, 0] != F[:, 2])
    F = F[keep]
    area2 = np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    F = F[area2 > 1e-18]
    referenced = np.zeros(V.shape[0], dtype=bool)
    referenced[F.reshape(-1)] = True
    used = np.flatnonzero(referenced)  # = np.unique(F), in linear time (a hash unique took 50 ms a part)
    remap = np.full(V.shape[0], -1, dtype=np.int64)
    remap[used] = np.arange(used.size)
    return V[used], remap[F]


def is_closed_oriented(F: np.ndarray) -> bool:
    """Every directed edge occurs once and its reverse once (closed, consistently wound)."""
    if F.size == 0:
        return False
    a = F.reshape(-1)
    b = F[:, [1, 2, 0]].reshape(-1)
    n = np.int64(a.max() + 1)
    directed = np.sort(a * n + b)
    if np.any(directed[1:] == directed[:-1]):
        return False
    reverse = np.sort(b * n + a)
    return bool(np.array_equal(directed, reverse))


def tessellate(
    shape,
    deflection: float = DEFAULT_DEFLECTION,
    angular_deflection: float = DEFAULT_ANGULAR_DEFLECTION,
    lofted: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """Mesh a shape (Solid or Compound, build123d or TopoDS).

    Args:
        shape: build123d Shape or TopoDS_Shape.
        deflection: absolute linear deflection [mm], > 0.
        angular_deflection: [rad], > 0.
        lofted: the shape has lofted tooth faces: long, thin B-spline faces (a root fillet is
            0.03 mm wide and 9 mm long) on which the interior angle control at the edge's angular
            deflection refines to millions of triangles (2.3 M, 110 s on the paper design); inside
            those faces the angle is relaxed to :data:`LOFTED_INTERIOR_ANGLE` while the deflection
            control stays (72 k triangles, 1.7 s; the mesh stays within the chord deflection of the
            theory's sections, 1.1 µm at 2 µm). Turning the surface-deflection control off instead
            is as fast but leaves 2.7 µm between the loft's sections (and loses 2.6 % of volume on
            the races' swept grooves).
    Returns:
        V (n, 3) float64 [mm], F (m, 3) int64, outward-oriented, vertices merged.
    Raises:
        KernelError: BRepMesh fails or leaves a face untriangulated.
    """
    topo = getattr(shape, "wrapped", shape)
    if not (deflection > 0.0 and angular_deflection > 0.0):
        raise ValueError("deflection and angular_deflection must be > 0")
    fast = FAST_PLANAR_PASS
    while True:
        BRepTools.Clean_s(topo)  # drop a triangulation made with other parameters
        if fast:
            _mesh(topo, deflection, angular_deflection, IMeshTools_MeshAlgoType_Delabella, lofted)
        if not _mesh(topo, deflection, angular_deflection, IMeshTools_MeshAlgoType_Watson, lofted):
            raise KernelError("meshing the shape", "try a coarser deflection", "BRepMesh_IncrementalMesh not done")
        V, F = _clean(*merge_exact(*_collect(topo)))
        if not is_closed_oriented(F):  # a located face's nodes can miss its neighbour's by 1e-15 mm
            V, F = _clean(*merge_close(V, F, MERGE_DISTANCE))
        if not fast or is_closed_oriented(F):
            return V, F
        fast = False  # the fast pass gave an open mesh: mesh again the former way


def mesh_volume(V: np.ndarray, F: np.ndarray) -> float:
    """Signed volume of a closed triangle mesh (divergence theorem)."""
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)
