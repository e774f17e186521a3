#!/usr/bin/python3
"""Checks of decomposed runs of the settling box against the serial run.

1. Each processor wrote its own part of the cloud (processor*/<time>/
   lagrangian/demCloud), the parts adding up to all 3000 spheres.
2. Bitwise the same DEM on 2 (simple, 2 DEM threads a rank), 3 (scotch) and
   4 (hierarchical) processors as serially: at every write time, after
   reconstructPar, each sphere's velocity and angular velocity (written with
   17 digits, so equal text means equal bits) is the serial run's, sphere by
   sphere (origId). Its position is the serial one to 1e-12 m: OpenFOAM
   writes positions as barycentric coordinates in each processor's tets, and
   reconstructPar turns them back into points (seen: 1e-17 m).
3. The log's counts are the serial ones at the end (pair and wall contacts,
   largest overlap).
4. The wall loads (postProcessing/wallForces), summed over the processors,
   are the serial loads to 1e-12 of the bed's weight at every step (the sum
   over processors is another order of the same terms).
5. The contact history (the case's <time>/uniform/demContactHistory, all
   processors' springs in one file) holds the serial run's pair and wall
   springs, the same pairs with the same springs to the bit.
6. A restart of the 2-processor write at 0.08 s, put together and decomposed
   anew on 3 processors (scotch), reads the springs and keeps every sphere;
   its kinetic energy after the first step is a serial restart's from the
   same files to 1e-9, and the uninterrupted run's to 1e-4; at the end it is
   no farther from the uninterrupted run than 10 times the serial restart
   is. Not to the bit: a restart's positions come from the written
   barycentric coordinates, and its first force evaluation sees the
   full-step velocity where the continuous run saw the half-step one (as
   any restart); the bed is still settling at 0.08 s, so those round-offs
   grow.
7. The openOutlet case (60 spheres falling through an open floor), its floor
   cut between 2 processors, passes openOutlet's own check: each sphere is
   removed in the very coupling step its centre crosses the outlet (free
   fall), counted per patch over the processors.
8. CFD-DEM: the fluidizedColumn tutorial to 0.45 s (the gas rising through
   the packed bed from 0.2 s) on 2 processors, the column cut in height:
   every coupling step's drag momentum, the gas's loss against the
   particles' gain, balances to 1e-12 summed over the processors and on each
   processor alone, and so does the solid volume; no sphere is
   lost; the bed's pressure drop over the last 0.05 s is the serial run's
   within 2 % (the gas solve is not bitwise across decompositions, so the
   runs part at round-off and agree in their statistics).
9. RIGID across processors: 400 spheres poured into meshFeatures' V-groove
   settle into its crease, which is cut between 2 processors, while its
   frictional walls run as a belt along the crease (a moving wall); about 400
   spheres on the own vertices, edges and face centres of meshFeatures' box
   (features.py), cut through floor vertices whose four faces lie on four
   processors. Every velocity and spin at every write is the serial run's
   bit for bit, the contact counts too, and the wall loads are within 1e-12
   of the largest; each run has more than 100 wall contacts at some step.
10. Bad input of a decomposed run stops with a message naming the problem:
   -parallel without decomposePar (OpenFOAM's own message), a processor
   directory missing, decomposePar's face addressing missing (naming the
   file), and more processes than the decomposition has.
Prints 'PASS ...'/'FAIL ...' per check and a summary line; exit 1 on failure.
"""
import glob
import math
import os
import re
import sys

import numpy as np

work = sys.argv[1]
N, D, RHO, G = 3000, 0.0025, 2500.0, 9.81
WEIGHT = N * RHO * math.pi / 6 * D**3 * G
TIMES = ["0.04", "0.08", "0.12"]
RUNS = ["np2-simple", "np3-scotch", "np4-hierarchical"]
results = []


def check(name, ok, detail):
    results.append(ok)
    print("%s %s: %s" % ("PASS" if ok else "FAIL", name, detail))


def entries(path):
    """The entries of an ASCII list file, one string each (the N( ... ) form)."""
    text = open(path).read()
    m = re.search(r"\n(\d+)\n\(\n", text)
    if not m:
        m2 = re.search(r"\n(\d+)\{([^}]*)\}", text)
        return [m2.group(2)] * int(m2.group(1)) if m2 else []
    n = int(m.group(1))
    return text[m.end():].split("\n")[:n]


