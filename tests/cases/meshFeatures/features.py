"""Spheres on a mesh's own features, for the mesh-features test.

    features.py CASE GRAVITY OFFSET [NMAX]

writes CASE/constant/demPositions: spheres of 1 mm whose centres lie exactly
on the mesh's vertices, edge midpoints, face centres (vertex means: in the
face's plane) and cell centres, or rest on the floor above its vertices,
edge midpoints and face centres (and in a V-groove's crease), each moving
along a direction of the feature: within a face plane, along an edge, from
a cell centre towards a vertex (in a plane of the cell's tets). With
GRAVITY g the motions keep to vertical planes (falling, thrown along a
horizontal edge of a vertical face, sliding, resting, creeping at 1e-9 m/s);
with GRAVITY zero they run in planes of every orientation (at 0.1 m/s,
creeping at 1e-9 m/s, or still). OFFSET [m] moves every centre by that
length along a fixed direction that lies in no mesh plane: the reference run.

Spheres are chosen so that none can meet another within the run: the boxes
their trajectories can sweep in 0.03 s do not overlap, and every centre is
at least a radius and a margin from the walls. Prints the count by feature
and motion; writes CASE/constant/featureKinds (one "kind motion" per line,
in the order of the positions, for check.py).
"""
import math
import os
import random
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import polyMesh  # noqa: E402

D = 1e-3                 # sphere diameter [m]
R = D / 2
T = 0.03                 # run time [s]
G = 9.81
MARGIN = 1e-4            # clearance of a start from the walls [m]
SPEED = 0.1              # [m/s]
CREEP = 1e-9             # [m/s]: kinetic energy about 6e-25 J
# Offsets: off every mesh plane; along the floor for the spheres resting on
# it (so that the offset run's physics is the exact run's, moved)
OFFSET_DIRECTION = np.array([math.sqrt(3), 1.0, math.sqrt(7)])
OFFSET_DIRECTION /= np.linalg.norm(OFFSET_DIRECTION)
FLOOR_OFFSET_DIRECTION = np.array([1.0, math.sqrt(2), 0.0])
FLOOR_OFFSET_DIRECTION /= np.linalg.norm(FLOOR_OFFSET_DIRECTION)


def unit(v):
    n = np.linalg.norm(v)
    return v / n if n > 0 else v


