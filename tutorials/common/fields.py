"""Reading what OpenFOAM writes: volume fields in ascii, time directories,
surfaceFieldValue pressures."""
import os
import re

import numpy as np


def internal_field(path, n_cells):
    """Internal values of an ascii volScalarField/volVectorField: (n_cells, k)."""
    text = open(path).read()
    m = re.search(r"internalField\s+uniform\s+(\([^)]*\)|[^;]+);", text)
    if m:
        vals = np.array(m.group(1).strip("()").split(), dtype=float)
        return np.tile(vals, (n_cells, 1))
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*(\d+)\s*\(", text)
    if not m:
        raise ValueError("%s: no internalField" % path)
    n = int(m.group(1))
    body = text[m.end():]
    end = body.index("\n)")
    vals = np.array(body[:end].replace("(", " ").replace(")", " ").split(), dtype=float)
    return vals.reshape(n, vals.size // n)


def time_names(case, needs):
    """Names of the time directories of `case` after 0 that hold the file or
    folder `needs` (plain or gzipped), sorted by time."""
    out = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        path = os.path.join(case, name, needs)
        if t > 0 and (os.path.exists(path) or os.path.exists(path + ".gz")):
            out.append((t, name))
    return [name for _, name in sorted(out)]


def pressure_drop(case, bottom, top, rho):
    """Time [s] and pressure drop [Pa] of every step, from two area-average
    surfaceFieldValue function objects of the kinematic pressure (`bottom`,
    `top`). A restarted run writes one folder per start time; the later run
    wins where they overlap."""
    def average(name):
        rows = None
        root = os.path.join(case, "postProcessing", name)
        for start in sorted(os.listdir(root), key=float):
            base = os.path.join(root, start)
            part = np.loadtxt(os.path.join(base, sorted(os.listdir(base))[-1]))
            rows = part if rows is None else np.vstack([rows[rows[:, 0] < part[0, 0]], part])
        return rows
    b, t = average(bottom), average(top)
    n = min(len(b), len(t))
    return b[:n, 0], rho * (b[:n, 1] - t[:n, 1])
