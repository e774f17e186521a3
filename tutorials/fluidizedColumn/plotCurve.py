#!/usr/bin/python3
"""Plot the fluidization curve: pressure drop against superficial velocity,
with Ergun's line for the settled bed and the bed weight per area."""
import math

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

RHO, MU, D, RHO_P, N, A, H = 1.2, 1.8e-5, 1e-3, 2500.0, 2000, 0.0099**2, 0.066
pin = np.loadtxt("postProcessing/pInlet/0/surfaceFieldValue.dat")
pout = np.loadtxt("postProcessing/pOutlet/0/surfaceFieldValue.dat")
n = min(len(pin), len(pout))
t, dp = pin[:n, 0], RHO * (pin[:n, 1] - pout[:n, 1])
U = np.clip((t - 0.2) / 1.0, 0, 1.0)
v_solid = N * math.pi / 6 * D**3
weight = (RHO_P - RHO) * 9.81 * v_solid / A + RHO * 9.81 * H
e = 0.435                                   # settled bed, see README
L = v_solid / ((1 - e) * A)
u = np.linspace(0, 1.0, 100)
ergun = L * (150 * MU * (1 - e) ** 2 * u / (e**3 * D * D) + 1.75 * RHO * (1 - e) * u * u / (e**3 * D))
plt.plot(U, dp, ".", ms=1, label="rigidDemFoam (every step)")
plt.plot(u, ergun + RHO * 9.81 * H, "k--", label="Ergun, eps = %.3f" % e)
plt.axhline(weight, color="r", label="bed weight / area")
plt.xlabel("superficial velocity [m/s]")
plt.ylabel("pressure drop [Pa]")
plt.ylim(0, 1.5 * weight)
plt.legend()
plt.savefig("fluidizationCurve.png", dpi=110)
print("fluidizationCurve.png")
