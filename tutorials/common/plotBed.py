#!/usr/bin/python3
"""Pictures of a bed: the void fraction behind, the spheres coloured by speed.

    plotBed.py RUN TIME [TIME ...] [--output FILE.png] [--slab WIDTH] [--cloud NAME]
               [--also RUN2 CLOUD2] [--labels LABEL LABEL2] [--dpi DPI]
               [--mesh] [--window Y0 Y1 Z0 Z1] [--panel WIDTH HEIGHT]

RUN is a case on a blockMesh box whose blockMeshDict defines x0 x1 y0 y1
height nDepth nWidth nHeight (the bubblingBed and tubeBed tutorials), or any
mesh one cell deep in x (the immersedTube tutorial's O-grid). One panel per
time, side by side: the y-z plane, the void fraction alpha.air as a grey map
(the cell layer at mid-depth x; averaged over the depth on a grid of the
background cells, 5 mm, where snappyHexMesh cut the mesh, which 0/C and 0/V
mark; each cell itself on a mesh one cell deep), and the spheres whose
centres lie within WIDTH/2 of the mid-plane (default: one cell; the whole
depth on a cut mesh) as circles of their size coloured by speed. The
searchableCylinder tubes of system/snappyHexMeshDict are drawn as black
outlines; on a mesh one cell deep, the wall faces themselves are (each a
segment in the plane: a tube shows as the polygon of its faces). With --also,
a second row shows another run of the same bed (DPMFoam's: CLOUD2
kinematicCloud) at the same times, on the same colour scale.
"""
import argparse
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bubbleTools import DepthAveragedVoidFraction, StructuredVoidFraction  # noqa: E402
from fields import internal_field  # noqa: E402
from plotCloud import find_file, read_boundary, read_faces, read_field  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection, PolyCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def tubes(case):
    """(y, z, radius) of each searchableCylinder along x in snappyHexMeshDict."""
    path = os.path.join(case, "system/snappyHexMeshDict")
    if not os.path.isfile(path):
        return []
    found = re.findall(r"searchableCylinder;\s*point1\s*\(\s*\S+\s+(\S+)\s+(\S+)\s*\);"
                       r"\s*point2[^;]*;\s*radius\s+(\S+);", open(path).read())
    return [tuple(float(v) for v in t) for t in found]


class CellLayer:
    """A mesh one cell deep in x: each cell is drawn as its face on the front
    (the boundary faces at the smallest x), the walls as the segments their
    faces make in the y-z plane (the wall faces whose normal lies in it)."""

    def __init__(self, case):
        self.case = case
        mesh = os.path.join(case, "constant/polyMesh")
        points = read_field(find_file(os.path.join(mesh, "points")))
        owner = read_field(find_file(os.path.join(mesh, "owner")))[:, 0].astype(int)
        patches = read_boundary(find_file(os.path.join(mesh, "boundary")))
        first = min(p[2] for p in patches)
        labels, offsets = read_faces(find_file(os.path.join(mesh, "faces")), first)
        self.x0, self.x1 = points[:, 0].min(), points[:, 0].max()
        self.y0, self.y1 = points[:, 1].min(), points[:, 1].max()
        self.height = points[:, 2].max()
        self.n = (1,)
        self.n_cells = int(owner.max()) + 1
        tol = 1e-9 * (self.x1 - self.x0)
        self.polygons, self.cell, self.walls = [], [], []
        for name, kind, start, count in patches:
            for f in range(start - first, start - first + count):
                P = points[labels[offsets[f]:offsets[f + 1]]]
                if np.all(P[:, 0] < self.x0 + tol):
                    self.polygons.append(P[:, 1:])
                    self.cell.append(owner[first + f])
                elif kind == "wall" and np.ptp(P[:, 0]) > tol:
                    yz = P[:, 1:]
                    d = np.linalg.norm(yz[:, None] - yz[None], axis=2)
                    i, j = np.unravel_index(np.argmax(d), d.shape)
                    self.walls.append((yz[i], yz[j]))
        if len(self.polygons) != self.n_cells:
            sys.exit("plotBed.py: %s is not one cell deep in x (%d cells, %d front faces)"
                     % (case, self.n_cells, len(self.polygons)))
        self.cell = np.array(self.cell)

    def __call__(self, time):
        """The void fraction of each front face's cell at `time`."""
        return internal_field(os.path.join(self.case, time, "alpha.air"), self.n_cells)[self.cell, 0]


def box_grid(run):
    """Whether system/blockMeshDict defines the box of the bubblingBed and
    tubeBed tutorials (x0 x1 y0 y1 height nDepth nWidth nHeight)."""
    bmd = os.path.join(run, "system/blockMeshDict")
    return os.path.isfile(bmd) and re.search(r"^\s*nWidth\s", open(bmd).read(), re.M) is not None


