#!/usr/bin/python3
"""Checks of the settlingBox tutorial's results.

1. No particle is ever outside the box (every write time), none is lost:
   the box is closed, so the count stays at the injected number.
2. The kinetic energy decays: at the end it is below 1 % of its peak.
3. Once settled, the walls carry the bed's weight: the time-averaged force
   on the floor over the last writes equals N m g within 1 % (analytical:
   without friction the side walls take no vertical load), and the side
   walls' net force is zero to within 1 % of the weight.
4. The bed height is plausible: the solid fraction N V_p / (A h) of the
   bed (h: mean height of the top layer of particles) lies in 0.55..0.68,
   the range of random packings of equal frictionless spheres.
5. foamToVTK wrote the cloud with every particle and the fields d, U, omega.
6. (with a second case) a restart from the second-last write reads the cloud
   and the contacts' tangential springs (uniform/demContactHistory) back:
   same particles, the kinetic energy of its first steps equals the
   continuous run's to 1e-4, and the final positions agree with the
   continuous run's to 1e-4 d in the median. They are not bitwise equal: the
   files hold 12 digits, and the first force evaluation after a restart sees
   the full-step velocity where the continuous run saw the half-step one
   (velocity Verlet); seen: median 2e-11 m. A restart that lost the springs
   was off by 3e-7 m, one that lost the velocities would be off by ~1e-4 m.
7. (with a third case) decomposePar splits the last write's cloud over two
   processors, each holding some of it, and reconstructPar puts it back:
   every particle, by origId, with the very d, U and omega written, and its
   position to 1e-12 m (rebuilt from the barycentric coordinates).
Prints 'PASS ...'/'FAIL ...' per check and a summary line; exit 1 on failure.
"""
import glob
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../../../tutorials/common"))
from plotCloud import find_file, read_field  # noqa: E402

case = sys.argv[1]
N, D, RHO, G = 3000, 0.0025, 2500.0, 9.81
BOX = np.array([0.04, 0.04, 0.1])
mass = RHO * math.pi / 6 * D**3
weight = N * mass * G
results = []


def check(name, ok, detail):
    results.append(ok)
    print("%s %s: %s" % ("PASS" if ok else "FAIL", name, detail))


times = sorted((float(t), t) for t in os.listdir(case)
               if re.fullmatch(r"[0-9.e+-]+", t) and os.path.isdir(os.path.join(case, t, "lagrangian")))
check("cloud written", len(times) >= 3, "%d write times with a cloud" % len(times))

worst_out, counts = 0.0, []
for _, t in times:
    pos = read_field(find_file(os.path.join(case, t, "lagrangian/demCloud/positions")))[:, :3]
    counts.append(len(pos))
    below = np.max(-pos)
    above = np.max(pos - BOX)
    worst_out = max(worst_out, below, above)
check("inside the box", worst_out <= 0.0, "largest excursion of a centre outside %.3g m" % worst_out)
check("no particle lost", all(c == N for c in counts), "counts %s" % sorted(set(counts)))

log = open(os.path.join(case, "log.rigidDemFoam")).read()
ke = [float(x) for x in re.findall(r"kinetic energy (\S+) J", log)]
check("kinetic energy decays", len(ke) > 10 and ke[-1] < 0.01 * max(ke),
      "peak %.3g J, final %.3g J" % (max(ke), ke[-1]))
check("no leak reported", "leaked through walls: 0," in log, "from the log's final line")

dat = np.loadtxt(os.path.join(case, "postProcessing/wallForces/0/wallForces.dat"))
with open(os.path.join(case, "postProcessing/wallForces/0/wallForces.dat")) as f:
    cols = [l for l in f if l.startswith("# Time")][0].split()[1:]
col = {c: i for i, c in enumerate(cols)}
last = dat[dat[:, 0] >= dat[-1, 0] - 0.05]
floor_fz = last[:, col["floor:Fz"]].mean()
side = np.abs(last[:, [col["sideWalls:Fx"], col["sideWalls:Fy"], col["sideWalls:Fz"]]].mean(axis=0)).max()
check("floor carries the weight", abs(-floor_fz - weight) < 0.01 * weight,
      "floor Fz %.6g N, N m g = %.6g N (%.3f %%)" % (floor_fz, weight, 100 * (-floor_fz - weight) / weight))
check("side walls balance", side < 0.01 * weight, "largest net side-wall force %.3g N" % side)

