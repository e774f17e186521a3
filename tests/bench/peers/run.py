#!/usr/bin/python3
"""Run the controlled settling case with LAMMPS, LIGGGHTS and our engine.

Cases (shared/peers/README.md): N = 10,000 spheres settling for 10,000 steps
(ours also with the box meshed as 19,845 faces, against LIGGGHTS's STL walls),
then the dense continuation (the settled state written by LAMMPS, 2,000
steps; every engine starts from the same data file). Times are the engines'
own loop times (set-up excluded). The engines take turns, round after round
(--repeats rounds), so that a machine whose speed drifts (a shared virtual
machine's can swing by half within minutes) slows them alike; the ratios are
of the best of each engine's runs (the run least slowed by others), with the
medians beside, and the median of the ratios within each round. Prints
particle-steps per second and ratios, and the final statistics of the
settling run side by side: particle-particle contacts, mean overlap / d,
kinetic energy; ours must agree with LAMMPS within a few per cent. Then the
share of the step that wall contact takes: ours from its own pass timers (the
wall pass and the listing of the faces near each particle at the neighbour
builds), for the box of 5 faces and of 19,845; LIGGGHTS's "Other" share, where
its wall fixes run together with its integration and gravity, for flat and STL
walls. Last, the thread scaling: one thread and the most threads asked for
take turns on short dense runs (500 steps, --scaling-rounds rounds, default
10), so that each pair of runs is seconds apart; it prints the ratio of the
best runs and the median and quartiles of each round's ratio. Each round also
runs as many one-thread copies side by side as the most threads: what they do
together over what one does alone is the most that this machine gives that
many threads at that moment (no code shares less), and our threads' ratio is
printed against it too, with our threads' time waiting for each other in
the pair pass (dem-settle counts it). Last, the engine's speed targets as
this run measured them (dense 1e4: one thread at 2 times LAMMPS by the best
runs and by the median of each round's ratio; two threads at 1.8 times one by
the median of the scaling rounds), met or not, beside the machine's ceiling
of the same rounds.
"""
import argparse
import hashlib
import os
import re
import shutil
import statistics
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--peers", required=True)
ap.add_argument("--engine", required=True)
ap.add_argument("--work", required=True)
ap.add_argument("--repeats", type=int, help="rounds (default 3; 1 with --quick)")
ap.add_argument("--quick", action="store_true", help="skip LIGGGHTS; one round unless --repeats")
ap.add_argument("--threads", default="1,2")
ap.add_argument("--scaling-rounds", type=int, default=10,
                help="rounds of the thread-scaling runs (one thread, then the most, on 500 dense steps)")
args = ap.parse_args()
repeats = args.repeats or (1 if args.quick else 3)

os.makedirs(args.work, exist_ok=True)
for f in os.listdir(args.peers):
    shutil.copy(os.path.join(args.peers, f), args.work)
os.chdir(args.work)
N, NSTEPS, NDENSE = 10000, 10000, 2000


def run(cmd, log=None):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(cmd), r.stdout[-3000:]))
    return open(log).read() if log else r.stdout


subprocess.run([sys.executable, "gen_lattice.py", str(N), "data.N10k"], check=True, stdout=subprocess.DEVNULL)
md5 = hashlib.md5(open("data.N10k", "rb").read()).hexdigest()
if md5 != "e1b18cb35dfdc764c5bf4947be119ecf":
    sys.exit("data.N10k has md5 %s, not the reference" % md5)
subprocess.run([sys.executable, "gen_box_stl.py", "0.02", "0.058875", "box_N10k.stl"], check=True, stdout=subprocess.DEVNULL)


def other_share(log):
    """The "Other" share [%] of the first run of a LIGGGHTS log: its fixes (walls, integration, gravity)."""
    return float(re.search(r"Other time \(%\) = \S+ \((\S+)\)", log).group(1))


def loop_time(log):
    """The first 'Loop time' of a LAMMPS/LIGGGHTS log: the timed run."""
    return float(re.search(r"Loop time of (\S+) on", log).group(1))


def last_thermo(log, columns):
    """Values of the last thermo line that has `columns` fields."""
    rows = [l.split() for l in log.splitlines() if re.match(r"^\s*\d+\s+\d+\s", l)]
    rows = [r for r in rows if len(r) == columns]
    return [float(x) for x in rows[-1]]


