#!/usr/bin/python3
"""An animation of a bed run: plotBed.py's panel (the void fraction, the
spheres coloured by speed, the walls) at each written time, as a GIF.

    animateBed.py RUN [--from T0] [--to T1] [--fps FPS] [--output FILE.gif]
                  [--dpi DPI] [--width INCHES] [--cloud NAME]

The frames are the time directories of RUN that hold both alpha.air and the
cloud, from T0 to T1 (default: all). The speed scale (0 to the 99th
percentile of the speeds of all frames together) and the height shown (the
highest bed, as plotBed.py crops it) are the same in every frame. Written with matplotlib's
PillowWriter (Debian: python3-matplotlib, which brings python3-pil); the
size of the GIF goes with the number of frames and the square of DPI.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fields import time_names  # noqa: E402
from plotBed import draw_panel, row  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.animation import PillowWriter  # noqa: E402
from matplotlib.cm import ScalarMappable  # noqa: E402
from matplotlib.colors import Normalize  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--from", dest="start", type=float, default=0.0)
    ap.add_argument("--to", dest="end", type=float, default=np.inf)
    ap.add_argument("--fps", type=float, default=10)
    ap.add_argument("--output", default=None)
    ap.add_argument("--dpi", type=float, default=80)
    ap.add_argument("--width", type=float, default=3.0, help="width of a frame [inches] (3)")
    ap.add_argument("--cloud", default="demCloud")
    a = ap.parse_args()
    cloud = os.path.join("lagrangian", a.cloud, "positions")
    times = [t for t in time_names(a.run, "alpha.air")
             if a.start <= float(t) <= a.end and t in set(time_names(a.run, cloud))]
    if not times:
        sys.exit("animateBed.py: no time of %s between %g and %g s holds alpha.air and %s"
                 % (a.run, a.start, a.end, a.cloud))
    grid, panels = row(a.run, a.cloud, times, None)
    speed_max = np.percentile(np.concatenate([p[4] for p in panels]), 99)
    top = max(p[5] for p in panels)
    shown = min(grid.height, 1.4 * top + 0.02)
    aspect = shown / (grid.y1 - grid.y0)
    fig = plt.figure(figsize=(a.width, 0.75 * a.width * aspect + 0.5))
    ax = fig.add_axes([0.04, 0.02, 0.72, 0.9])
    cax = fig.add_axes([0.8, 0.15, 0.05, 0.6])
    bar = fig.colorbar(ScalarMappable(Normalize(0, speed_max), "plasma"), cax=cax)
    bar.set_label("sphere speed [m/s]", fontsize=8)
    cax.tick_params(labelsize=7)
    out = a.output or os.path.join(a.run, "bed.gif")
    writer = PillowWriter(fps=a.fps)
    with writer.saving(fig, out, a.dpi):
        for panel in panels:
            ax.clear()
            draw_panel(ax, grid, a.run, panel, speed_max, top)
            ax.set_yticks([])
            writer.grab_frame()
    print("%s (%d frames, %.0f kB)" % (out, len(panels), os.path.getsize(out) / 1e3))


if __name__ == "__main__":
    main()