def candidates(mesh):
    """(kind, position, [directions in the feature's planes], face normals)."""
    pts = mesh.points
    out = []
    point_dirs = [[] for _ in pts]
    point_normals = [[] for _ in pts]
    edges = {}
    for f, face in enumerate(mesh.faces):
        fp = pts[face]
        n = unit(np.cross(fp[1] - fp[0], fp[2] - fp[0]))
        for a, b in zip(face, face[1:] + face[:1]):
            e = unit(pts[b] - pts[a])
            point_dirs[a].append(e)
            point_dirs[b].append(-e)
            point_normals[a].append(n)
            key = (min(a, b), max(a, b))
            edges.setdefault(key, []).append(n)
        # the face centre, moving along an edge and along a diagonal
        c = fp.mean(axis=0)
        diag = [unit(fp[len(face) // 2] - fp[0])] if len(face) > 3 else []
        out.append(("face", c, [unit(fp[1] - fp[0])] + diag, [n]))
    for i, p in enumerate(pts):
        out.append(("vertex", p, point_dirs[i], point_normals[i]))
    for (a, b), normals in edges.items():
        out.append(("edge", 0.5 * (pts[a] + pts[b]), [unit(pts[b] - pts[a])], normals))
    for c, faces in enumerate(mesh.cell_faces()):
        cp = sorted({i for f in faces for i in mesh.faces[f]})
        centre = pts[cp].mean(axis=0)
        out.append(("cell", centre, [unit(pts[cp[0]] - centre), unit(pts[cp[-1]] - centre)], []))
    return out


def floor_faces(mesh, name):
    """The wall faces the resting spheres lie on: the flat floor at z = 0,
    or the V-groove's two walls."""
    if name == "vgroove":
        return [f for pname, kind, start, n in mesh.patches if pname == "groove"
                for f in range(start, start + n)]
    return [f for f in mesh.wall_faces() if np.all(mesh.points[mesh.faces[f]][:, 2] == 0)]


def floor_candidates(mesh, name):
    """Spheres resting on the floor: above its vertices, edge midpoints and
    face centres (flat floors at z = 0), or in the V-groove's crease."""
    pts = mesh.points
    out = []
    if name == "vgroove":
        # centre above the crease where it touches both walls (20 deg from vertical)
        h = R / math.sin(math.radians(20))
        for p in pts:
            if p[0] == 0.02 and p[2] == 0:
                out.append(("crease", np.array([p[0], p[1], h]), [np.array([0.0, 1.0, 0.0])], []))
        return out
    lift = np.array([0, 0, R])
    for f in floor_faces(mesh, name):
        face = mesh.faces[f]
        fp = pts[face]
        out.append(("floorFace", fp.mean(axis=0) + lift, [unit(fp[1] - fp[0])], []))
        for k, i in enumerate(face):
            j = face[(k + 1) % len(face)]
            out.append(("floorVertex", pts[i] + lift, [unit(pts[j] - pts[i])], []))
            out.append(("floorEdge", 0.5 * (pts[i] + pts[j]) + lift, [unit(pts[j] - pts[i])], []))
    return out


def on_floor(kind):
    return kind.startswith("floor") or kind == "crease"


def motions(kind, dirs, normals, gravity, rnd):
    """The velocities this feature is given, one per sphere."""
    if on_floor(kind):
        d = dirs[rnd.randrange(len(dirs))] if dirs else np.zeros(3)
        if gravity == "g":
            return [("rest", np.zeros(3)), ("slide", SPEED * d), ("creep", CREEP * d)]
        return []
    if gravity == "g":
        # in a vertical plane of the feature: fall, or thrown along a
        # horizontal direction of a vertical face (or edge)
        out = [("fall", np.zeros(3)), ("vertical", np.array([0, 0, 0.05]))]
        for n in normals:
            if abs(n[2]) < 1e-12:
                h = unit(np.cross(n, [0, 0, 1]))
                out.append(("vplane", SPEED * h))
                break
        return out
    out = [("still", np.zeros(3))]
    if dirs:
        d = dirs[rnd.randrange(len(dirs))]
        out += [("inplane", SPEED * d), ("creep", CREEP * d)]
    return out


def swept_box(p, v, gravity):
    """Axis-aligned box a sphere from p with velocity v can reach in T."""
    reach = np.abs(v) * T + R + MARGIN
    lo, hi = p - reach, p + reach
    if gravity == "g":
        lo[2] -= 0.5 * G * T * T
    return lo, hi


def main(case, gravity, offset, nmax=400):
    name = os.path.basename(os.path.normpath(case)).split("-")[0]
    mesh = polyMesh.Mesh(case)
    rnd = random.Random(1)

    free = candidates(mesh)
    floor = floor_candidates(mesh, name)
    rnd.shuffle(free)
    rnd.shuffle(floor)
    # clear of the walls by a radius and the margin: the free spheres of
    # every wall, the resting ones of every wall but their floor
    floor_set = set(floor_faces(mesh, name))
    walls = [mesh.faces[f] for f in mesh.wall_faces()]
    side_walls = [mesh.faces[f] for f in mesh.wall_faces() if f not in floor_set]

    def clear(cands, faces):
        if not cands:
            return []
        near = polyMesh.near_faces(np.array([c[1] for c in cands]), mesh.points, faces, R + MARGIN)
        return [c for c, n in zip(cands, near) if not n]

    # (the first few thousand of each, shuffled, are room enough)
    by_kind = {}
    for c in clear(floor[:3000], side_walls) + clear(free[:8000], walls):
        by_kind.setdefault(c[0], []).append(c)

    chosen = []
    boxes = []
    # interleave the kinds so that each gets its share of the room
    queues = list(by_kind.values())
    turn = {}
    while queues and len(chosen) < nmax:
        for q in list(queues):
            if not q:
                queues.remove(q)
                continue
            kind, p, dirs, normals = q.pop()
            # the feature's motions in turn, the next that fits
            options = motions(kind, dirs, normals, gravity, rnd)
            turn[kind] = turn.get(kind, -1) + 1
            k = turn[kind] % max(1, len(options))
            for motion, v in options[k:] + options[:k]:
                lo, hi = swept_box(p, v, gravity)
                if any(np.all(lo <= bh) and np.all(blo <= hi) for blo, bh in boxes):
                    continue
                boxes.append((lo, hi))
                chosen.append((kind, motion, p, v))
                break
            if len(chosen) >= nmax:
                break

    with open(os.path.join(case, "constant", "demPositions"), "w") as f:
        f.write("// %d spheres on mesh features (%s), offset %g m\n" % (len(chosen), gravity, offset))
        for kind, motion, p, v in chosen:
            shift = offset * (FLOOR_OFFSET_DIRECTION if on_floor(kind) else OFFSET_DIRECTION)
            f.write("%.17g %.17g %.17g  %g  %.17g %.17g %.17g\n" % (tuple(p + shift) + (D,) + tuple(v)))
    with open(os.path.join(case, "constant", "featureKinds"), "w") as f:
        for kind, motion, p, v in chosen:
            f.write("%s %s\n" % (kind, motion))
    counts = {}
    for kind, motion, _, _ in chosen:
        counts[(kind, motion)] = counts.get((kind, motion), 0) + 1
    print("%s (%s): %d spheres: %s" % (name, gravity, len(chosen), ", ".join(
        "%s %s %d" % (k, m, n) for (k, m), n in sorted(counts.items()))))


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], float(sys.argv[3]), *(int(a) for a in sys.argv[4:5]))
