#!/usr/bin/python3
"""Checks of the openOutlet case: removal at an open patch, against free fall.

Nothing touches anything while the lattice falls, so each centre falls
exactly as z(t) = z0 - g t^2 / 2 (velocity Verlet is exact for constant
force). From the cloud written at t_w (all still inside) each sphere's z0 is
known; it must be removed in the coupling step in which its centre crosses
z = 0, t = sqrt(2 z0 / g). The log's running count of removed spheres must
equal, at every step, the number whose crossing time has passed.
"""
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../../../tutorials/common"))
from plotCloud import find_file, read_field  # noqa: E402

case = sys.argv[1]
N, G, DT = 60, 9.81, 0.001
results = []


def check(name, ok, detail):
    results.append(ok)
    print("%s %s: %s" % ("PASS" if ok else "FAIL", name, detail))


log = open(os.path.join(case, "log.rigidDemFoam")).read()
steps = [(float(t), int(n)) for t, n in re.findall(r"^Time = (\S+) .* left (\d+) ", log, re.M)]
check("ran", len(steps) == 200, "%d time steps" % len(steps))

t_w = 0.05
pos = read_field(find_file(os.path.join(case, "0.05/lagrangian/demCloud/positions")))[:, :3]
U = read_field(find_file(os.path.join(case, "0.05/lagrangian/demCloud/U")))
check("all inside at the first write", len(pos) == N, "%d particles at t = %g s" % (len(pos), t_w))
check("free fall so far", np.allclose(U[:, 2], -G * t_w, rtol=1e-9) and np.allclose(U[:, :2], 0),
      "U_z = %.9g m/s, expected %.9g" % (U[:, 2].mean(), -G * t_w))

z0 = pos[:, 2] + 0.5 * G * t_w**2
t_exit = np.sqrt(2 * z0 / G)
bad = []
for t, n in steps:
    expected = int(np.sum(t_exit <= t + 1e-12))
    ambiguous = np.any(np.abs(t_exit - t) < 1e-9)
    if n != expected and not ambiguous:
        bad.append((t, n, expected))
check("removed when the centre crosses the outlet", not bad,
      "first exit predicted at %.5f s; mismatches (t, logged, predicted): %s" % (t_exit.min(), bad[:5]))
check("every sphere left through the outlet",
      "Particles left through patch outlet: %d" % N in log and "remaining: 0" in log
      and "leaked through walls: 0," in log, "from the log's final lines")
last_cloud = find_file(os.path.join(case, "0.2/lagrangian/demCloud/positions"))
n_last = len(read_field(last_cloud)) if last_cloud else 0
check("cloud empty at the end", n_last == 0, "%d parcels written at t = 0.2 s" % n_last)

print("%d passed, %d failed" % (sum(results), len(results) - sum(results)))
sys.exit(0 if all(results) else 1)