def cloud(case, t):
    """{origId: (U text, omega text, position)} of a case's cloud at time t."""
    base = os.path.join(case, t, "lagrangian/demCloud")
    ids = [int(x) for x in entries(os.path.join(base, "origId"))]
    U = entries(os.path.join(base, "U"))
    omega = entries(os.path.join(base, "omega"))
    # (positions: "(x y z) cell" per sphere, the cartesian centres)
    pos = [np.array([float(v) for v in re.findall(r"[-+0-9.eE]+", p)[:3]])
           for p in entries(os.path.join(base, "positions"))]
    return {i: (u, w, x) for i, u, w, x in zip(ids, U, omega, pos)}


def last_counts(log):
    lines = [l for l in open(log) if l.startswith("Time = ")]
    m = re.search(r"contacts (\d+) \+ wall (\d+)\s+max overlap (\S+)", lines[-1])
    return m.groups() if m else None


def wall_loads(case):
    rows = [l.split() for l in open(os.path.join(case, "postProcessing/wallForces/0/wallForces.dat"))
            if not l.startswith("#")]
    return np.array([[float(v) for v in r] for r in rows])


serial = os.path.join(work, "serial")
reference = {t: cloud(serial, t) for t in TIMES}

# 1. each processor's own cloud
# (at 0.04 s, while the spheres fall through every processor's part; at rest
# the bed may lie in one)
for run in RUNS:
    case = os.path.join(work, run)
    parts = {}
    for t in ("0.04", "0.12"):
        parts[t] = []
        for proc in sorted(glob.glob(os.path.join(case, "processor*"))):
            f = os.path.join(proc, t, "lagrangian/demCloud/origId")
            parts[t].append(len(entries(f)) if os.path.isfile(f) else 0)
    check("%s: each processor's cloud" % run,
          all(sum(p) == N for p in parts.values()) and sum(p > 0 for p in parts["0.04"]) >= 2,
          "spheres per processor at 0.04 s: %s, at 0.12 s: %s" % (parts["0.04"], parts["0.12"]))

# 2. the same bits
for run in RUNS:
    case = os.path.join(work, run)
    differ, missing, worst = 0, 0, 0.0
    for t in TIMES:
        got = cloud(case, t)
        for i, (u, w, x) in reference[t].items():
            if i not in got:
                missing += 1
                continue
            gu, gw, gx = got[i]
            differ += (gu != u) + (gw != w)
            worst = max(worst, float(np.abs(gx - x).max()))
    check("%s: the serial run's bits" % run,
          differ == 0 and missing == 0 and worst < 1e-12,
          "%d of %d velocities and spins differ, %d spheres missing, positions within %.1e m (writes %s)"
          % (differ, 2 * N * len(TIMES), missing, worst, " ".join(TIMES)))

# 3. the log's counts
want = last_counts(os.path.join(serial, "log.rigidDemFoam"))
for run in RUNS:
    got = last_counts(os.path.join(work, run, "log.rigidDemFoam"))
    check("%s: the log's counts" % run, got == want,
          "pair, wall contacts and largest overlap %s (serial %s)" % (got, want))

# 4. wall loads
ref_loads = wall_loads(serial)
for run in RUNS:
    loads = wall_loads(os.path.join(work, run))
    ok = loads.shape == ref_loads.shape
    dev = float(np.abs(loads[:, 1:] - ref_loads[:, 1:]).max()) / WEIGHT if ok else float("inf")
    check("%s: wall loads" % run, ok and dev < 1e-12,
          "%d steps, largest difference %.1e of the weight" % (len(loads), dev))


# 5. the contact history
def history(case, t):
    text = open(os.path.join(case, t, "uniform/demContactHistory")).read()

    def lst(name):
        m = re.search(r"\b%s\s+(?:List<\w+>\s+)?(\d+)\s*\((.*?)\)\s*;" % name, text, re.S)
        if not m:
            m = re.search(r"\b%s\s+(\d+)\s*\{([^}]*)\}" % name, text)
            return [m.group(2)] * int(m.group(1)) if m else []
        return re.findall(r"\([^()]*\)|[-+0-9.eE]+", m.group(2))
    ids = lst("pairIds")
    pairs = {(ids[2 * k], ids[2 * k + 1]): s for k, s in enumerate(lst("pairSprings"))}
    walls = sorted(zip(lst("wallIds"), lst("wallNormals"), lst("wallSprings")))
    return pairs, walls


