"""Read an OpenFOAM polyMesh written in ascii: points, faces, owner,
neighbour and the boundary's patches, as plain Python and numpy data."""
import os
import re

import numpy as np


def _body(path):
    """The text after the FoamFile header, comments removed."""
    text = open(path).read()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    head = text.index("FoamFile")
    return text[text.index("}", head) + 1:]


def _list(path):
    """The items of the file's top-level list, as strings."""
    body = _body(path)
    start = body.index("(")
    n = int(body[:start].split()[-1])
    return body[start + 1:body.rindex(")")], n


def points(mesh):
    text, n = _list(os.path.join(mesh, "points"))
    pts = np.array([[float(v) for v in m.split()] for m in re.findall(r"\(([^()]*)\)", text)])
    assert len(pts) == n, "points: expected %d, read %d" % (n, len(pts))
    return pts


def faces(mesh):
    text, n = _list(os.path.join(mesh, "faces"))
    fs = [[int(v) for v in m.split()] for m in re.findall(r"\d+\s*\(([^()]*)\)", text)]
    assert len(fs) == n, "faces: expected %d, read %d" % (n, len(fs))
    return fs


def labels(mesh, name):
    text, n = _list(os.path.join(mesh, name))
    ls = [int(v) for v in text.split()]
    assert len(ls) == n, "%s: expected %d, read %d" % (name, n, len(ls))
    return ls


def patches(mesh):
    """[(name, type, startFace, nFaces)] from the boundary file."""
    body = _body(os.path.join(mesh, "boundary"))
    out = []
    for m in re.finditer(r"(\w+)\s*\{([^{}]*)\}", body):
        entries = dict(re.findall(r"(\w+)\s+([^;]+);", m.group(2)))
        out.append((m.group(1), entries["type"].strip(), int(entries["startFace"]), int(entries["nFaces"])))
    return out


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
