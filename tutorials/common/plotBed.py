#!/usr/bin/python3
"""Pictures of a bed: the void fraction behind, the spheres coloured by speed.

    plotBed.py RUN TIME [TIME ...] [--output FILE.png] [--slab WIDTH] [--cloud NAME]
               [--also RUN2 CLOUD2] [--labels LABEL LABEL2]

RUN is a case on a blockMesh box whose blockMeshDict defines x0 x1 y0 y1
height nDepth nWidth nHeight (the bubblingBed and tubeBed tutorials). One
panel per time, side by side: the y-z plane, the void fraction alpha.air as a
grey map (the cell layer at mid-depth x; averaged over the depth on a grid of
the background cells, 5 mm, where snappyHexMesh cut the mesh, which 0/C and
0/V mark), and
the spheres whose centres lie within WIDTH/2 of the mid-plane (default: one
cell; the whole depth on a cut mesh) as circles of their size coloured by
speed. The searchableCylinder tubes of system/snappyHexMeshDict are drawn as
black outlines. With --also, a second row shows another run of the same bed
(DPMFoam's: CLOUD2 kinematicCloud) at the same times, on the same colour scale.
"""
import argparse
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bubbleTools import DepthAveragedVoidFraction, StructuredVoidFraction  # noqa: E402
from plotCloud import find_file, read_field  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def tubes(case):
    """(y, z, radius) of each searchableCylinder along x in snappyHexMeshDict."""
    path = os.path.join(case, "system/snappyHexMeshDict")
    if not os.path.isfile(path):
        return []
    found = re.findall(r"searchableCylinder;\s*point1\s*\(\s*\S+\s+(\S+)\s+(\S+)\s*\);"
                       r"\s*point2[^;]*;\s*radius\s+(\S+);", open(path).read())
    return [tuple(float(v) for v in t) for t in found]


def row(run, cloud_name, times, slab_width):
    """The panels of one run: (time, void fraction map, centres, diameters, speeds)."""
    cut = os.path.isfile(os.path.join(run, "0/C"))
    grid = DepthAveragedVoidFraction(run, 0.005) if cut else StructuredVoidFraction(run)
    nx = grid.n[0]
    slab = slab_width if slab_width else (grid.x1 - grid.x0) / (1 if cut else nx)
    xm = 0.5 * (grid.x0 + grid.x1)
    panels = []
    for t in times:
        eps = grid(t)
        eps = eps if cut else eps[:, :, nx // 2]
        cloud = os.path.join(run, t, "lagrangian", cloud_name)
        pos = read_field(find_file(os.path.join(cloud, "positions")))[:, :3]
        U = read_field(find_file(os.path.join(cloud, "U")))
        d = read_field(find_file(os.path.join(cloud, "d")))[:, 0]
        near = np.abs(pos[:, 0] - xm) <= 0.5 * slab + 1e-12
        panels.append((t, eps, pos[near], d[near], np.linalg.norm(U[near], axis=1),
                       np.percentile(pos[:, 2], 99.5)))
    return grid, panels


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("times", nargs="+")
    ap.add_argument("--output", default=None)
    ap.add_argument("--slab", type=float, default=None)
    ap.add_argument("--cloud", default="demCloud", help="demCloud (ours) or kinematicCloud (DPMFoam)")
    ap.add_argument("--also", nargs=2, action="append", default=[], metavar=("RUN", "CLOUD"),
                    help="a second row: another run of the same bed at the same times")
    ap.add_argument("--labels", nargs="+", default=None, help="one label per row")
    a = ap.parse_args()
    runs = [(a.run, a.cloud)] + [tuple(x) for x in a.also]
    rows = [row(run, cloud, a.times, a.slab) for run, cloud in runs]
    speed_max = max(np.percentile(p[4], 99) for _, panels in rows for p in panels if len(p[4]))
    top = max(p[5] for _, panels in rows for p in panels)
    fig, axes = plt.subplots(len(rows), len(a.times), squeeze=False, sharey=True,
                             figsize=(2.0 * len(a.times) + 1.5, 4.5 * len(rows)))
    for r, ((grid, panels), (run, _)) in enumerate(zip(rows, runs)):
        for ax, (t, eps, pos, d, speed, _) in zip(axes[r], panels):
            ax.imshow(eps, origin="lower", extent=(grid.y0, grid.y1, 0, grid.height), cmap="Greys_r",
                      vmin=0.3, vmax=1.0, interpolation="nearest")
            circles = PatchCollection([Circle((p[1], p[2]), rad) for p, rad in zip(pos, 0.5 * d)],
                                      cmap="plasma", linewidths=0)
            circles.set_array(speed)
            circles.set_clim(0, max(speed_max, 1e-6))
            ax.add_collection(circles)
            for ty, tz, tr in tubes(run):
                ax.add_patch(Circle((ty, tz), tr, fill=False, color="k", lw=1))
            ax.set_xlim(grid.y0, grid.y1)
            # the bed and some freeboard
            ax.set_ylim(0, min(grid.height, 1.4 * top + 0.02))
            ax.set_aspect("equal")
            ax.set_title("t = %s s" % t, fontsize=9)
            ax.set_xticks([])
        label = a.labels[r] if a.labels and r < len(a.labels) else ""
        axes[r][0].set_ylabel(("%s\n" % label if label else "") + "height [m]")
    fig.colorbar(circles, ax=axes.ravel().tolist(), label="sphere speed [m/s]", shrink=0.8)
    out = a.output or os.path.join(a.run, "bed.png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
