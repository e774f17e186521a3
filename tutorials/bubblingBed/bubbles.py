#!/usr/bin/python3
"""Bubbles, solid fraction, pressure drop and bed expansion of bubbling-bed runs.

    bubbles.py RUN [RUN ...]      (run directories made by Allrun)

For each run (the bed at rest until the gas is switched on at 0.3 s, then
fluidized from 0.4 s, statistics from 1.0 s on):
- the settled bed at 0.3 s: its mean void fraction eps_0 (cell layers inside
  the bed) and height H_0; the Ergun minimum fluidization velocity U_mf of a
  bed at eps_0;
- bubbles in the void fraction written every 0.01 s: connected regions of
  cells with void fraction above 0.8 (faces shared), not connected to the top
  layer (the freeboard), of at least 4 cells in 2D and 8 cells in 3D;
  equivalent diameter (of the circle in 2D, the sphere in 3D with the same
  area or volume) and height of the centroid above the distributor; rise
  velocity by matching each bubble with the nearest one above it a frame later;
- the time-averaged solid fraction against height, the mean pressure drop
  bottom to top and its fluctuation, the mean bed height (95 % of the
  spheres below it, at each full write) and the expansion H/H_0.
Writes bubbles.dat and bubbles.png (mean bubble diameter against height for
each run and the Darton et al. (1977) correlation
D_b = 0.54 (U - U_mf)^0.4 (h + 4 sqrt(A_0))^0.8 g^-0.2 with A_0 = 5e-4 m^2).
"""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../common"))
from bubbleTools import THRESHOLD, StructuredVoidFraction, entry, find_bubbles  # noqa: E402
from fields import pressure_drop, time_names as times  # noqa: E402
from plotCloud import find_file, read_field  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MIN_CELLS = {2: 4, 3: 8}
T_SETTLED = 0.3         # [s] end of settling: the gas switches on
T_STATISTICS = 1.0      # [s] averages from here on
A0 = 5e-4               # [m^2] catchment area per orifice in Darton's correlation
G = 9.81