def lammps(data, steps):
    log = run(["lmp", "-in", "in.settle.lammps", "-var", "datafile", data, "-var", "nsteps", str(steps),
               "-log", "log.lammps", "-screen", "none"], "log.lammps")
    step, atoms, ke, rke, zmax, npp, maxov, meanov = last_thermo(log, 8)
    return loop_time(log), {"contacts": npp, "mean_overlap": meanov, "kinetic": ke, "rotational": rke}


def liggghts(data, steps, walls):
    log = run(["liggghts", "-in", "in.settle.liggghts", "-var", "datafile", data, "-var", "nsteps", str(steps),
               "-var", "walls", walls, "-var", "diag", "0", "-var", "stl", "box_N10k.stl",
               "-log", "log.liggghts", "-screen", "/dev/null"], "log.liggghts")
    step, atoms, ke, rke, zmax, npp = last_thermo(log, 6)
    return loop_time(log), {"contacts": npp, "kinetic": ke, "rotational": rke, "wall_share": other_share(log)}


def ours(data, steps, threads, faces_per_side=1):
    out = run([args.engine, data, str(steps), "--threads", str(threads), "--faces-per-side", str(faces_per_side)])
    v = dict(l.split()[:2] for l in out.splitlines() if len(l.split()) >= 2)
    passes = [l.split()[1:] for l in out.splitlines() if l.startswith("pass_seconds")][0]
    t = dict(zip(passes[::2], map(float, passes[1::2])))
    waits = [l.split()[1:] for l in out.splitlines() if l.startswith("thread_waits_seconds")][0]
    w = dict(zip(waits[::2], map(float, waits[1::2])))
    # wall_listing is a part of neighbour
    share = 100 * (t["walls"] + t["wall_listing"]) / (t["neighbour"] + t["pairs"] + t["walls"] + t["integration"])
    return float(v["seconds"]), {"contacts": float(v["pair_contacts"]), "mean_overlap": float(v["mean_overlap_fraction"]),
                                 "kinetic": float(v["kinetic_energy"]), "rotational": float(v["rotational_energy"]),
                                 "wall_share": share,
                                 # the threads' waiting in the pair pass, as a share of their time in the loop
                                 "waits": [100 * w[k] / (threads * float(v["seconds"])) for k in ("first_round", "closing")]}


# the ceiling above which a round's cores count as alike (see the scaling)
EVEN_CEILING = 1.9

def ours_side_by_side(data, steps, copies):
    """Loop times of `copies` one-thread runs started together."""
    cmd = [args.engine, data, str(steps), "--threads", "1"]
    procs = [subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
             for _ in range(copies)]
    times = []
    for p in procs:
        out, _ = p.communicate()
        if p.returncode != 0:
            sys.exit("failed: %s\n%s" % (" ".join(cmd), out[-3000:]))
        v = dict(l.split()[:2] for l in out.splitlines() if len(l.split()) >= 2)
        times.append(float(v["seconds"]))
    return times


def summary(results):
    """Best and median time of one engine's runs, and the statistics of its last (the wall share: median)."""
    stats = dict(results[-1][1])
    if "wall_share" in stats:
        stats["wall_share"] = statistics.median(r[1]["wall_share"] for r in results)
    times = [r[0] for r in results]
    return min(times), statistics.median(times), stats


engines = [("LAMMPS 2021 gran/hooke/history", lambda d, s: lammps(d, s))]
if not args.quick:
    engines += [("LIGGGHTS 3.8 flat walls", lambda d, s: liggghts(d, s, "primitive")),
                ("LIGGGHTS 3.8 STL walls", lambda d, s: liggghts(d, s, "mesh"))]
for t in args.threads.split(","):
    engines.append(("ours, %s thread%s" % (t, "s" if t != "1" else ""), lambda d, s, t=int(t): ours(d, s, t)))
# the box meshed finely (5 x 63 x 63 = 19,845 quads) instead of 5 faces: the cost of RIGID on a fine mesh
engines.append(("ours, 1 thread, 19845-face box", lambda d, s: ours(d, s, 1, 63)))

