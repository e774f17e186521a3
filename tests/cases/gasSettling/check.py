#!/usr/bin/python3
"""Terminal velocity of one sphere in still gas, for each drag law.

The terminal slip w solves K(eps, w) w = (rho_p - rho) V_p g: drag balances
weight less buoyancy (the hydrostatic pressure gradient). K is written here
from the laws' published forms, independently of the engine:
- Wen & Yu (1966) above eps = 0.8: beta = 0.75 Cd eps (1-eps) rho w / d
  eps^-2.65, Cd = 24/Re (1 + 0.15 Re^0.687), F = V_p beta/(1-eps) w;
- Di Felice (1994): F = (pi/8) Cd rho d^2 eps^(2-chi) w^2, Cd = (0.63 +
  4.8/sqrt Re)^2, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2);
- Beetstra et al. (2007): F = 3 pi mu d eps w F(phi, Re).
Re = eps rho w d / mu; eps the void fraction of the sphere's cell. The slip
is the sphere's velocity minus the gas velocity of its cell (interpolation
cell), after 0.1 s (7 relaxation times).
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../common"))
from foamFields import Checks, cloud, internal_field  # noqa: E402

work = sys.argv[1]
D, RHO_P, RHO, MU, G = 1e-4, 3000.0, 10.0, 1e-4, 9.81
VP = math.pi / 6 * D**3
N_CELLS = 5 * 5 * 25
check = Checks()


def wen_yu(eps, w):
    re = eps * RHO * w * D / MU
    cd = 24 / re * (1 + 0.15 * re**0.687) if re < 1000 else 0.44
    beta = 0.75 * cd * eps * (1 - eps) * RHO * w / D * eps**-2.65
    return VP * beta / (1 - eps) * w


def di_felice(eps, w):
    re = eps * RHO * w * D / MU
    chi = 3.7 - 0.65 * math.exp(-0.5 * (1.5 - math.log10(re)) ** 2)
    cd = (0.63 + 4.8 / math.sqrt(re)) ** 2
    return math.pi / 8 * cd * RHO * D * D * eps ** (2 - chi) * w * w


def beetstra(eps, w):
    phi = 1 - eps
    re = eps * RHO * w * D / MU
    f = 10 * phi / eps**2 + eps**2 * (1 + 1.5 * math.sqrt(phi))
    f += (0.413 * re / (24 * eps**2) * (1 / eps + 3 * phi * eps + 8.4 * re**-0.343)
          / (1 + 10 ** (3 * phi) * re ** (-(1 + 4 * phi) / 2)))
    return 3 * math.pi * MU * D * eps * w * f


def terminal(drag, eps):
    weight = (RHO_P - RHO) * VP * G
    lo, hi = 1e-9, 10.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if drag(eps, mid) < weight else (lo, mid)
    return 0.5 * (lo + hi)


for name, law in [("ErgunWenYu", wen_yu), ("DiFelice", di_felice), ("Beetstra", beetstra)]:
    case = os.path.join(work, name)
    pos, cells, d, U = cloud(case, "0.1")
    Ugas = internal_field(os.path.join(case, "0.1", "U.air"), N_CELLS)
    alpha = internal_field(os.path.join(case, "0.1", "alpha.air"), N_CELLS)[:, 0]
    eps = alpha[cells[0]]
    slip = -(U[0, 2] - Ugas[cells[0], 2])
    v_t = terminal(law, eps)
    check("%s: terminal slip" % name, abs(slip - v_t) < 0.01 * v_t,
          "slip %.6g m/s, terminal velocity of the law %.6g m/s (%.3f %%), eps %.6f; "
          "sphere falls at %.6g m/s, gas in its cell %.3g m/s"
          % (slip, v_t, 100 * (slip - v_t) / v_t, eps, -U[0, 2], Ugas[cells[0], 2]))
    check("%s: void fraction of the host cell" % name,
          abs((1 - eps) * 2e-3**3 - VP) < 1e-6 * VP,  # alpha is written with 12 digits
          "1 - eps = %.9g, V_p / V_cell = %.9g" % (1 - eps, VP / 2e-3**3))
    log = open(os.path.join(case, "log.rigidDemFoam")).read()
    check("%s: ran to the end" % name, "\nEnd" in log and "remaining: 1" in log, "log")
check.finish()
