#!/usr/bin/python3
"""The immersedTube tutorial's smoke run (to 0.7 s): 1250 glass spheres of
2.5 mm poured in one layer onto a tube of 48 wall faces, at rest by 0.27 s,
air from 0.3 s, ramped to 2.1 m/s by 0.4 s (fluidized).

- Nothing lost, nothing through a wall: the log's count, and at every write
  no centre closer to the tube's faces than r (1 - 0.05) (the distance in the
  plane to the polygon of the patch's faces: each face spans the depth),
  none outside the box by more than the same, and the layer in its plane
  (no centre off the mid-plane by more than 0.05 r: the front and back walls
  hold it).
- At rest (0.27 to 0.3 s, no gas yet), the walls carry the bed: the vertical
  force on all wall patches (postProcessing/wallForces) equals the spheres'
  weight less buoyancy within 1 %, and the tube carries a part of it (more
  than 0.5 %: the spheres on its top; measured 2.5 %).
- The gas: every step's balances in the log (drag momentum, solid volume);
  at every write with gas, the volume flow out of the top equals the flow
  in at the distributor, and that equals the superficial velocity of
  0/U.air times the area, both within 1e-6 (the spheres' volume does not
  change, so the gas's cannot either).
- Fluidized (0.5 s to the end), the gas carries the bed: the mean pressure
  drop times the area is the bed's weight less buoyancy within 25 % (the
  tube takes a part, the bubbles make it swing).
- plotBed.py and animateBed.py wrote the picture and the animation.
"""
import math
import os
import re
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "../common"))
sys.path.insert(0, os.path.join(here, "../../../tutorials/common"))
from fields import pressure_drop  # noqa: E402
from foamFields import Checks, check_gas_log, cloud, time_names  # noqa: E402
from plotCloud import read_boundary, read_faces, read_field, read_foam  # noqa: E402

case = sys.argv[1]
end = float(sys.argv[2]) if len(sys.argv) > 2 else 0.7
check = Checks()

# the scene, from the case's own files
mesh = os.path.join(case, "constant/polyMesh")
points = read_field(os.path.join(mesh, "points"))
patches = {p[0]: p for p in read_boundary(os.path.join(mesh, "boundary"))}
first = min(p[2] for p in patches.values())
labels, offsets = read_faces(os.path.join(mesh, "faces"), first)
x0, x1 = points[:, 0].min(), points[:, 0].max()
y0, y1 = points[:, 1].min(), points[:, 1].max()
props = read_foam(os.path.join(case, "constant/demProperties"))[1]
N = int(re.search(r"\bnumber\s+(\d+);", props).group(1))
D = float(re.search(r"\bdiameter\s+(\S+);", props).group(1))
RHO_P = float(re.search(r"\bdensity\s+(\S+);", props).group(1))
RHO = float(re.search(r"rho\.air\s+(\S+);", open(os.path.join(case, "constant/transportProperties")).read()).group(1))
G = 9.81
r = D / 2
weight = N * math.pi / 6 * D**3 * (RHO_P - RHO) * G
area = (x1 - x0) * (y1 - y0)


def patch_faces(name):
    """The faces of a patch as lists of point coordinates."""
    _, _, start, n = patches[name]
    return [points[labels[offsets[f]:offsets[f + 1]]] for f in range(start - first, start - first + n)]


# the tube in the plane: each face's two distinct (y, z) corners
segments = []
for P in patch_faces("tube"):
    yz = np.unique(np.round(P[:, 1:], 12), axis=0)
    segments.append(yz[:2])
segments = np.array(segments)
check("the tube is a polygon of many faces", len(segments) >= 32 and all(len(s) == 2 for s in segments),
      "%d faces, each across the depth" % len(segments))


def distance_to_tube(yz):
    """Smallest distance in the plane from each point to the tube's segments."""
    a, b = segments[None, :, 0], segments[None, :, 1]
    p = yz[:, None, :]
    s = np.clip(np.einsum("pij,pij->pi", p - a, b - a) / np.einsum("pij,pij->pi", b - a, b - a), 0, 1)
    return np.linalg.norm(p - (a + s[..., None] * (b - a)), axis=2).min(axis=1)


