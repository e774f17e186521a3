"""Checks of the fluidizedColumn smoke run: it ran to its end, every gas
step's balances hold (drag momentum the gas lost = what the particles
received, solid volume of the particles = that of the void fraction field),
no particle was lost, and plotCurve.py drew the curve."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamFields import Checks, check_gas_log  # noqa: E402

case = sys.argv[1]
check = Checks()
log = check_gas_log(check, case, 2000)
check("ran to the end", "\nEnd\n" in log and "Time = 0.65 " in log, "'Time = 0.65' and 'End' in the log")
png = os.path.join(case, "fluidizationCurve.png")
check("plotCurve.py drew the curve", os.path.getsize(png) > 10000 if os.path.exists(png) else False, png)
check.finish()
