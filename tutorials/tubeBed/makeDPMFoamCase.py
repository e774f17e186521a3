#!/usr/bin/python3
"""Write DPMFoam's fields and cloud for the tube bed (called by AllrunDPMFoam).

    makeDPMFoamCase.py <Goldschmidt tutorial> <start time> <DPMFoam case>

- <start>/U.air and <start>/p: ours at rest (0/), with the distributor as
  DPMFoam's interstitialInletVelocity at the superficial velocity ours
  reaches at the start (2.5 m/s);
- constant/kinematicCloudPositions: our spheres' centres at the start;
- constant/kinematicCloudProperties: the Goldschmidt tutorial's, injected at
  the start time, rebounding at every patch of our mesh.
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../common"))
from plotCloud import find_file, read_field  # noqa: E402

tut, start, case = sys.argv[1], sys.argv[2], sys.argv[3]
here = os.path.dirname(os.path.abspath(__file__))


def sub(text, pattern, repl):
    text, n = re.subn(pattern, repl, text, flags=re.M | re.S)
    if n == 0:
        sys.exit("makeDPMFoamCase.py: no match for %r" % pattern)
    return text


U = open(os.path.join(here, "0/U.air")).read()
U = sub(U, r"(    bottom\n    \{).*?(\n    \})", r"""\1
        type            interstitialInletVelocity;
        inletVelocity   uniform (0 0 2.5);
        value           uniform (0 0 2.5);
        phi             phi.air;
        alpha           alpha.air;\2""")
U = sub(U, r'location    "0";', 'location    "%s";' % start)
open(os.path.join(case, start, "U.air"), "w").write(U)
p = sub(open(os.path.join(here, "0/p")).read(), r'location    "0";', 'location    "%s";' % start)
open(os.path.join(case, start, "p"), "w").write(p)

pos = read_field(find_file(os.path.join(here, start, "lagrangian/demCloud/positions")))[:, :3]
with open(os.path.join(case, "constant/kinematicCloudPositions"), "w") as f:
    f.write("FoamFile { version 2.0; format ascii; class vectorField;"
            " location constant; object kinematicCloudPositions; }\n%d\n(\n" % len(pos))
    for x, y, z in pos:
        f.write("(%.9g %.9g %.9g)\n" % (x, y, z))
    f.write(")\n")

props = open(os.path.join(tut, "constant/kinematicCloudProperties")).read()
props = sub(props, r"(SOI\s+)0;", r"\g<1>%s;" % start)
rebound = "".join("            %s\n            {\n                type rebound;\n"
                  "                e    0.97;\n                mu   0.09;\n            }\n" % name
                  for name in ("walls", "frontAndBack", "bottom", "top", "tube1", "tube2"))
props = sub(props, r"(localInteractionCoeffs\s*\{\s*patches\s*\().*?(\n        \);)",
            r"\1\n" + rebound.replace("\\", "\\\\") + r"\2")
open(os.path.join(case, "constant/kinematicCloudProperties"), "w").write(props)
print("DPMFoam case in %s: %d parcels from %s s" % (case, len(pos), start))