ref_pairs, ref_walls = history(serial, "0.12")
for run in RUNS:
    pairs, walls = history(os.path.join(work, run), "0.12")
    check("%s: contact springs" % run,
          pairs == ref_pairs and walls == ref_walls and len(ref_pairs) > 1000,
          "%d pair and %d wall springs, serial %d and %d, %s"
          % (len(pairs), len(walls), len(ref_pairs), len(ref_walls),
             "equal" if pairs == ref_pairs and walls == ref_walls else "not equal"))

# 6. restart on 3 processors from the 2-processor write
def kinetic_energy(log, t):
    for line in open(log):
        if line.startswith("Time = %s " % t):
            return float(re.search(r"kinetic energy (\S+) J", line).group(1))
    return float("nan")


restart = os.path.join(work, "restart")
log = os.path.join(restart, "log.rigidDemFoam")
ke = {name: kinetic_energy(os.path.join(work, name, "log.rigidDemFoam"), "0.081")
      for name in ("restart", "restartSerial", "serial")}
got = cloud(restart, "0.12")
common = [i for i in reference["0.12"] if i in got]
dist = [float(np.linalg.norm(got[i][2] - reference["0.12"][i][2])) for i in common]
median = float(np.median(dist)) if dist else float("inf")
again = cloud(os.path.join(work, "restartSerial"), "0.12")
dist_serial = [float(np.linalg.norm(again[i][2] - reference["0.12"][i][2])) for i in common if i in again]
median_serial = float(np.median(dist_serial)) if dist_serial else float("inf")
springs = "Read the contact history" in open(log).read()
check("restart 2 -> 3 processors",
      springs and len(got) == N
      and abs(ke["restart"] - ke["restartSerial"]) < 1e-9 * ke["restartSerial"]
      and abs(ke["restart"] - ke["serial"]) < 1e-4 * ke["serial"]
      and median < 10 * median_serial + 1e-6 * D,
      "springs read: %s, %d spheres; kinetic energy after one step %.10e J (serial restart %.10e, "
      "uninterrupted %.10e); at 0.12 s the median distance from the uninterrupted run is %.1e m "
      "(serial restart %.1e m: a bed still settling parts from round-off)"
      % (springs, len(got), ke["restart"], ke["restartSerial"], ke["serial"], median, median_serial))

# 7. the open outlet split between processors: openOutlet's own check (the
# spheres removed in the very step their centre crosses the floor, against
# free fall) on the decomposed run
import subprocess  # noqa: E402
outlet = subprocess.run(
    [sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../openOutlet/check.py"),
     os.path.join(work, "outlet")], capture_output=True, text=True)
lines = [l for l in outlet.stdout.splitlines() if l.startswith(("PASS", "FAIL"))]
check("open outlet on 2 processors", outlet.returncode == 0 and bool(lines),
      "openOutlet's checks on the decomposed run: %s"
      % "; ".join(l[:110] for l in lines) if lines else outlet.stderr[-300:])

# 8. CFD-DEM on 2 processors against the serial run
def gas_lines(case):
    out = []
    for line in open(os.path.join(work, case, "log.rigidDemFoam")):
        if line.startswith("Gas:"):
            drag = float(re.search(r"drag momentum.*?\(relative difference (\S+)\)", line).group(1))
            solid = float(re.search(r"solid volume.*?\(relative difference (\S+),", line).group(1))
            worst = re.search(r"\(on the worst processor (\S+)\)", line)
            out.append((drag, solid, float(worst.group(1)) if worst else float("nan")))
    return out


def pressure_drop(case):
    def series(name):
        f = glob.glob(os.path.join(work, case, "postProcessing", name, "*", "*.dat"))[0]
        return np.array([[float(v) for v in l.split()] for l in open(f) if not l.startswith("#")])
    pin, pout = series("pInlet"), series("pOutlet")
    last = pin[:, 0] > 0.40
    return float(np.mean(pin[last, 1] - pout[last, 1]))


serial_gas, parallel_gas = gas_lines("gasSerial"), gas_lines("gasParallel")
worst_drag = max(d for d, _, _ in parallel_gas) if parallel_gas else float("inf")
worst_solid = max(v for _, v, _ in parallel_gas) if parallel_gas else float("inf")
# (nan, and so a failure, where the log gives no processor's balance)
worst_rank = max((w for _, _, w in parallel_gas), key=lambda w: float("inf") if w != w else w) \
    if parallel_gas else float("inf")
