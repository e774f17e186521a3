#!/usr/bin/python3
"""Chart of error against run time for each wall method (from dem-wallcost
and dpmfoamWalls.py)."""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = [l.split() for l in open(sys.argv[1]) if l.strip() and not l.startswith("#")]
FLOOR = 1e-16  # exact results are drawn at this floor of the log axis
fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
for ax, (err_col, t_col, title, unit) in zip(axes, [(2, 3, "sphere rolling across a tessellated floor", "largest deviation / R"),
                                                     (4, 5, "sphere at rest in a 30° V-groove", "wall force error (relative)")]):
    for r in rows:
        label = {"gluedSpheres": "glued spheres, r = %s R" % r[1],
                 "DPMFoam": "DPMFoam wallSpringSliderDashpot (whole solver, gas included)"}.get(r[0], r[0])
        marker = {"rigid": "o", "faceInterior": "s", "DPMFoam": "D"}.get(r[0], "^")
        ax.loglog(float(r[t_col]), max(float(r[err_col]), FLOOR), marker, ms=9, label=label)
    ax.set_xlabel("run time [s]")
    ax.set_ylabel(unit + " (exact drawn at 1e-16)")
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", lw=0.3)
axes[1].legend(fontsize=8, loc="center right")
fig.suptitle("Wall methods: accuracy against cost (RIGID is exact on both)")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
print("wrote", sys.argv[2])