# the dense state: LAMMPS's settled configuration, the same file for everyone
run(["lmp", "-in", "in.writedense.lammps", "-var", "datafile", "data.N10k", "-var", "nsteps", str(NSTEPS),
     "-log", "log.writedense", "-screen", "none"])

# round after round, every engine in turn: settle, then dense
runs = {name: ([], []) for name, _ in engines}
for r in range(repeats):
    for name, fn in engines:
        runs[name][0].append(fn("data.N10k", NSTEPS))
        runs[name][1].append(fn("dense.N10k.data", NDENSE))
        print("round %d/%d %-32s settle %.3e  dense %.3e particle-steps/s" % (
            r + 1, repeats, name, N * NSTEPS / runs[name][0][-1][0], N * NDENSE / runs[name][1][-1][0]), flush=True)

table = []
for name, _ in engines:
    best_settle, median_settle, stats = summary(runs[name][0])
    best_dense, median_dense, dense_stats = summary(runs[name][1])
    stats["dense_wall_share"] = dense_stats.get("wall_share")
    table.append((name, N * NSTEPS / best_settle, N * NDENSE / best_dense, stats,
                  N * NSTEPS / median_settle, N * NDENSE / median_dense))

print("\nparticle-steps per second (serial unless stated; best of %d rounds, the median in brackets;"
      " this machine, this run)" % repeats)
print("%-32s %22s %22s %10s %10s" % ("engine", "settle 10k", "dense 2k", "vs LAMMPS", "(dense)"))
ref = table[0]
for name, s, d, _, sm, dm in table:
    print("%-32s %10.3e (%9.3e) %10.3e (%9.3e) %9.2fx %9.2fx" % (name, s, sm, d, dm, s / ref[1], d / ref[2]))
print("%-32s %45s %9s %9s" % ("(ratios of the medians)", "", "", ""))
for name, _, _, _, sm, dm in table[1:]:
    print("%-32s %45s %9.2fx %9.2fx" % (name, "", sm / ref[4], dm / ref[5]))
# each round's ratio, of runs minutes apart: the least touched by a drift
# of the machine's speed over the whole run
lam_runs = runs[table[0][0]]
ours_per_round_dense = None  # ours on one thread, dense (for the targets)
print("%-32s %45s %9s %9s" % ("(median of each round's ratio)", "", "", ""))
for name, _ in engines[1:]:
    per_round = [statistics.median(l[0] / o[0] for l, o in zip(lam_runs[k], runs[name][k])) for k in (0, 1)]
    print("%-32s %45s %9.2fx %9.2fx" % (name, "", per_round[0], per_round[1]))
    if name == "ours, 1 thread":
        ours_per_round_dense = per_round[1]
ours_rows = [r for r in table if r[0].startswith("ours") and "face box" not in r[0]]
if len(ours_rows) >= 2:
    print("ours: %s vs 1 thread: settle %.2fx, dense %.2fx (best); %.2fx, %.2fx (medians)" % (
        ours_rows[1][0].split(", ")[1], ours_rows[1][1] / ours_rows[0][1], ours_rows[1][2] / ours_rows[0][2],
        ours_rows[1][4] / ours_rows[0][4], ours_rows[1][5] / ours_rows[0][5]))

print("\nfinal state of the settling run (statistics must agree)")
print("%-32s %10s %14s %14s %14s" % ("engine", "contacts", "mean overlap/d", "kinetic [J]", "rotational [J]"))
for name, _, _, st, _, _ in table:
    print("%-32s %10.0f %14s %14.4e %14.4e" % (name, st["contacts"],
          "%.4e" % st["mean_overlap"] if "mean_overlap" in st else "-", st["kinetic"], st["rotational"]))
lam, our = ref[3], ours_rows[0][3]
for key in ("contacts", "mean_overlap", "kinetic"):
    print("ours vs LAMMPS %-13s %+.2f %%" % (key, 100 * (our[key] - lam[key]) / lam[key]))

print("\nshare of the step in wall contact [%%] (median of %d rounds)" % repeats)
print("%-32s %10s %10s" % ("engine", "settle", "dense"))
for name, _, _, st, _, _ in table:
    if st.get("wall_share") is not None and ("face box" in name or name.startswith("LIGGGHTS") or name == "ours, 1 thread"):
        label = name + (" (Other)" if name.startswith("LIGGGHTS") else ", 5-face box" if name == "ours, 1 thread" else "")
        print("%-32s %10.1f %10.1f" % (label, st["wall_share"], st["dense_wall_share"]))