dp_serial, dp_parallel = pressure_drop("gasSerial"), pressure_drop("gasParallel")
remaining = last_counts(os.path.join(work, "gasParallel", "log.rigidDemFoam"))
log_p = open(os.path.join(work, "gasParallel", "log.rigidDemFoam")).read()
# (the spheres handed between the processors, as the log counts them)
moved = sum(int(n) for n in re.findall(r"(\d+) handed over", log_p))
left = re.findall(r"remaining: (\d+)", log_p)
check("CFD-DEM on 2 processors",
      len(parallel_gas) == len(serial_gas) > 0 and worst_drag < 1e-12 and worst_solid < 1e-12
      and worst_rank < 1e-12
      and abs(dp_parallel - dp_serial) < 0.02 * abs(dp_serial) and left == ["2000"]
      and moved > 100,
      "%d coupling steps, %d hand-overs between the processors' parts of the column; drag the gas lost against what the particles received, summed over the "
      "processors: worst relative difference %.1e, on one processor %.1e; solid volume of particles and field %.1e; "
      "pressure drop over 0.40-0.45 s %.2f Pa against %.2f Pa serially (%.2f %%); remaining %s"
      % (len(parallel_gas), moved, worst_drag, worst_rank, worst_solid, dp_parallel, dp_serial,
         100 * (dp_parallel - dp_serial) / dp_serial, left))

# 9. RIGID across processors: spheres on mesh features, the V-groove cut
# along its crease and the box through floor vertices of four processors
for mesh, procs in (("vgroove", 2), ("box", 4)):
    case = os.path.join(work, "features-" + mesh)
    serial_case = case + "-serial"
    times = sorted(t for t in os.listdir(serial_case)
                   if re.fullmatch(r"[0-9.]+", t) and t != "0"
                   and os.path.isdir(os.path.join(serial_case, t, "lagrangian")))
    differ, count, missing = 0, 0, 0
    for t in times:
        ref, got = cloud(serial_case, t), cloud(case, t)
        count += len(ref)
        for i, (u, w, _) in ref.items():
            if i not in got:
                missing += 1
            else:
                differ += (got[i][0] != u) + (got[i][1] != w)
    a_loads, b_loads = wall_loads(serial_case), wall_loads(case)
    scale = max(float(np.abs(a_loads[:, 1:]).max()), 1e-300)
    dev = float(np.abs(a_loads[:, 1:] - b_loads[:, 1:]).max()) / scale \
        if a_loads.shape == b_loads.shape else float("inf")
    counts_a = last_counts(os.path.join(serial_case, "log.rigidDemFoam"))
    counts_b = last_counts(os.path.join(case, "log.rigidDemFoam"))
    most_walls = max(int(n) for n in re.findall(r"\+ wall (\d+)", open(
        os.path.join(serial_case, "log.rigidDemFoam")).read()))
    check("RIGID across processors, %s on %d processors" % (mesh, procs),
          bool(times) and differ == 0 and missing == 0 and count > 0 and dev < 1e-12
          and counts_a == counts_b and most_walls > 100,
          "%d spheres over the writes %s: %d velocities or spins differ, %d missing; wall loads "
          "within %.1e of the largest; up to %d wall contacts; contacts at the end %s (serial %s)"
          % (count, " ".join(times), differ, missing, dev, most_walls, counts_b, counts_a))

# 10. bad input
bad = os.path.join(work, "bad")
for name, pattern in [
        ("notDecomposed", r"processor|[Dd]ecompos"),
        ("missingProcessor", r"\[1\] Cannot find file \"points\""),
        ("noAddressing", r"processor1/constant/polyMesh/faceProcAddressing\" is missing"),
        ("wrongCount", r"processor|[Dd]ecompos|3")]:
    rc = int(open(os.path.join(bad, "rc." + name)).read().strip() or 0)
    text = open(os.path.join(bad, "log." + name)).read()
    fatal = re.search(r"FOAM FATAL (IO )?ERROR.*?(?=\n\n|\Z)", text, re.S)
    msg = " ".join(fatal.group(0).split())[:200] if fatal else ""
    check("bad input: %s" % name, rc != 0 and fatal is not None and bool(re.search(pattern, msg)),
          "exit %d: %s" % (rc, msg or "no FATAL ERROR in the log"))

print("%d of %d checks passed" % (sum(results), len(results)))
sys.exit(0 if all(results) else 1)
