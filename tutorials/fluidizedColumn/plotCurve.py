#!/usr/bin/python3
"""Plot the fluidization curve: pressure drop against superficial velocity,
with the Ergun equation applied layer by layer to the packed bed (its void
fraction per cell layer at t = 0.6 s, before it fluidizes) and the bed
weight per area."""
import math
import re

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

RHO, MU, D, RHO_P, N, A, H, DZ = 1.2, 1.8e-5, 1e-3, 2500.0, 2000, 0.0099**2, 0.066, 0.0033


def void_fraction(time):
    text = open("%s/alpha.air" % time).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*\d+\s*\(([^)]*)\)", text)
    return np.array(m.group(1).split(), dtype=float)


def drag_gradient(u, e):
    """-dp/dz of the ErgunWenYu law at superficial velocity u, bed at rest."""
    if e < 0.8:
        return 150 * MU * (1 - e) ** 2 * u / (e**3 * D * D) + 1.75 * RHO * (1 - e) * u * u / (e**3 * D)
    w = u / e
    re_p = e * RHO * w * D / MU
    cd = 24 / re_p * (1 + 0.15 * re_p**0.687)
    return 0.75 * cd * e * (1 - e) * RHO * w / D * e**-2.65 * w / e


pin = np.loadtxt("postProcessing/pInlet/0/surfaceFieldValue.dat")
pout = np.loadtxt("postProcessing/pOutlet/0/surfaceFieldValue.dat")
n = min(len(pin), len(pout))
t, dp = pin[:n, 0], RHO * (pin[:n, 1] - pout[:n, 1])
U = np.clip((t - 0.2) / 1.0, 0, 1.0)
weight = (RHO_P - RHO) * 9.81 * N * math.pi / 6 * D**3 / A + RHO * 9.81 * H
layers = void_fraction("0.6")
u = np.linspace(1e-3, 1.0, 100)
ergun = [DZ * sum(drag_gradient(x, e) for e in layers[layers < 1]) + RHO * 9.81 * H for x in u]
plt.plot(U, dp, ".", ms=1, label="rigidDemFoam (every step)")
plt.plot(u, ergun, "k--", label="Ergun on the bed's cell layers (t = 0.6 s)")
plt.axhline(weight, color="r", label="bed weight / area")
plt.xlabel("superficial velocity [m/s]")
plt.ylabel("pressure drop [Pa]")
plt.ylim(0, 1.5 * weight)
plt.legend()
plt.savefig("fluidizationCurve.png", dpi=110)
print("fluidizationCurve.png")
