#!/usr/bin/python3
"""Prepare the two Goldschmidt cases for the DPMFoam comparison.

<work>/DPMFoam is a copy of the tutorial: only endTime, the writes and two
pressure probes (area averages on the bottom and top patches) change.
<work>/rigidDemFoam is the same case for our solver (see Allrun's header).

    makeCases.py <work> <simulated seconds>
"""
import os
import re
import shutil
import sys

work, interval = sys.argv[1], float(sys.argv[2])
dpm = os.path.join(work, "DPMFoam")
ours = os.path.join(work, "rigidDemFoam")

PROBES = """
functions
{
    pBottom
    {
        type            surfaceFieldValue;
        libs            ("libfieldFunctionObjects.so");
        writeControl    timeStep;
        writeFields     false;
        log             false;
        regionType      patch;
        name            bottom;
        operation       areaAverage;
        fields          (p);
    }
    pTop
    {
        $pBottom;
        name            top;
    }
}
"""


def edit(path, pairs):
    text = open(path).read()
    for pattern, repl in pairs:
        text, n = re.subn(pattern, repl, text, flags=re.M | re.S)
        if n == 0:
            sys.exit("makeCases: %s: no match for %r" % (path, pattern))
    open(path, "w").write(text)


edit(os.path.join(dpm, "system/controlDict"), [
    (r"^startFrom\s+\S+;", "startFrom       startTime;"),
    (r"^endTime\s+\S+;", "endTime         %g;" % interval),
    (r"^writeInterval\s+\S+;", "writeInterval   %g;" % (interval / 2)),
    (r"^writeFormat\s+\S+;", "writeFormat     ascii;"),
    (r"^runTimeModifiable\s+\S+;", "runTimeModifiable no;\n" + PROBES),
])

shutil.copytree(dpm, ours)
# our fluid step follows the gas Courant number (the DEM sub-cycles inside
# it); DPMFoam keeps the tutorial's 2e-5 s, which its collisions need
edit(os.path.join(ours, "system/controlDict"), [
    (r"^application\s+\S+;", "application     rigidDemFoam;"),
    (r"^writeControl\s+\S+;", "writeControl    adjustableRunTime;"),
    (r"^runTimeModifiable\s+\S+;", "runTimeModifiable no;\nadjustTimeStep  yes;\nmaxCo           0.5;\nmaxDeltaT       5e-4;")])
edit(os.path.join(ours, "system/blockMeshDict"), [
    (r"(frontAndBack\s*\{\s*type\s+)symmetry;", r"\1wall;")])
edit(os.path.join(ours, "0/U.air"), [
    (r"(bottom\s*\{).*?(\n    \})", r"""\1
        type            superficialInletVelocity;
        superficialVelocity constant (0 0 1.875);
        value           uniform (0 0 1.875);\2"""),
    (r"(frontAndBack\s*\{\s*type\s+)symmetry;", r"\1slip;")])
edit(os.path.join(ours, "0/p"), [
    (r"(frontAndBack\s*\{\s*type\s+)symmetry;", r"\1fixedFluxPressure;\n        value           uniform 0;")])

# the tutorial's parcels, as our positions file (x y z diameter)
positions = open(os.path.join(dpm, "constant/kinematicCloudPositions")).read()
points = re.findall(r"^\([ \t]*(\S+)[ \t]+(\S+)[ \t]+(\S+)[ \t]*\)", positions, re.M)
with open(os.path.join(ours, "constant/goldschmidtPositions"), "w") as f:
    f.write("// the %d parcels of DPMFoam's Goldschmidt tutorial: x y z diameter [m]\n" % len(points))
    for p in points:
        f.write("%s %s %s 0.0025\n" % p)

open(os.path.join(ours, "constant/demProperties"), "w").write("""FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "constant";
    object      demProperties;
}
// Goldschmidt's bed for rigidDemFoam, the tutorial's material where the models
// have the same parameters (E, nu, friction), restitution 0.97 as its rebound
// models give.

solution
{
    timeStepFraction 0.1;   // t_c/10, the stability bound; DPMFoam resolves a contact in 12 steps
    impactSpeed     1;
}

particles
{
    density         2526;
}

collision
{
    contactModel    hertzMindlin;
    hertzMindlinCoeffs
    {
        youngsModulus   1e8;
        poissonsRatio   0.35;
        restitution     0.97;
        friction        0.1;
    }
}

walls
{
    method          rigid;
    contactModel    hertzMindlin;
    hertzMindlinCoeffs
    {
        youngsModulus   1e8;
        poissonsRatio   0.35;
        wallYoungsModulus 1e8;
        wallPoissonsRatio 0.23;
        restitution     0.97;
        friction        0.09;
    }
}

gas
{
    dragModel       ErgunWenYu;     // DPMFoam's ErgunWenYuDrag
}

injection
{
    tutorial
    {
        type        file;
        file        goldschmidtPositions;
    }
}
""")
print("cases in %s" % work)
