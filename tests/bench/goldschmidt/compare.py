#!/usr/bin/python3
"""Side by side: DPMFoam and rigidDemFoam on the same case over the same interval.

Speed: wall time per simulated second and the ratio. Physics, over the
second half of the interval: the mean pressure drop bottom to top (area
averages every step), and at the last write the bed height (the height
below which 95 % of the particles lie), the solid fraction against height
(the alpha.air field averaged over each cell layer of the mesh)
and the particles' speeds (mean |U|, rms vertical velocity).

    compare.py <work> <simulated seconds> [small]
"""
import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../../cases/common"))
from foamFields import internal_field, read_field, find_file  # noqa: E402
from fields import pressure_drop  # noqa: E402

work, interval = sys.argv[1], float(sys.argv[2])
small = len(sys.argv) > 3 and sys.argv[3] == "small"
RHO = 1.2
# mesh, height, particles and cross-section, as makeCases.py built the bed
bed = json.load(open(os.path.join(work, "bed.json")))
(NX, NY, NZ), H, N = bed["cells"], bed["height"], bed["particles"]
AREA = bed["depth"] * bed["width"]
NAME = "small bed" if small else "Goldschmidt"
CLOUDS = {"DPMFoam": "kinematicCloud", "rigidDemFoam": "demCloud"}


def last_time(case):
    times = [d for d in os.listdir(case) if d.replace(".", "").replace("e-", "").isdigit() and d != "0"]
    return max(times, key=float)


def run_times(case, solver):
    """Wall and CPU time [s] of the run. A run restarted once keeps its first
    leg's log as log.<solver>.leg1, the second's as log.<solver> with its
    wall time in time.leg2.txt; the first leg counts up to the restart time
    (its wall time from its log's ClockTime there, its CPU time from
    ExecutionTime)."""
    def steps(log):
        return [(float(t), float(e), float(c)) for t, e, c in re.findall(
            r"^Time = (\S+)\n.*?ExecutionTime = (\S+) s\s+ClockTime = (\S+) s", log, re.M | re.S)]
    log = open(os.path.join(case, "log." + solver)).read()
    cpu = float(re.findall(r"ExecutionTime = (\S+) s", log)[-1])
    leg1 = os.path.join(case, "log.%s.leg1" % solver)
    if not os.path.isfile(leg1):
        return float(open(os.path.join(case, "time.txt")).read().split()[-1]), cpu
    restart = steps(log)[0][0]
    before = [s for s in steps(open(leg1).read()) if s[0] < restart - 1e-12][-1]
    wall2 = float(open(os.path.join(case, "time.leg2.txt")).read().split()[-1])
    return before[2] + wall2, before[1] + cpu


rows = {}
for solver in ["DPMFoam", "rigidDemFoam"]:
    case = os.path.join(work, solver)
    # the CPU time too (OpenFOAM's ExecutionTime), which other work on the
    # machine does not inflate as it does the wall time
    wall, cpu = run_times(case, solver)
    t, dp = pressure_drop(case, "pBottom", "pTop", RHO)
    late = t > interval / 2
    time = last_time(case)
    pos = read_field(find_file(os.path.join(case, time, "lagrangian", CLOUDS[solver], "positions")))[:, :3]
    U = read_field(find_file(os.path.join(case, time, "lagrangian", CLOUDS[solver], "U")))
    alpha = internal_field(os.path.join(case, time, "alpha.air"), NX * NY * NZ)[:, 0]
    profile = 1 - alpha.reshape(NZ, NX * NY).mean(axis=1)
    rows[solver] = dict(
        wall=wall, cpu=cpu, per_second=wall / interval, dp=dp[late].mean(), dp_std=dp[late].std(),
        height=np.percentile(pos[:, 2], 95), n=len(pos), speed=np.linalg.norm(U, axis=1).mean(),
        uz_rms=np.sqrt((U[:, 2] ** 2).mean()), profile=profile, t=t, dp_series=dp, time=time)

d, o = rows["DPMFoam"], rows["rigidDemFoam"]
lines = [
    "# %s, %g s simulated on this machine (2 cores, serial runs)" % (NAME, interval),
    "# quantity                          DPMFoam        rigidDemFoam",
    "wall time [s]                       %-14.1f %.1f" % (d["wall"], o["wall"]),
    "wall time per simulated second [s]  %-14.1f %.1f" % (d["per_second"], o["per_second"]),
    "speed-up (DPMFoam / rigidDemFoam)   %.2f" % (d["wall"] / o["wall"]),
    "CPU time [s]                        %-14.1f %.1f" % (d["cpu"], o["cpu"]),
    "speed-up by CPU time                %.2f" % (d["cpu"] / o["cpu"]),
    "pressure drop, 2nd half [Pa]        %-14.1f %.1f" % (d["dp"], o["dp"]),
    "  its standard deviation [Pa]       %-14.1f %.1f" % (d["dp_std"], o["dp_std"]),
    "bed weight per area [Pa]            %.1f (reached once the bed has settled)"
    % (N * 2526 * np.pi / 6 * 0.0025**3 * 9.81 / AREA),
    "bed height (95 %% of particles) [m]  %-14.4f %.4f" % (d["height"], o["height"]),
    "particles at the end                %-14d %d" % (d["n"], o["n"]),
    "mean particle speed [m/s]           %-14.4f %.4f" % (d["speed"], o["speed"]),
    "rms vertical velocity [m/s]         %-14.4f %.4f" % (d["uz_rms"], o["uz_rms"]),
]
text = "\n".join(lines)
print(text)
open(os.path.join(work, "comparison.dat"), "w").write(text + "\n")

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
fig, ax = plt.subplots(1, 3, figsize=(13, 4.2))
z = (np.arange(NZ) + 0.5) * H / NZ
for name, r, style in [("DPMFoam", d, "-"), ("rigidDemFoam", o, "--")]:
    ax[0].plot(r["profile"], z, style, label=name)
    ax[1].plot(r["t"], r["dp_series"], style, label=name, lw=0.8)
ax[0].set_xlabel("solid fraction (layer average)")
ax[0].set_ylabel("height [m]")
ax[0].set_title("t = %s s" % o["time"])
ax[0].legend()
# the first steps' start-up spike would hide the rest
late_values = np.concatenate([r["dp_series"][r["t"] > 0.1 * interval] for r in (d, o)])
ax[1].set_ylim(0, 1.2 * np.percentile(late_values, 99.5))
ax[1].set_xlabel("time [s]")
ax[1].set_ylabel("pressure drop [Pa]")
ax[1].legend()
ax[2].bar(["DPMFoam", "rigidDemFoam"], [d["per_second"], o["per_second"]], color=["grey", "tab:blue"])
ax[2].set_ylabel("wall time per simulated second [s]")
ax[2].set_title("speed-up %.1fx" % (d["wall"] / o["wall"]))
fig.tight_layout()
png = os.path.join(work, "comparison.png")
fig.savefig(png, dpi=110)
print(png)
