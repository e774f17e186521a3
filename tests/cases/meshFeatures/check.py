"""Checks of the mesh-features test.

    check.py EXACT OFFSET LENGTH    spheres on mesh features (EXACT) against the
                                    same spheres moved LENGTH [m] off (OFFSET)
    check.py --lattice CASE N PITCH a jitter-free lattice run
    check.py --net CASE FLOOR       the safety net (FLOOR open or closed)

For the pair: both runs end, lose no sphere and give up no track; the exact
run's tracks met tet faces they would have run in (the test reaches what it
is for); at every write, every parcel lies in the cell it names; a sphere in
free flight (its exact path at least a radius from every wall) is on that
path, x0 + v0 t + g t^2/2 (the engine's velocity Verlet is exact for a
constant force), to round-off; and every sphere whose motion moves with the
offset (free flight, and resting or sliding on a flat floor away from the
other walls, offset along the floor) is where the offset run's is, to
within the offset. Spheres that meet other walls are counted, not compared:
a bounce's outcome depends on where in a DEM step it starts, so the two runs
part by more than the offset there, whatever the tracking does.
"""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import polyMesh  # noqa: E402
from foamFields import Checks, find_file, internal_field, read_field, time_names  # noqa: E402
from features import floor_faces, on_floor  # noqa: E402

R = 0.5e-3


def log_of(case):
    return open(os.path.join(case, "log.rigidDemFoam")).read()


def tracking(log):
    """(aimed off, gave up, placed) from the log's summary."""
    m = re.search(r"Tracking: (\d+) tracks aimed off a tet face they would have run in, "
                  r"(\d+) gave up \((\d+) placed", log)
    return tuple(int(x) for x in m.groups()) if m else None


def end_state(check, name, case, n):
    log = log_of(case)
    check("%s: ran to the end" % name, "\nEnd\n" in log, "'End' in the log")
    t = tracking(log)
    check("%s: no track gave up" % name, t is not None and t[1] == 0,
          "tracks aimed off %s, gave up %s" % (t[0] if t else "?", t[1] if t else "?"))
    ok = "Particles left through open patches: 0, leaked through walls: 0, remaining: %d" % n in log
    check("%s: no sphere lost" % name, ok, "left 0, leaked 0, remaining %d" % n)
    return t


def cloud(case, time):
    """{origId: (position, host cell)} at a write time."""
    base = os.path.join(case, time, "lagrangian", "demCloud")
    pos = read_field(find_file(os.path.join(base, "positions")))
    ids = read_field(find_file(os.path.join(base, "origId")))[:, 0].astype(int)
    return {i: (p[:3], int(p[3])) for i, p in zip(ids, pos)}


class CellTets:
    """Point-in-cell by the cell's tets: its centre (OpenFOAM's, from
    writeCellCentres) with the triangles of each face fanned from the face's
    vertex mean. Where a face is warped this differs from OpenFOAM's own
    decomposition by the warp, which is the tolerance of the test."""

    def __init__(self, mesh, centres):
        self.mesh = mesh
        self.centres = centres
        self.cell_faces = mesh.cell_faces()
        self.cache = {}

    def tets(self, c):
        """The cell's tets as arrays (a, b, c, d) of (M, 3), and its warp."""
        if c not in self.cache:
            pts = self.mesh.points
            rows, warp = [], 0.0
            for f in self.cell_faces[c]:
                fp = pts[self.mesh.faces[f]]
                fc = fp.mean(axis=0)
                n = np.sum(np.cross(fp - fc, np.roll(fp, -1, axis=0) - fc), axis=0)
                n /= np.linalg.norm(n)
                warp = max(warp, np.max(np.abs((fp - fc) @ n)))
                for k in range(len(fp)):
                    rows.append((self.centres[c], fc, fp[k], fp[(k + 1) % len(fp)]))
            t = np.array(rows)
            self.cache[c] = (t[:, 0], t[:, 1], t[:, 2], t[:, 3], warp)
        return self.cache[c]

    def outside(self, p, c):
        """How far p lies outside cell c [m] (beyond the face planes of the
        nearest of its tets), less the cell's face warp."""
        a, b, cc, d, warp = self.tets(c)
        worst = np.full(len(a), -np.inf)
        for (u, v, w, opposite) in ((b, cc, d, a), (a, cc, d, b), (a, b, d, cc), (a, b, cc, d)):
            n = np.cross(v - u, w - u)
            n /= np.linalg.norm(n, axis=1, keepdims=True)
            n *= -np.sign(np.einsum("ij,ij->i", opposite - u, n))[:, None]
            worst = np.maximum(worst, np.einsum("ij,ij->i", p - u, n))
        return np.nanmin(worst) - warp