class Run:
    def __init__(self, path):
        self.path = path
        self.name = os.path.basename(os.path.normpath(path))
        self.void_fraction = StructuredVoidFraction(path)
        g = self.void_fraction
        self.n, self.height = g.n, g.height
        self.dim = 2 if self.n[0] == 1 else 3
        self.depth, self.width = g.x1 - g.x0, g.y1 - g.y0
        self.dz = self.height / self.n[2]
        self.z = (np.arange(self.n[2]) + 0.5) * self.dz
        dem = os.path.join(path, "constant/demProperties")
        self.d, self.rho_p = entry(dem, "diameter"), entry(dem, "density")
        tp = os.path.join(path, "constant/transportProperties")
        self.rho, self.nu = entry(tp, "rho.air"), entry(tp, "nu")
        m = re.search(r"\(\s*1e3\s+\(0 0 ([\d.]+)\)\s*\)", open(os.path.join(path, "0/U.air")).read())
        self.U = float(m.group(1))

    def particle_heights(self, time):
        pos = read_field(find_file(os.path.join(self.path, time, "lagrangian/demCloud/positions")))
        return pos[:, 2]

    def settled_bed(self):
        """Mean void fraction and height of the bed at rest, and U_mf (Ergun)."""
        t = min(times(self.path, "lagrangian/demCloud/positions"), key=lambda s: abs(float(s) - T_SETTLED))
        self.H0 = np.percentile(self.particle_heights(t), 95)
        layers = self.void_fraction(t).mean(axis=(1, 2))
        inside = (self.z > 2 * self.dz) & (self.z < 0.8 * self.H0)
        self.eps0 = layers[inside].mean()
        e, mu = self.eps0, self.rho * self.nu
        a = 1.75 * self.rho * (1 - e) / (e**3 * self.d)
        b = 150 * mu * (1 - e)**2 / (e**3 * self.d**2)
        c = (1 - e) * (self.rho_p - self.rho) * G
        self.Umf = (-b + np.sqrt(b * b + 4 * a * c)) / (2 * a)

    def bubbles(self, eps):
        """(equivalent diameter [m], centroid height [m], centroid y [m]) of each
        bubble; a 2D bed is one cell deep, so its grid is (height, width)."""
        if self.dim == 2:
            eps, spacing = eps[:, :, 0], (self.dz, self.width / self.n[1])
        else:
            spacing = (self.dz, self.width / self.n[1], self.depth / self.n[0])
        return [b[:3] for b in find_bubbles(eps, spacing, MIN_CELLS[self.dim])]

    def analyse(self):
        self.settled_bed()
        frames = [t for t in times(self.path, "alpha.air") if float(t) >= T_STATISTICS]
        self.frames = len(frames)
        if self.frames < 2:
            return False        # too short for statistics
        self.found, rises, solid = [], [], []
        previous = None
        for t in frames:
            eps = self.void_fraction(t)
            solid.append(1 - eps.mean(axis=(1, 2)))
            now = self.bubbles(eps)
            self.found += now
            if previous is not None:
                rises += self.match(previous[1], now, float(t) - previous[0])
            previous = (float(t), now)
        self.found = np.array(self.found).reshape(-1, 3)
        self.rises = np.array(rises).reshape(-1, 2)
        self.solid = np.mean(solid, axis=0)
        full = [t for t in times(self.path, "lagrangian/demCloud/positions") if float(t) >= T_STATISTICS]
        self.H = np.mean([np.percentile(self.particle_heights(t), 95) for t in full]) if full else np.nan
        self.pressure()
        return True

    @staticmethod
    def match(before, after, dt):
        """(height, rise velocity) of bubbles found again one frame later: the
        nearest bubble whose centroid moved up by less than a diameter and
        sideways by less than half a diameter."""
        out = []
        for D, z, y in before:
            best = None
            for D2, z2, y2 in after:
                if 0 < z2 - z < D and abs(y2 - y) < 0.5 * D:
                    if best is None or z2 - z < best:
                        best = z2 - z
            if best is not None:
                out.append((z, best / dt))
        return out

    def pressure(self):
        t, dp = pressure_drop(self.path, "pBottom", "pTop", self.rho)
        dp = dp[t >= T_STATISTICS]
        self.dp, self.dp_std = dp.mean(), dp.std()
        n_spheres = len(self.particle_heights(times(self.path, "lagrangian/demCloud/positions")[0]))
        self.weight = n_spheres * np.pi / 6 * self.d**3 * (self.rho_p - self.rho) * G \
            / (self.depth * self.width)

    def darton(self, h):
        return 0.54 * (self.U - self.Umf) ** 0.4 * (h + 4 * np.sqrt(A0)) ** 0.8 * G ** -0.2

    def profile(self, bins):
        """Mean bubble diameter, count and rise velocity in height bins."""
        D, z = self.found[:, 0], self.found[:, 1]
        rows = []
        for lo, hi in zip(bins[:-1], bins[1:]):
            inside = (z >= lo) & (z < hi)
            rising = (self.rises[:, 0] >= lo) & (self.rises[:, 0] < hi)
            if inside.sum() >= 3:
                rows.append((0.5 * (lo + hi), D[inside].mean(), inside.sum(),
                             self.rises[rising, 1].mean() if rising.any() else np.nan))
        return np.array(rows).reshape(-1, 4)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    runs = [Run(p) for p in sys.argv[1:]]
    lines = ["# bubbling beds: bubbles from the void fraction (> %g), statistics from %g s"
             % (THRESHOLD, T_STATISTICS)]
    fig, (ax, axs) = plt.subplots(1, 2, figsize=(11, 5))
    analysed = []
    for r in runs:
        if not r.analyse():
            lines += ["", "%s: %dD, U = %g m/s: settled bed void fraction %.4f, height %.4f m, Ergun U_mf %.3f m/s;"
                      % (r.name, r.dim, r.U, r.eps0, r.H0, r.Umf),
                      "  no statistics: it ends before %g s (run it longer: ./Allrun study)" % T_STATISTICS]
            continue
        analysed.append(r)
        bins = np.arange(0, r.height, 0.01)
        prof = r.profile(bins)
        darton = r.darton(prof[:, 0]) if len(prof) else np.array([])
        deviation = np.mean(np.abs(prof[:, 1] / darton - 1)) if len(prof) else np.nan
        r.deviation = deviation
        lines += [
            "",
            "%s: %dD, U = %g m/s, %d frames from %g s" % (r.name, r.dim, r.U, r.frames, T_STATISTICS),
            "  settled bed: void fraction %.4f, height %.4f m; Ergun U_mf %.3f m/s; U - U_mf %.3f m/s"
            % (r.eps0, r.H0, r.Umf, r.U - r.Umf),
            "  pressure drop %.1f Pa (std %.1f) against the bed weight per area %.1f Pa (%+.2f %%)"
            % (r.dp, r.dp_std, r.weight, 100 * (r.dp / r.weight - 1)),
            "  mean bed height %.4f m, expansion H/H_0 %.3f" % (r.H, r.H / r.H0),
            "  bubbles %d (%.2f per frame); mean diameter against Darton: mean |D/D_Darton - 1| = %.3f"
            % (len(r.found), len(r.found) / r.frames, deviation),
            "  height [m]  mean D [m]  count  rise velocity [m/s]  Darton D [m]",
        ]
        for (h, D, count, rise), dd in zip(prof, darton):
            lines.append("  %9.3f  %10.4f  %5d  %19.3f  %12.4f" % (h, D, count, rise, dd))
        style = "o-" if r.dim == 3 else "s--"
        line, = ax.plot(prof[:, 0], prof[:, 1], style, label="%s (%dD)" % (r.name, r.dim))
        h = np.linspace(0, max(r.H, 0.01), 50)
        ax.plot(h, r.darton(h), ":", color=line.get_color(),
                label="Darton, U - U_mf = %.2f m/s" % (r.U - r.Umf))
        axs.plot(r.solid, r.z, "-" if r.dim == 3 else "--", color=line.get_color(), label=r.name)
    by_dim = {d: [r.deviation for r in analysed if r.dim == d] for d in (2, 3)}
    if by_dim[2] and by_dim[3]:
        lines += ["", "closer to Darton: %s (mean |D/D_Darton - 1| 2D %.3f, 3D %.3f)"
                  % ("3D" if np.mean(by_dim[3]) < np.mean(by_dim[2]) else "2D",
                     np.mean(by_dim[2]), np.mean(by_dim[3]))]
    ax.set_xlabel("height above the distributor h [m]")
    ax.set_ylabel("mean bubble diameter D_b [m]")
    ax.set_title("bubble size against height")
    ax.legend(fontsize=7)
    axs.set_xlabel("time-averaged solid fraction [-]")
    axs.set_ylabel("height [m]")
    if analysed:
        axs.set_ylim(0, 1.6 * max(r.H for r in analysed))
    axs.set_title("solid fraction profile")
    axs.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig("bubbles.png", dpi=120)
    text = "\n".join(lines)
    open("bubbles.dat", "w").write(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