def open_grid(run):
    """The void-fraction grid of a run: StructuredVoidFraction (a blockMesh
    box), DepthAveragedVoidFraction (a box cut by snappyHexMesh: 0/C) or
    CellLayer (any mesh one cell deep)."""
    if not box_grid(run):
        return CellLayer(run)
    if os.path.isfile(os.path.join(run, "0/C")):
        return DepthAveragedVoidFraction(run, 0.005)
    return StructuredVoidFraction(run)


def row(run, cloud_name, times, slab_width):
    """The panels of one run: (time, void fraction map, centres, diameters, speeds)."""
    grid = open_grid(run)
    layer = isinstance(grid, CellLayer)
    cut = isinstance(grid, DepthAveragedVoidFraction) or layer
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


def draw_panel(ax, grid, run, panel, speed_max, top, title=None, mesh=False, window=None):
    """One panel on `ax`: the void fraction, the spheres by speed on the scale
    0 to speed_max, the walls; the bed up to 1.4 `top` + 20 mm, or the
    `window` (y0, y1, z0, z1). With `mesh`, the cells' edges (a mesh one cell
    deep). Returns the spheres' collection (for a colour bar)."""
    t, eps, pos, d, speed, _ = panel
    if isinstance(grid, CellLayer):
        # the cells' own edges in their colour, so no seam shows between them
        # (or in grey: the mesh)
        cells = PolyCollection(grid.polygons, cmap="Greys_r", edgecolors="0.6" if mesh else "face",
                               linewidths=0.5 if mesh else 0.3)
        cells.set_array(eps)
        cells.set_clim(0.3, 1.0)
        ax.add_collection(cells)
    else:
        ax.imshow(eps, origin="lower", extent=(grid.y0, grid.y1, 0, grid.height), cmap="Greys_r",
                  vmin=0.3, vmax=1.0, interpolation="nearest")
    # circles of the spheres' diameters in data units
    circles = EllipseCollection(d, d, np.zeros(len(d)), units="xy", offsets=pos[:, 1:3],
                                offset_transform=ax.transData, cmap="plasma", linewidths=0)
    circles.set_array(speed)
    circles.set_clim(0, max(speed_max, 1e-6))
    ax.add_collection(circles)
    if isinstance(grid, CellLayer):
        ax.add_collection(LineCollection(grid.walls, colors="k", linewidths=1))
    else:
        for ty, tz, tr in tubes(run):
            ax.add_patch(Circle((ty, tz), tr, fill=False, color="k", lw=1))
    if window:
        ax.set_xlim(window[0], window[1])
        ax.set_ylim(window[2], window[3])
    else:
        ax.set_xlim(grid.y0, grid.y1)
        # the bed and some freeboard
        ax.set_ylim(0, min(grid.height, 1.4 * top + 0.02))
    ax.set_aspect("equal")
    ax.set_title(title or "t = %s s" % t, fontsize=9)
    ax.set_xticks([])
    return circles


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
    ap.add_argument("--dpi", type=float, default=110, help="resolution of the PNG (110)")
    ap.add_argument("--mesh", action="store_true", help="draw the cells' edges (a mesh one cell deep)")
    ap.add_argument("--window", nargs=4, type=float, default=None, metavar=("Y0", "Y1", "Z0", "Z1"),
                    help="show only this part of the plane [m]")
    ap.add_argument("--panel", nargs=2, type=float, default=(2.0, 4.5), metavar=("WIDTH", "HEIGHT"),
                    help="size of a panel [inches] (2 4.5)")
    a = ap.parse_args()
    runs = [(a.run, a.cloud)] + [tuple(x) for x in a.also]
    rows = [row(run, cloud, a.times, a.slab) for run, cloud in runs]
    speed_max = max(np.percentile(p[4], 99) for _, panels in rows for p in panels if len(p[4]))
    top = max(p[5] for _, panels in rows for p in panels)
    fig, axes = plt.subplots(len(rows), len(a.times), squeeze=False, sharey=True,
                             figsize=(a.panel[0] * len(a.times) + 1.5, a.panel[1] * len(rows)))
    for r, ((grid, panels), (run, _)) in enumerate(zip(rows, runs)):
        for ax, panel in zip(axes[r], panels):
            circles = draw_panel(ax, grid, run, panel, speed_max, top, mesh=a.mesh, window=a.window)
        label = a.labels[r] if a.labels and r < len(a.labels) else ""
        axes[r][0].set_ylabel(("%s\n" % label if label else "") + "height [m]")
    fig.colorbar(circles, ax=axes.ravel().tolist(), label="sphere speed [m/s]", shrink=0.8)
    out = a.output or os.path.join(a.run, "bed.png")
    fig.savefig(out, dpi=a.dpi, bbox_inches="tight")
    print(out)


if __name__ == "__main__":
    main()
