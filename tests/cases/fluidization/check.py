#!/usr/bin/python3
"""A fluidization curve against Ergun and the bed weight.

The superficial velocity U rises linearly from 0 at t = 0.2 s to 1 m/s at
t = 1.2 s and stays there until 2.2 s, through a column one cell wide (slip side walls): the flow is
one-dimensional and each 3.3 mm cell layer k has its own void fraction e_k.
The gas pressure drop dp between the inlet and the outlet (area averages of
OpenFOAM's surfaceFieldValue, every step) is compared with:
- below minimum fluidization: Ergun (1952) layer by layer on the settled
  bed, dp = sum_k dz [150 mu (1-e_k)^2 U/(e_k^3 d^2) + 1.75 rho (1-e_k)
  U^2/(e_k^3 d)] (Wen & Yu's form in layers above e = 0.8, as the drag law
  switches there), plus the gas column rho g H;
- fluidized, averaged over the last second at 1 m/s (about 1.5 U_mf; the
  bed slugs in so narrow a column, and the average spans several slugs):
  the weight of the bed per area less buoyancy plus the gas column, dp = (rho_p - rho) g V_solid / A + rho g H (model A momentum
  balance: -grad p = eps rho g + (1 - eps) rho_p g, integrated).
The packed branch is checked at each write time against Ergun on that
time's layers (the bed rearranges a little as the gas rises), with the
median pressure drop of the 11 steps about the write. The minimum
fluidization velocity is where a quadratic a U + b U^2 fitted to the packed
branch reaches the plateau; Ergun's estimate is where the layered Ergun
drop of the last packed state reaches the bed weight (the estimate from the
bulk void fraction, Ergun(e, U) = (1 - e)(rho_p - rho) g, is printed too).
Also the balances of the log.
"""
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../common"))
from foamFields import Checks, check_gas_log, cloud, internal_field  # noqa: E402

case = sys.argv[1]
D, RHO_P, RHO, MU, G = 1e-3, 2500.0, 1.2, 1.8e-5, 9.81
N, A, DZ, NZ = 2000, 0.0099**2, 0.0033, 20
H = NZ * DZ
V_SOLID = N * math.pi / 6 * D**3
check = Checks()


def superficial(t):
    return np.clip((t - 0.2) / 1.0, 0.0, 1.0)


def drag_gradient(U, e):
    """-dp/dz of the drag law ErgunWenYu at superficial U, void fraction e."""
    if e < 0.8:
        return (150 * MU * (1 - e) ** 2 * U / (e**3 * D * D)
                + 1.75 * RHO * (1 - e) * U * U / (e**3 * D))
    u = U / e                                   # interstitial, bed at rest
    re = e * RHO * u * D / MU
    cd = 24 / re * (1 + 0.15 * re**0.687) if re < 1000 else 0.44
    beta = 0.75 * cd * e * (1 - e) * RHO * u / D * e**-2.65
    return beta * u / e                         # eps dp/dz = beta u


def average(name):
    data = np.loadtxt(os.path.join(case, "postProcessing", name, "0", "surfaceFieldValue.dat"))
    return data[:, 0], data[:, 1] * RHO


t, p_in = average("pInlet")
_, p_out = average("pOutlet")
U = superficial(t)
dp = p_in - p_out