def initial(case):
    """Positions and velocities of the positions file, in id order."""
    rows = [list(map(float, line.split()[:7])) for line in open(os.path.join(case, "constant", "demPositions"))
            if line.strip() and not line.startswith("//")]
    a = np.array(rows)
    return a[:, :3], a[:, 4:7]


def gravity(case):
    text = open(os.path.join(case, "constant", "g")).read()
    return np.array([float(v) for v in re.search(r"value\s*\(([^)]*)\)", text).group(1).split()])


def pair(exact, offset, length):
    check = Checks()
    name = os.path.basename(exact).replace("-exact", "")
    kinds = [line.split() for line in open(os.path.join(exact, "constant", "featureKinds"))]
    n = len(kinds)
    t = end_state(check, name + " exact", exact, n)
    end_state(check, name + " offset", offset, n)
    check("%s: the exact run meets tracks inside tet faces" % name, t is not None and t[0] > 0,
          "%s tracks aimed off a tet face" % (t[0] if t else "?"))

    times = time_names(exact, "lagrangian/demCloud/positions")
    x0, v0 = initial(exact)
    g = gravity(exact)
    mesh = polyMesh.Mesh(exact)
    walls = [mesh.faces[f] for f in mesh.wall_faces()]

    name_mesh = name.split("-")[0]
    floor_set = set(floor_faces(mesh, name_mesh))
    side_walls = [mesh.faces[f] for f in mesh.wall_faces() if f not in floor_set]
    floor_kind = np.array([on_floor(k[0]) and k[0] != "crease" for k in kinds])

    # free flight: the exact path clear of the walls, sampled every ms;
    # on the floor: clear of every other wall
    free = np.ones(n, bool)
    floor_only = floor_kind.copy()
    t_end = max(float(tn) for tn in times)
    for s in np.arange(0, t_end + 1e-9, 1e-3):
        p = x0 + v0 * s + 0.5 * g * s * s
        free &= ~polyMesh.near_faces(p, mesh.points, walls, R * 1.02)
        p_floor = x0 + v0 * s
        floor_only &= ~polyMesh.near_faces(p_floor, mesh.points, side_walls, R * 1.02)
    free &= ~floor_kind
    moves_with_offset = free | floor_only

    tets = CellTets(mesh, internal_field(os.path.join(exact, "0", "C"), mesh.n_cells))
    worst_pair = 0.0
    worst_free = 0.0
    worst_cell = -np.inf
    missing = 0
    for tn in times:
        a, b = cloud(exact, tn), cloud(offset, tn)
        missing += len(set(range(n)) ^ set(a)) + len(set(range(n)) ^ set(b))
        s = float(tn)
        for i in range(n):
            if i in a and i in b:
                for p, c in (a[i], b[i]):
                    worst_cell = max(worst_cell, tets.outside(p, c))
                if moves_with_offset[i]:
                    worst_pair = max(worst_pair, np.linalg.norm(a[i][0] - b[i][0]))
                if free[i]:
                    path = x0[i] + v0[i] * s + 0.5 * g * s * s
                    worst_free = max(worst_free, np.linalg.norm(a[i][0] - path))
    check("%s: every sphere written at every time" % name, missing == 0,
          "%d spheres (%s) x %d times, %d missing" % (
              n, ", ".join("%s %d" % (k, sum(1 for kk in kinds if kk[0] == k))
                           for k in sorted({kk[0] for kk in kinds})), len(times), missing))
    check("%s: every parcel in the cell it names" % name, worst_cell <= 1e-12,
          "largest distance outside its cell (by its tets, less face warp) %.3g m" % worst_cell)
    check("%s: free flight on its exact path" % name, free.sum() > 0 and worst_free <= 1e-12,
          "%d spheres in free flight, largest distance from x0 + v0 t + g t^2/2: %.3g m" % (
              free.sum(), worst_free))
    check("%s: exact run = run moved %g m off, to within the offset" % (name, length),
          moves_with_offset.sum() > 0 and worst_pair <= length + 1e-12,
          "largest distance %.3g m over %d spheres in free flight or on the floor (%d others met"
          " other walls) and %d times" % (worst_pair, moves_with_offset.sum(),
                                           n - moves_with_offset.sum(), len(times)))
    check.finish()


