#!/usr/bin/python3
"""The immersed-tube bed (tubeBed tutorial, smoke run): 10,300 spheres of
2.5 mm poured onto two tubes that snappyHexMesh cut out of the mesh (wall
patches of polygon faces), at rest by 0.3 s, gas on from 0.35 s.

- No sphere leaks: none lost (the log), and at every write no centre is
  closer to a tube's surface than r (1 - 0.05) (the exact distance to the
  patch's faces, each split into triangles about its centre as OpenFOAM
  and RIGID do), none outside the box.
- At rest (0.30 to 0.35 s, gas still), the walls carry the bed: the vertical
  force on all wall patches (postProcessing/wallForces) equals the weight of
  the spheres less buoyancy within 0.1 % (measured 7e-5 and 8e-5 in two
  runs), and each tube carries a part of it. The tubes are mirror images, but
  the arches of a random packing share the load unevenly: the smaller load
  is at least a third of the larger (measured 4 %, 21 % and 51 % apart in
  three packings).
- tubes.py runs on the last frames and the gas log balances hold.
"""
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../common"))
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../../../tutorials/common"))
from foamFields import Checks, check_gas_log, cloud, time_names  # noqa: E402
from plotBed import tubes  # noqa: E402
from plotCloud import read_boundary, read_faces, read_field  # noqa: E402

case = sys.argv[1]
N, D, RHO_P, RHO, G = 10300, 0.0025, 2526.0, 1.2, 9.81
check = Checks()

def tube_triangles(name):
    """The faces of patch `name` as triangles about their centres: (T, 3, 3)."""
    mesh = os.path.join(case, "constant/polyMesh")
    points = read_field(os.path.join(mesh, "points"))
    start, n = [(p[2], p[3]) for p in read_boundary(os.path.join(mesh, "boundary")) if p[0] == name][0]
    labels, offsets = read_faces(os.path.join(mesh, "faces"), start)
    tris = []
    for f in range(n):
        P = points[labels[offsets[f]:offsets[f + 1]]]
        c = P.mean(axis=0)
        tris += [(c, P[k], P[(k + 1) % len(P)]) for k in range(len(P))]
    return np.array(tris)


def distance(points, tris):
    """Smallest distance from each point to the triangles: the plane distance
    where the projection falls inside a triangle, else to its nearest edge."""
    p = points[:, None, :]
    a, b, c = (tris[None, :, k, :] for k in range(3))
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n, axis=2, keepdims=True)
    h = np.einsum("ptk,ptk->pt", p - a, n)
    q = p - h[..., None] * n
    inside = np.ones(h.shape, bool)
    for u, v in ((a, b), (b, c), (c, a)):
        inside &= np.einsum("ptk,ptk->pt", np.cross(v - u, q - u), n) >= 0
    edge = np.full(h.shape, np.inf)
    for u, v in ((a, b), (b, c), (c, a)):
        s = np.clip(np.einsum("ptk,ptk->pt", p - u, v - u) / np.einsum("ptk,ptk->pt", v - u, v - u), 0, 1)
        edge = np.minimum(edge, np.linalg.norm(p - (u + s[..., None] * (v - u)), axis=2))
    return np.where(inside, np.abs(h), edge).min(axis=1)


tube_list = tubes(case)
triangles = [tube_triangles(name) for name in ("tube1", "tube2")]
writes = time_names(case, "lagrangian")
closest, outside = np.inf, 0
for t in writes:
    pos = cloud(case, t)[0]
    for (ty, tz, R), tris in zip(tube_list, triangles):
        near = pos[np.hypot(pos[:, 1] - ty, pos[:, 2] - tz) < R + 2 * D]
        if len(near):
            closest = min(closest, distance(near, tris).min() / (D / 2))
    outside += int((np.abs(pos[:, 0]) > 0.0075).sum() + (np.abs(pos[:, 1]) > 0.05).sum()
                   + (pos[:, 2] < 0).sum())
check("no sphere inside a tube", len(tube_list) == 2 and closest > 0.95,
      "closest centre to a tube's faces: %.4f radii, over %d writes" % (closest, len(writes)))
check("no sphere outside the bed", outside == 0, "%d centres outside" % outside)

# wallForces.dat: time, then force and moment of each wall patch
path = os.path.join(case, "postProcessing/wallForces/0/wallForces.dat")
header = [ln for ln in open(path) if ln.startswith("#")]
names = re.findall(r"(\w+):Fx", "".join(header))
rows = np.loadtxt(path)
rest = (rows[:, 0] > 0.30) & (rows[:, 0] <= 0.35)
# the spheres press down on the walls: the walls push up by -Fz
Fz = {n: -rows[rest, 1 + 6 * k + 2].mean() for k, n in enumerate(names)}
weight = N * math.pi / 6 * D**3 * (RHO_P - RHO) * G
total = sum(Fz.values())
check("walls carry the bed's weight at rest", abs(total / weight - 1) < 0.001,
      "%.5f N against %.5f N (%+.3f %%); %s"
      % (total, weight, 100 * (total / weight - 1), ", ".join("%s %.4f" % kv for kv in Fz.items())))
t1, t2 = Fz.get("tube1", 0.0), Fz.get("tube2", 0.0)
# the two tubes sit alike, but the arches of a random packing share the load
# unevenly: 4 %, 21 % and 51 % apart in three packings (each a different
# round-off history); a tube left bare, or carrying next to nothing, fails
check("both tubes carry spheres", t1 > 0 and t2 > 0 and min(t1, t2) > max(t1, t2) / 3,
      "tube1 %.4f N, tube2 %.4f N" % (t1, t2))
check("tubes.py", os.path.isfile(os.path.join(case, "tubes.dat"))
      and "stagnant cap" in open(os.path.join(case, "tubes.dat")).read(), "tubes.dat written")
check_gas_log(check, case, N)
check.finish()