pos = read_field(find_file(os.path.join(case, times[-1][1], "lagrangian/demCloud/positions")))[:, :3]
z = np.sort(pos[:, 2])
top = z[-144:].mean() + D / 2  # about one layer of the 40 mm x 40 mm bed
phi = N * math.pi / 6 * D**3 / (BOX[0] * BOX[1] * top)
check("bed height plausible", 0.55 <= phi <= 0.68, "bed height %.4g m, solid fraction %.3f" % (top, phi))

def vtp_index(path):
    m = re.search(r"_(\d+)\.vtp$", path)
    return int(m.group(1)) if m else -1


vtp = sorted(set(glob.glob(os.path.join(case, "VTK/**/demCloud*.vtp"), recursive=True)), key=vtp_index)
if vtp:
    text = open(vtp[-1], "rb").read(200000).decode("latin-1")
    npts = re.findall(r"NumberOfPoints=[\"'](\d+)[\"']", text)
    fields = set(re.findall(r"Name=[\"'](\w+)[\"']", text))
    ok = npts and int(npts[0]) == N and {"d", "U", "omega"} <= fields
    check("foamToVTK cloud", bool(ok), "%s: %s points, fields %s" % (os.path.relpath(vtp[-1], case), npts[:1], sorted(fields)))
else:
    check("foamToVTK cloud", False, "no demCloud .vtp under VTK/")

if len(sys.argv) > 2:
    restart = sys.argv[2]
    rlog = open(os.path.join(restart, "log.rigidDemFoam")).read()
    check("restart reads the cloud", "Restarting from %d particles" % N in rlog, "from the restart log")
    steps = re.findall(r"^Time = (\S+) .*kinetic energy (\S+) J", rlog, re.M)
    full = dict(re.findall(r"^Time = (\S+) .*kinetic energy (\S+) J", log, re.M))
    rel = [abs(float(k) - float(full[t])) / float(full[t]) for t, k in steps[:3] if t in full]
    check("restart continues the state", len(rel) == 3 and max(rel) < 1e-4,
          "kinetic energy of the first steps vs the continuous run: %s" % ["%.1e" % r for r in rel])
    t_end = times[-1][1]

    def by_id(case_dir):
        pos = read_field(find_file(os.path.join(case_dir, t_end, "lagrangian/demCloud/positions")))[:, :3]
        ids = read_field(find_file(os.path.join(case_dir, t_end, "lagrangian/demCloud/origId")))[:, 0]
        return pos[np.argsort(ids)]

    a, b = by_id(case), by_id(restart)
    dev = np.linalg.norm(a - b, axis=1) if len(a) == len(b) else np.array([np.inf])
    check("restart reaches the same state", np.median(dev) < 1e-4 * D,
          "median deviation of final positions %.3g m, largest %.3g m" % (np.median(dev), dev.max()))

if len(sys.argv) > 3:
    tools, t_end = sys.argv[3], times[-1][1]

    def cloud_field(time_dir, name):
        return read_field(find_file(os.path.join(time_dir, "lagrangian/demCloud", name)))

    shares = [len(cloud_field(os.path.join(tools, "processor%d" % k, t_end), "origId")) for k in (0, 1)]
    check("decomposePar splits the cloud", min(shares) > 0 and sum(shares) == N,
          "processor0 %d, processor1 %d particles" % tuple(shares))

    def fields_by_id(time_dir):
        ids = cloud_field(time_dir, "origId")[:, 0]
        order = np.argsort(ids)
        return ids[order], {f: cloud_field(time_dir, f)[order] for f in ("positions", "d", "U", "omega")}

    ids_a, a = fields_by_id(os.path.join(case, t_end))
    ids_b, b = fields_by_id(os.path.join(tools, t_end))
    same = len(ids_a) == len(ids_b) and np.array_equal(ids_a, ids_b)
    exact = same and all(np.array_equal(a[f], b[f]) for f in ("d", "U", "omega"))
    moved = np.abs(a["positions"][:, :3] - b["positions"][:, :3]).max() if same else np.inf
    check("reconstructPar gives the cloud back", exact and moved <= 1e-12,
          "%d of %d particles by origId, d, U and omega %s, positions to %.1e m" % (
              len(ids_b), len(ids_a), "identical" if exact else "differ", moved))

print("%d passed, %d failed" % (sum(results), len(results) - sum(results)))
sys.exit(0 if all(results) else 1)
