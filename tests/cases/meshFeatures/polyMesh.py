"""An OpenFOAM polyMesh written in ascii (points, faces, owner, neighbour,
the boundary's patches) as plain Python and numpy data, read with the
tutorials' readers (tutorials/common/plotCloud.py), and the distance of
points from a set of faces."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../tutorials/common"))
from plotCloud import find_file, read_boundary, read_faces, read_field  # noqa: E402


def points(mesh):
    return read_field(find_file(os.path.join(mesh, "points")), 3)


def faces(mesh):
    labels, offsets = read_faces(find_file(os.path.join(mesh, "faces")))
    return [labels[a:b].tolist() for a, b in zip(offsets[:-1], offsets[1:])]


def labels(mesh, name):
    return read_field(find_file(os.path.join(mesh, name)), 1)[:, 0].astype(int).tolist()


def patches(mesh):
    """[(name, type, startFace, nFaces)] from the boundary file."""
    return read_boundary(find_file(os.path.join(mesh, "boundary")))


class Mesh:
    """The mesh of a case: points, faces, owner, neighbour, patches."""

    def __init__(self, case):
        d = os.path.join(case, "constant", "polyMesh")
        self.points = points(d)
        self.faces = faces(d)
        self.owner = labels(d, "owner")
        self.neighbour = labels(d, "neighbour")
        self.patches = patches(d)
        self.n_cells = max(self.owner) + 1

    def wall_faces(self):
        return [f for name, kind, start, n in self.patches if kind == "wall"
                for f in range(start, start + n)]

    def face_centre(self, f):
        """Vertex mean: in the face's plane (to round-off) for a planar face."""
        return self.points[self.faces[f]].mean(axis=0)

    def cell_faces(self):
        cf = [[] for _ in range(self.n_cells)]
        for f, c in enumerate(self.owner):
            cf[c].append(f)
        for f, c in enumerate(self.neighbour):
            cf[c].append(f)
        return cf


def near_faces(p, pts, faces, radius):
    """Whether each point of p (N, 3) lies within radius of one of the
    polygons faces (lists of indices into pts), each a fan of triangles.
    Points go in spatially sorted chunks, each against the triangles whose
    bounding box comes within radius of the chunk's."""
    tris = np.array([[f[0], f[k], f[k + 1]] for f in faces for k in range(1, len(f) - 1)])
    a, b, c = pts[tris[:, 0]], pts[tris[:, 1]], pts[tris[:, 2]]
    # triangles without area (a polygon's straight angles) cover nothing
    keep = np.linalg.norm(np.cross(b - a, c - a), axis=-1) > 1e-30
    a, b, c = a[keep], b[keep], c[keep]
    tlo = np.minimum(np.minimum(a, b), c) - radius
    thi = np.maximum(np.maximum(a, b), c) + radius
    near = np.zeros(len(p), bool)
    if len(p) == 0 or len(a) == 0:
        return near
    cell = np.floor((p - p.min(axis=0)) / max(4 * radius, 1e-12)).astype(np.int64)
    order = np.lexsort((cell[:, 2], cell[:, 1], cell[:, 0]))
    for i in range(0, len(p), 64):
        idx = order[i:i + 64]
        q = p[idx]
        lo, hi = q.min(axis=0), q.max(axis=0)
        sel = np.all((tlo <= hi) & (thi >= lo), axis=1)
        if sel.any():
            d = _point_triangle(q[:, None, :], a[sel], b[sel], c[sel])
            near[idx] = np.min(d, axis=1) < radius
    return near


def _point_triangle(p, a, b, c):
    """Distance of points p (N, 1, 3) from triangles (a, b, c) (M, 3):
    the nearest of the plane's foot (when inside) and the three edges."""
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    h = np.einsum("nmk,mk->nm", p - a, n)
    foot = p - h[..., None] * n

    def side(u, v):
        return np.einsum("nmk,mk->nm", np.cross(v - u, foot - u), n)
    inside = (side(a, b) >= 0) & (side(b, c) >= 0) & (side(c, a) >= 0)

    def seg(u, v):
        e = v - u
        t = np.clip(np.einsum("nmk,mk->nm", p - u, e) / np.einsum("mk,mk->m", e, e), 0, 1)
        return np.linalg.norm(p - (u + t[..., None] * e), axis=-1)
    edge = np.minimum(np.minimum(seg(a, b), seg(b, c)), seg(c, a))
    return np.where(inside, np.abs(h), edge)
