#!/usr/bin/python3
"""Void fraction with cells smaller than the particles, both methods.

The field's solid volume sum (1 - alpha) V must equal the particles' volume
64 pi d^3/6 to round-off, alpha must lie in [0.3, 1] (the minimum set in the
case) and be finite, and the run must report no unplaced solid.
"""
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../common"))
from foamFields import Checks, internal_field  # noqa: E402

work = sys.argv[1]
N_CELLS = 6 * 6 * 15
V_CELL = (0.0124 / 6) ** 2 * 0.002
V_SOLID = 64 * math.pi / 6 * 0.003**3
check = Checks()
for method in ["hostCell", "diffusion"]:
    case = os.path.join(work, method)
    alpha = internal_field(os.path.join(case, "0.01", "alpha.air"), N_CELLS)[:, 0]
    solid = ((1 - alpha) * V_CELL).sum()
    check("%s: solid volume of the field" % method, abs(solid - V_SOLID) < 1e-9 * V_SOLID,
          "%.12g m^3, particles %.12g m^3 (%.2g relative; alpha written with 12 digits)"
          % (solid, V_SOLID, abs(solid - V_SOLID) / V_SOLID))
    check("%s: bounded" % method, np.all(np.isfinite(alpha)) and alpha.min() >= 0.3 - 1e-12
          and alpha.max() <= 1 + 1e-12,
          "alpha %.6f .. %.6f, %d cells at the minimum" % (alpha.min(), alpha.max(),
                                                           int(np.sum(alpha < 0.3 + 1e-9))))
    log = open(os.path.join(case, "log.rigidDemFoam")).read()
    diffs = [float(x) for x in re.findall(r"solid volume particles .*?relative difference (\S+),", log)]
    unplaced = [float(x) for x in re.findall(r"unplaced (\S+)\)", log)]
    check("%s: conserved every step" % method, diffs and max(diffs) < 1e-12 and max(unplaced) == 0,
          "largest relative difference %.3g over %d steps, largest unplaced %.3g m^3"
          % (max(diffs or [1]), len(diffs), max(unplaced or [1])))
    check("%s: the gas ran" % method, "\nEnd" in log, "log ends with End")
check.finish()