writes = time_names(case, "lagrangian")
closest, outside, off_plane = np.inf, 0, 0.0
for t in writes:
    pos = cloud(case, t)[0]
    closest = min(closest, distance_to_tube(pos[:, 1:]).min() / r)
    outside += int((pos[:, 1] < y0 + 0.95 * r).sum() + (pos[:, 1] > y1 - 0.95 * r).sum()
                   + (pos[:, 2] < 0.95 * r).sum())
    off_plane = max(off_plane, np.abs(pos[:, 0] - 0.5 * (x0 + x1)).max() / r)
check("no sphere in the tube", closest > 0.95,
      "closest centre to the tube's faces: %.4f radii, over %d writes" % (closest, len(writes)))
check("no sphere through the side walls or the floor", outside == 0, "%d centres outside" % outside)
check("the layer stays in its plane", off_plane < 0.05, "largest offset %.2g radii" % off_plane)

# wallForces.dat: time, then force and moment of each wall patch
path = os.path.join(case, "postProcessing/wallForces/0/wallForces.dat")
names = re.findall(r"(\w+):Fx", "".join(ln for ln in open(path) if ln.startswith("#")))
rows = np.loadtxt(path)
rest = (rows[:, 0] > 0.27) & (rows[:, 0] <= 0.3)
# the spheres press down on the walls: the walls push up by -Fz
Fz = {n: -rows[rest, 1 + 6 * k + 2].mean() for k, n in enumerate(names)}
total = sum(Fz.values())
check("walls carry the bed's weight at rest", rest.any() and abs(total / weight - 1) < 0.01,
      "%.5f N against %.5f N (%+.3f %%); %s"
      % (total, weight, 100 * (total / weight - 1), ", ".join("%s %.4f" % kv for kv in Fz.items())))
check("the tube carries a part of the bed", Fz.get("tube", 0) > 0.005 * weight,
      "tube %.4f N (%.1f %% of the weight)" % (Fz.get("tube", 0), 100 * Fz.get("tube", 0) / weight))

# the gas's volume flow through the distributor and the top at each write
owner = read_field(os.path.join(mesh, "owner"))[:, 0].astype(int)
table = re.search(r"superficialVelocity\s+table\s*\((.*?)\);",
                  read_foam(os.path.join(case, "0/U.air"))[1], re.S).group(1)
ramp = np.array([[float(v) for v in re.findall(r"[-+.\deE]+", e)] for e in re.findall(r"\(([^()]*\([^()]*\))\)", table)])


def boundary_values(path, patch, n):
    """The values of a scalar field on a patch (nonuniform list), or None."""
    text = open(path).read()
    m = re.search(r"\n    %s\s*\{[^}]*?value\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\)" % patch, text)
    return np.array(m.group(2).split(), float) if m else None


worst, seen = 0.0, 0
for t in time_names(case, "phi.air"):
    Us = np.interp(float(t), ramp[:, 0], ramp[:, 3])
    if Us <= 0:
        continue
    text = open(os.path.join(case, t, "alpha.air")).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", text)
    body = text[m.end():]
    eps = np.array(body[:body.index("\n)")].split(), float)
    flows = {}
    for name in ("bottom", "top"):
        _, _, start, n = patches[name]
        phi = boundary_values(os.path.join(case, t, "phi.air"), name, n)
        flows[name] = (eps[owner[start:start + n]] * phi).sum()
    expected = Us * area
    worst = max(worst, abs(-flows["bottom"] / expected - 1), abs(flows["top"] / expected - 1))
    seen += 1
check("gas volume flow in = superficial velocity x area = flow out", seen > 0 and worst < 1e-6,
      "largest relative difference %.2g over %d writes" % (worst, seen))

t, dp = pressure_drop(case, "pBottom", "pTop", RHO)
fluid = t > 0.5
mean = np.average(dp[fluid], weights=np.gradient(t[fluid])) * area if fluid.sum() > 1 else 0.0
check("the gas carries the fluidized bed", abs(mean / weight - 1) < 0.25,
      "mean pressure drop x area %.4f N over %.2f-%.2f s against the weight %.4f N (%+.1f %%)"
      % (mean, t[fluid][0] if fluid.any() else 0, t[-1], weight, 100 * (mean / weight - 1)))

log = check_gas_log(check, case, N)
check("ran to the end", "\nEnd\n" in log and ("Time = %g " % end) in log, "'Time = %g' and 'End' in the log" % end)
for name, least in (("immersedTube.png", 30000), ("immersedTube.gif", 100000)):
    path = os.path.join(case, name)
    size = os.path.getsize(path) if os.path.exists(path) else 0
    check("%s written" % name, size > least, "%s: %d bytes" % (path, size))
check.finish()
