#!/usr/bin/python3
"""Time per step and memory per particle against N, and a log-log chart."""
import argparse
import math
import os
import re
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--peers", required=True)
ap.add_argument("--engine", required=True)
ap.add_argument("--work", required=True)
ap.add_argument("--steps", type=int, default=200)
ap.add_argument("--max", type=int, default=1000000)
args = ap.parse_args()
os.makedirs(args.work, exist_ok=True)
os.chdir(args.work)

rows = []
n = 1000
while n <= args.max:
    data = "data.N%d" % n
    if not os.path.exists(data):
        subprocess.run([sys.executable, os.path.join(args.peers, "gen_lattice.py"), str(n), data],
                       check=True, stdout=subprocess.DEVNULL)
    r = subprocess.run(["/usr/bin/time", "-v", args.engine, data, str(args.steps)],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit(r.stdout + r.stderr)
    seconds = float(re.search(r"^seconds (\S+)", r.stdout, re.M).group(1))
    rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", r.stderr).group(1))
    rows.append((n, seconds / args.steps, n * args.steps / seconds, rss_kb * 1024.0))
    print("N %8d  %.3e s/step  %.3e particle-steps/s  max RSS %.1f MB" % (n, rows[-1][1], rows[-1][2], rss_kb / 1024), flush=True)
    n *= 10
# memory per particle from the two largest runs (removes the fixed part)
(n1, _, _, m1), (n2, _, _, m2) = rows[-2], rows[-1]
per_particle = (m2 - m1) / (n2 - n1)
print("memory per particle: %.0f bytes (from N = %d and %d)" % (per_particle, n1, n2))
with open("scaling.dat", "w") as f:
    f.write("# N  seconds_per_step  particle_steps_per_second  max_rss_bytes\n")
    for row in rows:
        f.write("%d %.6e %.6e %.0f\n" % row)
slope = (math.log(rows[-1][1]) - math.log(rows[0][1])) / (math.log(rows[-1][0]) - math.log(rows[0][0]))
print("log-log slope of time per step against N: %.3f (1 = linear)" % slope)

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
ns = [r[0] for r in rows]
fig, ax = plt.subplots(figsize=(6, 4.5))
ax.loglog(ns, [r[1] for r in rows], "o-", label="rigid-dem, 1 thread")
ax.loglog(ns, [rows[0][1] * x / ns[0] for x in ns], "k--", lw=0.8, label="linear in N")
ax.set_xlabel("particles N")
ax.set_ylabel("wall time per DEM step [s]")
ax.set_title("DEM step time against N (peers' settling case, %d steps)" % args.steps)
ax.legend()
ax.grid(True, which="both", lw=0.3)
fig.tight_layout()
fig.savefig("scaling.png", dpi=120)
print("wrote %s" % os.path.abspath("scaling.png"))