# the settled bed just before the gas starts
e_layers = internal_field(os.path.join(case, "0.2", "alpha.air"), NZ)[:, 0]
pos, cells, d, _ = cloud(case, "0.2")
top = pos[:, 2].max() + 0.5 * D
full = int((top - 2 * D) // DZ)                 # layers wholly inside the bed
e = e_layers[:full].mean()
check("settled bed", 0.35 < e < 0.5,
      "void fraction %.4f over %d layers (%.3f .. %.3f), top of the spheres %.4f m"
      % (e, full, e_layers[:full].min(), e_layers[:full].max(), top))

weight = (RHO_P - RHO) * G * V_SOLID / A + RHO * G * H
u_mf_ergun = max(np.roots([1.75 * RHO * (1 - e) / (e**3 * D), 150 * MU * (1 - e) ** 2 / (e**3 * D * D),
                           -(1 - e) * (RHO_P - RHO) * G]).real)

def layered_ergun(u, e_layers):
    """Ergun layer by layer over the cells holding particles, plus the gas column."""
    return DZ * sum(drag_gradient(u, ek) for ek in e_layers[e_layers < 1]) + RHO * G * H


# the packed branch: at each write time, Ergun on that time's void fraction
writes = sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.]+", d) and d != "0"), key=float)
devs = []
for w in writes:
    tw = float(w)
    uw = float(superficial(np.array(tw)))
    if not 0.05 < uw < 0.7 * u_mf_ergun or tw > 1.2:
        continue
    # the median over the 11 steps about the write: a sphere hopping to the
    # next cell layer moves the pressure for a step or two (by up to 3 %)
    # before the bed is back at the write's state
    k = np.argmin(abs(t - tw))
    dp_w = np.median(dp[max(k - 5, 0):k + 6])
    e_now = internal_field(os.path.join(case, w, "alpha.air"), NZ)[:, 0]
    devs.append((uw, (dp_w - layered_ergun(uw, e_now)) / layered_ergun(uw, e_now)))
devs = np.array(devs)
check("packed branch follows Ergun", len(devs) > 5 and np.abs(devs[:, 1]).max() < 0.02,
      "%d writes at U = %.3f .. %.3f m/s: deviation %+.2f .. %+.2f %%"
      % (len(devs), devs[0, 0], devs[-1, 0], 100 * devs[:, 1].min(), 100 * devs[:, 1].max()))

fluid = t > 1.2
plateau = dp[fluid].mean()
check("fluidized: pressure drop = bed weight per area", abs(plateau - weight) < 0.02 * weight,
      "mean %.2f Pa over %d steps at U = 1 m/s (1 %% .. 99 %%: %.1f .. %.1f), weight %.2f Pa (%+.2f %%)"
      % (plateau, fluid.sum(), np.percentile(dp[fluid], 1), np.percentile(dp[fluid], 99), weight,
         100 * (plateau - weight) / weight))

# a U + b U^2 through the packed branch, met with the plateau
branch = (U > 0.05) & (U < 0.8 * u_mf_ergun) & (t < 1.2)
M = np.column_stack([U[branch], U[branch] ** 2])
a, b = np.linalg.lstsq(M, dp[branch] - RHO * G * H, rcond=None)[0]
u_mf = max(np.roots([b, a, -(plateau - RHO * G * H)]).real)
# Ergun's estimate for this bed: layer by layer on the last packed state,
# where the layered Ergun drop reaches the bed weight (the bulk-voidage
# estimate is printed too)
last_packed = max((w for w in writes if float(superficial(np.array(float(w)))) < 0.8 * u_mf_ergun), key=float)
e_last = internal_field(os.path.join(case, last_packed, "alpha.air"), NZ)[:, 0]
lo, hi = 0.01, 3.0
for _ in range(100):
    mid = 0.5 * (lo + hi)
    lo, hi = (mid, hi) if layered_ergun(mid, e_last) < weight else (lo, mid)
u_mf_layered = 0.5 * (lo + hi)
check("minimum fluidization velocity", abs(u_mf - u_mf_layered) < 0.05 * u_mf_layered,
      "%.4f m/s from the curve; Ergun estimate %.4f m/s on the bed's layers at t = %s s (%+.2f %%), "
      "%.4f m/s on its bulk void fraction (%+.2f %%)"
      % (u_mf, u_mf_layered, last_packed, 100 * (u_mf - u_mf_layered) / u_mf_layered, u_mf_ergun,
         100 * (u_mf - u_mf_ergun) / u_mf_ergun))

check_gas_log(check, case, N)
with open(os.path.join(case, "fluidizationCurve.dat"), "w") as f:
    f.write("# t [s]  U [m/s]  dp [Pa]\n")
    for row in zip(t, U, dp):
        f.write("%g %g %g\n" % row)
print("curve: %s" % os.path.join(case, "fluidizationCurve.dat"))
check.finish()
