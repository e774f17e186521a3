#!/usr/bin/python3
"""rigidDemFoam's gas phase with OpenFOAM's k-epsilon model against
/usr/bin/pimpleFoam, at t = 0.2 s (four flow-throughs) in the channel of
makeCases.py.

With a solid fraction of 1e-5 in one cell, the volume-averaged equations
are the single-phase ones, so the two solvers differ only by their
discretization of the pressure-velocity coupling: ours maps face fluxes to
cell velocities by least squares (as DPMFoam does), pimpleFoam corrects the
cell velocity with the cell pressure gradient. That differs most in the
first cell rows at the inlet (pimpleFoam's cross-stream velocity there
alternates in sign from cell to cell), so the profiles are compared from
z = 0.1 m on:
- streamwise velocity profiles at z = 0.1, 0.25 and 0.45 m within 0.5 % of
  the inlet velocity (measured 0.07 %);
- pressure drop between z = 0.1 m and the outlet within 1 % (measured 0.06 %);
- k and nut profiles there within 2 % of their largest value (measured 0.4 and 0.2 %);
- the model is on: nut / nu at the centre > 20 (measured 73);
- the balances of the log.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../common"))
from foamFields import Checks, check_gas_log, internal_field  # noqa: E402

work = sys.argv[1]
NX, NZ, L, U_IN, NU = 20, 50, 0.5, 10.0, 1.5e-5
T = "0.2"
check = Checks()


def layers(solver, name, component=0):
    """The field on the mesh's NZ layers of NX cells (blockMesh order)."""
    values = internal_field(os.path.join(work, solver, T, name), NX * NZ)
    return values[:, component].reshape(NZ, NX)


rows = [int(z / L * NZ) for z in (0.1, 0.25, 0.45)]
ref_u, our_u = layers("pimpleFoam", "U", 2), layers("rigidDemFoam", "U.air", 2)
du = max(np.abs(ref_u[r] - our_u[r]).max() for r in rows) / U_IN
check("velocity profiles = pimpleFoam's", du < 0.005,
      "largest difference at z = 0.1, 0.25, 0.45 m: %.3f %% of the inlet velocity; "
      "centreline at 0.45 m %.4f against %.4f m/s" % (100 * du, our_u[rows[2], NX // 2], ref_u[rows[2], NX // 2]))

ref_p, our_p = layers("pimpleFoam", "p"), layers("rigidDemFoam", "p")
dp_ref, dp_ours = ref_p[rows[0]].mean(), our_p[rows[0]].mean()
check("pressure drop = pimpleFoam's", abs(dp_ours / dp_ref - 1) < 0.01,
      "z = 0.1 m to the outlet: %.4f against %.4f m^2/s^2 (%+.2f %%)"
      % (dp_ours, dp_ref, 100 * (dp_ours / dp_ref - 1)))

for name, label in (("k", "k"), ("nut", "nut")):
    ref, ours = layers("pimpleFoam", name), layers("rigidDemFoam", name + ".air")
    scale = max(np.abs(ref[r]).max() for r in rows)
    dev = max(np.abs(ref[r] - ours[r]).max() for r in rows) / scale
    check("%s profiles = pimpleFoam's" % label, dev < 0.02,
          "largest difference %.2f %% of the largest value %.4g" % (100 * dev, scale))

nut = layers("rigidDemFoam", "nut.air")
ratio = nut[rows[1], NX // 2] / NU
check("k-epsilon is on", ratio > 20, "nut / nu at the centre, z = 0.25 m: %.1f" % ratio)

check_gas_log(check, os.path.join(work, "rigidDemFoam"), 1)
check.finish()
