#!/usr/bin/python3
"""Bubbles and particle flow patterns around the tubes of the tubeBed run.

    tubes.py [CASE] [--from T]      (CASE default: this directory; T: 1.0 s)

The void fraction (written every 0.01 s) is averaged over the bed's depth
on the 5 mm grid of the background cells in the (y, z) plane (tools in
../common/bubbleTools.py); bubbles are its connected regions above 0.8 that
do not reach the freeboard, of at least 4 grid cells (equivalent diameter
11 mm and more).

Bubbles, by zone: below the tube row, in it, above it: count per frame and
mean equivalent diameter (splitting in the row, coalescence above it).
For each tube: how often a bubble arrives at its underside (frequency of
the events "a bubble reaches a grid cell within 5 mm of the tube's lower
half") and the mean size of those bubbles.

Around each tube, in eight 45-degree sectors of the ring R < r < R + 3 d
(d the sphere diameter), time-averaged: solid fraction (of the mesh cells
whose centres lie there, volume-weighted),
spheres' mean speed and mean vertical velocity (from the cloud written every
0.05 s). The signatures of the flow patterns are printed from these numbers
(see README.md). Writes tubes.dat.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../common"))
from bubbleTools import DepthAveragedVoidFraction, entry, find_bubbles  # noqa: E402
from fields import time_names as times  # noqa: E402
from plotBed import tubes as read_tubes  # noqa: E402
from plotCloud import find_file, read_field  # noqa: E402

GRID = 0.005
MIN_CELLS = 4
SECTORS = ["right", "upper right", "top", "upper left", "left", "lower left", "bottom", "lower right"]


def sector_of(dy, dz):
    """Index of the 45-degree sector (0: right, counter-clockwise) of a direction."""
    angle = np.degrees(np.arctan2(dz, dy)) % 360
    return ((angle + 22.5) // 45).astype(int) % 8


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", nargs="?", default=os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--from", dest="start", type=float, default=1.0)
    a = ap.parse_args()
    case = a.case
    grid = DepthAveragedVoidFraction(case, GRID)
    dz, dy = grid.spacing
    z = (np.arange(grid.nz) + 0.5) * dz
    y = grid.y0 + (np.arange(grid.ny) + 0.5) * dy
    Y, Z = np.meshgrid(y, z)
    tubes = read_tubes(case)
    if not tubes:
        sys.exit("tubes.py: no searchableCylinder tubes in %s/system/snappyHexMeshDict" % case)
    d = entry(os.path.join(case, "constant/demProperties"), "diameter")
    row_lo = min(t[1] - t[2] for t in tubes)
    row_hi = max(t[1] + t[2] for t in tubes)

    frames = [t for t in times(case, "alpha.air") if float(t) >= a.start]
    if len(frames) < 2:
        sys.exit("tubes.py: no void fraction written after %g s in %s (run longer)" % (a.start, case))
    duration = float(frames[-1]) - float(frames[0])
    zone_count = {"below": 0, "row": 0, "above": 0}
    zone_D = {"below": [], "row": [], "above": []}
    solid = np.zeros((len(tubes), 8))
    solid_n = np.zeros((len(tubes), 8))
    underside = []      # per tube: the grid cells next to its lower half
    rings = []          # per tube: (sector of each mesh cell, in-ring mask)
    for ty, tz, R in tubes:
        r = np.hypot(Y - ty, Z - tz)
        underside.append((r < R + GRID) & (Z < tz))
        rc = np.hypot(grid.C[:, 1] - ty, grid.C[:, 2] - tz)
        rings.append((sector_of(grid.C[:, 1] - ty, grid.C[:, 2] - tz), (rc > R) & (rc < R + 3 * d)))
    touching = np.zeros((len(frames), len(tubes)), bool)
    arrival_D = [[] for _ in tubes]
    for f, t in enumerate(frames):
        cells = grid.cells(t)
        for i, (sector, ring) in enumerate(rings):
            solid[i] += np.bincount(sector[ring], (1 - cells[ring]) * grid.V[ring], 8)
            solid_n[i] += np.bincount(sector[ring], grid.V[ring], 8)
        eps = grid(t)
        for D, bz, by, mask in find_bubbles(eps, grid.spacing, MIN_CELLS):
            zone = "below" if bz < row_lo else ("above" if bz > row_hi else "row")
            zone_count[zone] += 1
            zone_D[zone].append(D)
            for i in range(len(tubes)):
                if (mask & underside[i]).any():
                    touching[f, i] = True
                    if f == 0 or not touching[f - 1, i]:
                        arrival_D[i].append(D)
    solid /= np.where(solid_n > 0, solid_n, np.nan)

    # spheres in the rings, from the full writes
    speed = np.zeros((len(tubes), 8))
    uz = np.zeros((len(tubes), 8))
    count = np.zeros((len(tubes), 8))
    clouds = [t for t in times(case, "lagrangian/demCloud/positions") if float(t) >= a.start]
    bed_speed = []
    for t in clouds:
        base = os.path.join(case, t, "lagrangian/demCloud")
        pos = read_field(find_file(os.path.join(base, "positions")))[:, :3]
        U = read_field(find_file(os.path.join(base, "U")))
        bed_speed.append(np.linalg.norm(U, axis=1).mean())
        for i, (ty, tz, R) in enumerate(tubes):
            r = np.hypot(pos[:, 1] - ty, pos[:, 2] - tz)
            near = r < R + 3 * d
            s = sector_of(pos[near, 1] - ty, pos[near, 2] - tz)
            speed[i] += np.bincount(s, np.linalg.norm(U[near], axis=1), 8)
            uz[i] += np.bincount(s, U[near, 2], 8)
            count[i] += np.bincount(s, None, 8)
    speed /= np.maximum(count, 1)
    uz /= np.maximum(count, 1)
    occupancy = count / max(len(clouds), 1)

    lines = ["# tubeBed: %d frames of the void fraction from %s to %s s, %d cloud writes"
             % (len(frames), frames[0], frames[-1], len(clouds)),
             "# bubbles (>= %d cells of %g mm, equivalent diameter >= %.1f mm) by zone"
             % (MIN_CELLS, 1e3 * GRID, 1e3 * np.sqrt(4 * MIN_CELLS * dz * dy / np.pi)),
             "zone      bubbles per frame  mean diameter [m]"]
    for zone in ("below", "row", "above"):
        D = zone_D[zone]
        lines.append("%-8s  %17.3f  %17.4f" % (zone, zone_count[zone] / len(frames),
                                                np.mean(D) if D else np.nan))
    lines.append("# bubbles arriving at each tube's underside")
    for i, (ty, tz, R) in enumerate(tubes):
        n = len(arrival_D[i])
        lines.append("tube %d (y %.3f, z %.3f, R %.3f): %d arrivals, %.2f per second, mean diameter %.4f m, "
                     "underside in a bubble %.0f %% of the time"
                     % (i + 1, ty, tz, R, n, n / duration if duration > 0 else np.nan,
                        np.mean(arrival_D[i]) if n else np.nan, 100 * touching[:, i].mean()))
    lines.append("# rings R < r < R + 3 d around each tube, time-averaged (bed mean speed %.3f m/s)"
                 % np.mean(bed_speed) if bed_speed else "# no cloud written after %g s" % a.start)
    lines.append("tube  sector        solid fraction  spheres  speed [m/s]  vertical velocity [m/s]")
    for i in range(len(tubes)):
        for k in range(8):
            lines.append("%4d  %-12s  %14.3f  %7.1f  %11.4f  %23.4f"
                         % (i + 1, SECTORS[k], solid[i, k], occupancy[i, k], speed[i, k], uz[i, k]))
    top, bottom = 2, 6
    mean_speed = np.mean(bed_speed) if bed_speed else np.nan
    lines.append("# pattern signatures (mean over the tubes)")
    lines.append("stagnant cap on top: solid fraction %.3f, speed %.3f m/s (%.0f %% of the bed mean)"
                 % (solid[:, top].mean(), speed[:, top].mean(), 100 * speed[:, top].mean() / mean_speed))
    lines.append("gas pocket under the tube: solid fraction %.3f (top %.3f); underside in a bubble %.0f %% of the time"
                 % (solid[:, bottom].mean(), solid[:, top].mean(), 100 * touching.mean()))
    # the side facing the nearer side wall (outer) and the bed's centre (inner)
    outer = np.array([uz[i, 4 if ty < 0.5 * (grid.y0 + grid.y1) else 0] for i, (ty, _, _) in enumerate(tubes)])
    inner = np.array([uz[i, 0 if ty < 0.5 * (grid.y0 + grid.y1) else 4] for i, (ty, _, _) in enumerate(tubes)])
    lines.append("streams past the sides: vertical velocity on the outer sides %.4f m/s, on the inner sides "
                 "%.4f m/s (top %.4f, bottom %.4f)"
                 % (outer.mean(), inner.mean(), uz[:, top].mean(), uz[:, bottom].mean()))
    row, above = zone_D["row"], zone_D["above"]
    lines.append("coalescence above the row: mean diameter %.4f m above against %.4f m in the row; "
                 "%.3f against %.3f bubbles per frame"
                 % (np.mean(above) if above else np.nan, np.mean(row) if row else np.nan,
                    zone_count["above"] / len(frames), zone_count["row"] / len(frames)))
    text = "\n".join(lines)
    open(os.path.join(case, "tubes.dat"), "w").write(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