def lattice(case, n, pitch):
    check = Checks()
    t = end_state(check, "lattice", case, n)
    check("lattice: its tracks meet tet faces", t is not None and t[0] > 0,
          "%s tracks aimed off a tet face" % (t[0] if t else "?"))
    # the injector's sites, by its own arithmetic (min + d/2, plus i pitch),
    # against the mesh's vertices
    pts = polyMesh.points(os.path.join(case, "constant", "polyMesh"))
    first = 0.00375 + 0.5 * 0.0025
    sites = np.array([[first + i * pitch, first + j * pitch, first + k * pitch]
                      for k in range(19) for j in range(7) for i in range(7)])
    nearest = np.array([np.min(np.linalg.norm(pts - s, axis=1)) for s in sites])
    check("lattice: every centre on a mesh vertex", len(sites) == n and nearest.max() <= 1e-15,
          "%d sites, largest distance to a mesh vertex %.3g m" % (len(sites), nearest.max()))
    check.finish()


def net(case, floor):
    """Two spheres down a column of 20,000 cells of 10 um: the first (150
    m/s) crosses 15,000 faces in the first step, gives up after 10,000 and
    is placed where the engine has it; the second (250 m/s) gives up too,
    with its position below the floor: through the open floor it left,
    through the closed one it leaked (the engine's step lets it pass)."""
    check = Checks()
    log = log_of(case)
    check("net-%s: ran to the end" % floor, "\nEnd\n" in log, "'End' in the log")
    placed = re.search(r"Time = 0.001: the track of particle 0 gave up at \(([^)]*)\) in cell (\d+); "
                       r"placed at its position \(([^)]*)\) in cell (\d+) directly", log)
    ok = placed is not None
    if ok:
        z = float(placed.group(3).split()[2])
        cell = int(placed.group(4))
        # free fall from 0.19 m at 150 m/s for 1 ms; cells of 10 um numbered upwards
        z_exact = 0.19 - 150e-3 - 0.5 * 9.81e-6
        ok = abs(z - z_exact) < 1e-12 and cell == int(z / 1e-5)
    check("net-%s: particle 0 gave up, placed at its free-fall position in its cell" % floor, ok,
          placed.group(0) if placed else "no such warning")
    if floor == "open":
        gone = "beyond patch floor: it left and removed"
        counts = "Particles left through open patches: 2, leaked through walls: 0, remaining: 0"
    else:
        gone = "beyond patch floor: counted as leaked and removed"
        counts = "Particles left through open patches: 0, leaked through walls: 2, remaining: 0"
    outside = re.search(r"Time = 0.001: the track of particle 1 gave up at \([^)]*\) in cell \d+, "
                        r"and its position \([^)]*\) is outside the mesh " + re.escape(gone), log)
    check("net-%s: particle 1 gave up outside the mesh: %s" % (floor, gone), outside is not None,
          outside.group(0) if outside else "no such warning")
    t = tracking(log)
    check("net-%s: the summary counts them" % floor, t is not None and t[1] >= 2 and t[2] >= 1,
          "gave up %s, placed %s" % (t[1] if t else "?", t[2] if t else "?"))
    check("net-%s: every sphere accounted for" % floor, counts in log, counts)
    check.finish()


if __name__ == "__main__":
    if sys.argv[1] == "--lattice":
        lattice(sys.argv[2], int(sys.argv[3]), float(sys.argv[4]))
    elif sys.argv[1] == "--net":
        net(sys.argv[2], sys.argv[3])
    else:
        pair(sys.argv[1], sys.argv[2], float(sys.argv[3]))
