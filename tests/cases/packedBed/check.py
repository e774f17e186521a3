#!/usr/bin/python3
"""Pressure drop through a fixed bed against the Ergun equation.

The bed fills cell layers 3..9 of the 3 x 3 x 16 mesh with 27 spheres per
cell, so every bed cell has the lattice void fraction eps = 1 - 27 V_p /
V_cell. Inside the bed the flow is one-dimensional and uniform, and the
pressure drop between the centres of layers 4 and 8 (four cells, 13.2 mm,
away from the bed's ends) must follow Ergun (1952):
    dp/L = 150 mu (1-eps)^2 U / (eps^3 d^2) + 1.75 rho (1-eps) U^2 / (eps^3 d)
with U the superficial velocity. Also: the gas gives the bed exactly the
drag the particles record, and the bed holds all its solid volume.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../common"))
from foamFields import Checks, check_gas_log, internal_field  # noqa: E402

case = sys.argv[1]
D, RHO, MU = 1e-3, 1.2, 1.8e-5
H = 0.0033
N_CELLS = 3 * 3 * 16
EPS = 1 - 27 * math.pi / 6 * D**3 / H**3
check = Checks()


def layer(field, k):
    return field[9 * k:9 * (k + 1)]


def ergun(U, eps):
    return (150 * MU * (1 - eps) ** 2 * U / (eps**3 * D * D)
            + 1.75 * RHO * (1 - eps) * U * U / (eps**3 * D))


for time, U in [("0.03", 0.05), ("0.06", 0.1), ("0.09", 0.2), ("0.12", 0.4)]:
    alpha = internal_field(os.path.join(case, time, "alpha.air"), N_CELLS)[:, 0]
    bed = np.concatenate([layer(alpha, k) for k in range(3, 10)])
    if time == "0.03":
        check("void fraction of the bed cells", np.allclose(bed, EPS, atol=1e-9),
              "%.9f .. %.9f, lattice %.9f; outside the bed %.3f .. %.3f"
              % (bed.min(), bed.max(), EPS, np.delete(alpha, np.arange(27, 90)).min(),
                 np.delete(alpha, np.arange(27, 90)).max()))
    p = internal_field(os.path.join(case, time, "p"), N_CELLS)[:, 0] * RHO
    dp = layer(p, 4).mean() - layer(p, 8).mean()
    expected = ergun(U, EPS) * 4 * H
    check("Ergun at U = %g m/s" % U, abs(dp - expected) < 0.02 * expected,
          "dp %.5g Pa over 13.2 mm, Ergun %.5g Pa (%+.3f %%)"
          % (dp, expected, 100 * (dp - expected) / expected))

check_gas_log(check, case, 27 * 9 * 7)   # 27 spheres in each of the bed's 63 cells
check.finish()
