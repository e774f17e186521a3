#!/usr/bin/python3
"""The 2D bubbling bed (bubblingBed tutorial, smoke run): 1000 spheres of
2.5 mm in one layer, one cell deep (front and back empty), 1.9 m/s from 0.4 s.

- The layer stays planar: every sphere's centre has |x| <= 1e-15 m at every
  write (no force across the plane can arise: gas, contacts and walls all
  lie in it; the written positions come from OpenFOAM's barycentric
  coordinates, whose conversion leaves round-off of 1e-19 m).
- The settled bed's void fraction (bubbles.py, at 0.3 s) lies between the
  hexagonal monolayer's 1 - (2/3) pi/sqrt(12) = 0.3954, the densest a layer
  one diameter deep can pack, and 0.5.
- Fluidized (1.0 to 1.3 s), the pressure drop carries the bed's weight per
  area less buoyancy: within 15 % (the side walls' friction carries a few
  per cent in so narrow a bed, and 0.3 s spans only a few bubbles).
- bubbles.py finds bubbles and the gas log balances hold.
"""
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../common"))
from foamFields import Checks, check_gas_log, cloud, time_names  # noqa: E402

run, dat = sys.argv[1], sys.argv[2]
N = 1000
check = Checks()

writes = time_names(run, "lagrangian")
worst = max(np.abs(cloud(run, t)[0][:, 0]).max() for t in writes)
check("2D layer stays in its plane", worst <= 1e-15 and len(writes) >= 10,
      "largest |x| of a sphere centre over %d writes: %g m" % (len(writes), worst))

text = open(dat).read()
eps0 = float(re.search(r"settled bed: void fraction (\S+),", text).group(1))
hexagonal = 1 - 2 / 3 * math.pi / math.sqrt(12)
check("settled monolayer void fraction", hexagonal <= eps0 < 0.5,
      "%.4f (hexagonal packing %.4f)" % (eps0, hexagonal))
m = re.search(r"pressure drop (\S+) Pa \(std (\S+)\) against the bed weight per area (\S+) Pa", text)
dp, std, weight = (float(v) for v in m.groups())
check("fluidized pressure drop = bed weight per area", abs(dp / weight - 1) < 0.15,
      "%.1f Pa (std %.1f) against %.1f Pa (%+.1f %%)" % (dp, std, weight, 100 * (dp / weight - 1)))
bubbles = int(re.search(r"bubbles (\d+) \(", text).group(1))
check("bubbles found", bubbles > 0, "%d bubbles from 1.0 to 1.3 s" % bubbles)
check_gas_log(check, run, N)
check.finish()
