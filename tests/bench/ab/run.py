#!/usr/bin/python3
"""Two dem-settle binaries taking turns on the same run; see Allrun."""
import argparse
import os
import statistics
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("a", help="the binary to compare against")
ap.add_argument("b", help="the binary compared")
ap.add_argument("--work", required=True, help="folder with the peers' data files")
ap.add_argument("--rounds", type=int, default=40)
ap.add_argument("--steps", type=int, default=400)
ap.add_argument("--threads", type=int, default=2)
ap.add_argument("--data", choices=["dense", "settle"], default="dense")
ap.add_argument("--hertz", metavar="E", help="Hertz-Mindlin with Young's modulus E [Pa] (dem-settle --hertz)")
args = ap.parse_args()

data = os.path.join(args.work, "dense.N10k.data" if args.data == "dense" else "data.N10k")
if not os.path.isfile(data):
    sys.exit("ab: no %s: run tests/bench/peers/Allrun once to write the peers' data" % data)
if args.rounds < 2:
    sys.exit("ab: --rounds must be at least 2")
for binary in (args.a, args.b):
    if not (os.path.isfile(binary) and os.access(binary, os.X_OK)):
        sys.exit("ab: %s is not an executable dem-settle (build one with cargo build --release -p dem-bench)" % binary)


def seconds(binary):
    """The run loop's time of one run (set-up excluded), and its state hash."""
    law = ["--hertz", args.hertz] if args.hertz else []
    out = subprocess.run([binary, data, str(args.steps), "--threads", str(args.threads)] + law,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if out.returncode != 0:
        sys.exit("ab: %s failed:\n%s" % (binary, out.stdout[-2000:]))
    v = dict(l.split()[:2] for l in out.stdout.splitlines() if len(l.split()) >= 2)
    return float(v["seconds"]), v.get("state_hash")


turns = []
for _ in range(args.rounds):
    turns.append((seconds(args.a), seconds(args.b)))
ratios = sorted(b[0] / a[0] for a, b in turns)
q = statistics.quantiles(ratios, n=4)
same = all(a[1] == b[1] for a, b in turns)
print("%s%s %d steps, %d threads, %d rounds: B/A median %.3f, quartiles %.3f-%.3f; best A %.4f s, B %.4f s; "
      "state hashes %s" % (args.data, " (Hertz-Mindlin, E %s Pa)" % args.hertz if args.hertz else "", args.steps, args.threads, len(turns), statistics.median(ratios), q[0], q[2],
                           min(a[0] for a, _ in turns), min(b[0] for _, b in turns),
                           "the same" if same else "DIFFER"))