# thread scaling: runs seconds apart, one thread then the most, round after round
threads = [int(t) for t in args.threads.split(",")]
ratios, ceilings = [], []
if 1 in threads and max(threads) > 1 and args.scaling_rounds > 0:
    steps, most = NDENSE // 4, max(threads)
    turns, ceilings, waits = [], [], []
    for _ in range(args.scaling_rounds):
        one = ours("dense.N10k.data", steps, 1)[0]
        many, many_stats = ours("dense.N10k.data", steps, most)
        turns.append((one, many))
        waits.append(many_stats["waits"])
        # the machine's ceiling this round: the copies' work together over one's alone
        ceilings.append(sum(one / t for t in ours_side_by_side("dense.N10k.data", steps, most)))

    def spread(xs):
        xs = sorted(xs)
        q = statistics.quantiles(xs, n=4) if len(xs) > 1 else xs * 3
        return "median %.2fx, quartiles %.2fx-%.2fx" % (statistics.median(xs), q[0], q[-1])

    ratios = [one / many for one, many in turns]
    print("\nthread scaling, dense %d steps, %d rounds: %d threads vs 1 thread" % (steps, len(turns), most))
    print("  best runs %.2fx (%.3e vs %.3e particle-steps/s); each round's ratio: %s" % (
        min(t for t, _ in turns) / min(t for _, t in turns), N * steps / min(t for _, t in turns),
        N * steps / min(t for t, _ in turns), spread(ratios)))
    print("  this machine's ceiling, %d one-thread runs side by side against one alone: %s" % (most, spread(ceilings)))
    print("  our %d threads' ratio over the ceiling of the same round: %s" % (
        most, spread(r / c for r, c in zip(ratios, ceilings)).replace("x", "")))
    # rounds in which the machine ran two copies at nearly twice one (its two
    # cores alike): on this project's shared machines one of two busy cores
    # at times ran 15-35 % slower than the other, which no split of the work
    # can make up, so the scaling is given apart for the rounds without it
    even = [r for r, c in zip(ratios, ceilings) if c >= EVEN_CEILING]
    if even:
        print("  rounds with a ceiling of %.1fx or more (%d of %d): %s" % (
            EVEN_CEILING, len(even), len(ratios), spread(even)))
    else:
        print("  no round with a ceiling of %.1fx or more" % EVEN_CEILING)
    # where a round's threads lost their time: waiting (one thread held up,
    # by its share of the work or by the machine) or in longer work
    print("  our %d threads' time waiting for each other in the pair pass, of their time: %s"
          " (first round %.1f %%, closing %.1f %%)" % (
              most, spread(a + b for a, b in waits).replace("x", " %"),
              statistics.median(a for a, _ in waits), statistics.median(b for _, b in waits)))
    cut = statistics.median(ratios)
    slow = [a + b for r, (a, b) in zip(ratios, waits) if r < cut]
    fast = [a + b for r, (a, b) in zip(ratios, waits) if r >= cut]
    if len(ratios) >= 4 and slow and fast:
        print("    in the rounds below the median ratio %.1f %%, in the others %.1f %% (medians)" % (
            statistics.median(slow), statistics.median(fast)))

# the engine's speed targets, as this run measured them, beside the
# machine's ceiling in the same rounds
print("\nspeed targets, this run (dense 1e4):")
if ours_per_round_dense is not None:
    one_vs_lammps = ours_rows[0][2] / ref[2]
    print("  one thread: %.2fx LAMMPS by the best runs, %.2fx by the median of each round's ratio"
          " (target 2x): %s" % (one_vs_lammps, ours_per_round_dense,
                                "met" if min(one_vs_lammps, ours_per_round_dense) >= 2.0 else "not met"))
if ratios and max(threads) == 2:
    scaling = statistics.median(ratios)
    print("  two threads: %.2fx one thread by the median of the scaling rounds (target 1.8x): %s;"
          " in the same rounds two one-thread runs side by side got %.2fx one alone (the machine's ceiling)" % (
              scaling, "met" if scaling >= 1.8 else "not met", statistics.median(ceilings)))
