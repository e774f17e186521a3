"""Read what rigidDemFoam writes, for the case tests' checks.

The cloud (positions with host cells, d, U) via tutorials/common/plotCloud,
and the internal values of volume fields written in ascii.
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../../../tutorials/common"))
from plotCloud import find_file, read_field  # noqa: E402,F401
from fields import internal_field, time_names  # noqa: E402,F401


def cloud(case, time):
    """Positions (N, 3), host cells (N,), diameters (N,), velocities (N, 3) at time."""
    base = os.path.join(case, time, "lagrangian", "demCloud")
    pos = read_field(find_file(os.path.join(base, "positions")))
    d = read_field(find_file(os.path.join(base, "d")))[:, 0]
    U = read_field(find_file(os.path.join(base, "U")))
    return pos[:, :3], pos[:, 3].astype(int), d, U


class Checks:
    """PASS/FAIL lines and the exit status of a case test."""

    def __init__(self):
        self.results = []

    def __call__(self, name, ok, detail):
        self.results.append(bool(ok))
        print("%s %s: %s" % ("PASS" if ok else "FAIL", name, detail))

    def finish(self):
        n = sum(self.results)
        print("%d passed, %d failed" % (n, len(self.results) - n))
        sys.exit(0 if all(self.results) else 1)


def check_gas_log(check, case, n_particles):
    """The balances rigidDemFoam logs every gas step, and the particle count:
    drag momentum the gas lost = what the particles received, solid volume of
    the particles = that of the void fraction field, no particle leaked."""
    log = open(os.path.join(case, "log.rigidDemFoam")).read()
    diffs = [float(x) for x in re.findall(r"drag momentum gas lost .*?relative difference (\S+)\)", log)]
    check("drag momentum: gas lost = particles received", diffs and max(diffs) < 1e-10,
          "largest relative difference over %d steps: %.3g" % (len(diffs), max(diffs or [1])))
    vols = [float(x) for x in re.findall(r"solid volume particles .*?relative difference (\S+),", log)]
    check("solid volume conserved", vols and max(vols) < 1e-12,
          "largest relative difference %.3g" % max(vols or [1]))
    check("no particle lost", "leaked through walls: 0, remaining: %d" % n_particles in log,
          "log's final lines")
    return log
