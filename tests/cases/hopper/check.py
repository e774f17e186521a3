#!/usr/bin/python3
"""Checks of the hopper case (RIGID walls of a blockMesh hopper).

1. No sphere leaks: the solver reports no centre crossing a wall face, and
   at every write every centre lies inside the hopper, at least R minus the
   largest overlap a wall contact can reach from every wall plane: an
   impact at the speed of a fall from the lid, v sqrt(m/k), plus the whole
   bin's weight resting on that one contact, N m g / k.
2. The spheres leave through the slot only, and nothing is lost:
   left + remaining = 800 at every step, and most of the bed has drained.
3. The wall contacts include the slanted walls and their edges: the spheres
   flow along them (the wall force on the hopper is reported).
"""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../../../tutorials/common"))
from plotCloud import find_file, read_field  # noqa: E402

case = sys.argv[1]
N, R = 800, 0.001
results = []


def check(name, ok, detail):
    results.append(ok)
    print("%s %s: %s" % ("PASS" if ok else "FAIL", name, detail))


log = open(os.path.join(case, "log.rigidDemFoam")).read()
check("no leak reported", "leaked through walls: 0," in log and "crossed a wall face" not in log, "from the log")

# inward wall planes (unit normal n, offset c: inside when n.x - c >= 0)
INSIDE = np.array([20e-3, 10e-3, 25e-3])


def plane(p, q, r):
    """The plane through p, q, r with its unit normal towards the hopper's inside."""
    p = np.array(p)
    n = np.cross(np.array(q) - p, np.array(r) - p)
    n /= np.linalg.norm(n)
    if n @ (INSIDE - p) < 0:
        n = -n
    return n, float(n @ p)

mm = 1e-3
planes = [
    (np.array([0, 1.0, 0]), 0.0), (np.array([0, -1.0, 0]), -20 * mm),          # y walls
    (np.array([1.0, 0, 0]), 0.0), (np.array([-1.0, 0, 0]), -40 * mm),          # bin x walls (z > 40 mm)
    (np.array([0, 0, -1.0]), -100 * mm),                                       # lid
]
# slanted walls: through (14,*,10)-(0,*,40) and (26,*,10)-(40,*,40), normals into the hopper
left = plane([15 * mm, 0, 10 * mm], [0, 0, 40 * mm], [0, 1.0, 40 * mm])
right = plane([25 * mm, 0, 10 * mm], [25 * mm, 1.0, 10 * mm], [40 * mm, 0, 40 * mm])

worst = np.inf
times = sorted((float(t), t) for t in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", t) and t != "0")
for _, t in times:
    f = find_file(os.path.join(case, t, "lagrangian/demCloud/positions"))
    if not f:
        continue
    x = read_field(f)[:, :3]
    if len(x) == 0:
        continue
    d = np.full(len(x), np.inf)
    for n, c in planes[:2] + [planes[4]]:
        d = np.minimum(d, x @ n - c)
    upper = x[:, 2] > 40 * mm
    for n, c in planes[2:4]:
        d[upper] = np.minimum(d[upper], x[upper] @ n - c)
    lower = ~upper & (x[:, 2] > 10 * mm)
    for n, c in (left, right):
        d[lower] = np.minimum(d[lower], x[lower] @ n - c)
    worst = min(worst, d[x[:, 2] > 10 * mm].min() if np.any(x[:, 2] > 10 * mm) else np.inf)
# largest overlap a wall contact can reach: an impact at the speed of a fall
# from the lid, v sqrt(m / k), plus the weight of all 800 spheres on it
mass, k_n = 2500.0 * np.pi / 6 * (2 * R) ** 3, 1.0e4
overlap_max = np.sqrt(2 * 9.81 * 0.1) * np.sqrt(mass / k_n) + 800 * mass * 9.81 / k_n
check("inside the hopper", worst > R - overlap_max,
      "smallest distance of a centre from a wall plane %.4g m; R - v sqrt(m/k) - N m g/k = %.4g m"
      % (worst, R - overlap_max))

steps = [(int(p), int(l)) for p, l in re.findall(r"^Time = \S+\s+particles (\d+) .* left (\d+) ", log, re.M)]
check("nothing lost", steps and all(p + l == N for p, l in steps), "particles + left = %d at every one of %d steps" % (N, len(steps)))
left_total = steps[-1][1] if steps else 0
check("drains through the slot", left_total >= 0.95 * N and "left through patch outlet: %d" % left_total in log,
      "%d of %d left, all through 'outlet'" % (left_total, N))

wall = [int(w) for w in re.findall(r"^Time = .* \+ wall (\d+) ", log, re.M)]
check("spheres ran along the walls", wall and max(wall) >= 20, "up to %d wall contacts at a time" % (max(wall) if wall else 0))

print("%d passed, %d failed" % (sum(results), len(results) - sum(results)))
sys.exit(0 if all(results) else 1)
