#!/usr/bin/python3
"""Prepare the two Goldschmidt cases for the DPMFoam comparison.

<work>/DPMFoam is a copy of the tutorial: only endTime, the writes and two
pressure probes (area averages on the bottom and top patches) change.
<work>/rigidDemFoam is the same case for our solver (see Allrun's header).

    makeCases.py <work> <simulated seconds>
"""
import os
import json
import re
import shutil
import sys

work, interval = sys.argv[1], float(sys.argv[2])
# DEM threads of our solver (DPMFoam has one): THREADS=2 for the 2-core runs
threads = int(os.environ.get("THREADS", "1"))
small = len(sys.argv) > 3 and sys.argv[3] == "small"
dpm = os.path.join(work, "DPMFoam")
ours = os.path.join(work, "rigidDemFoam")

# The small bed: Goldschmidt's spheres, gas and depth (15 mm, 2 cells of
# 7.5 mm) in a 60 mm wide, 240 mm tall bed (2 x 12 x 48 cells), 3990
# spheres on a 3 mm lattice above the distributor (5 x 19 per layer, 42
# layers), fluid step 1e-4 s (DPMFoam sub-cycles its collisions inside):
# DPMFoam reaches steady bubbling in about an hour. Its depth is six
# diameters so that the bed packs as a bed does, not as a monolayer.
SMALL = dict(depth=0.015, width=0.06, height=0.24, cells=(2, 12, 48),
             lattice=(5, 19, 42), spacing=0.003)
FULL = dict(depth=0.015, width=0.15, height=0.45, cells=(2, 30, 90))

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


bed = dict(SMALL if small else FULL)
if small:
    x, y, z = 500 * bed["depth"], 500 * bed["width"], 1000 * bed["height"]
    edit(os.path.join(dpm, "system/blockMeshDict"), [
        (r"vertices\s*\(.*?\n\);", """vertices
(
    (-{x} -{y}  0)
    ( {x} -{y}  0)
    ( {x}  {y}  0)
    (-{x}  {y}  0)
    (-{x} -{y} {z})
    ( {x} -{y} {z})
    ( {x}  {y} {z})
    (-{x}  {y} {z})
);""".format(x=x, y=y, z=z)),
        (r"\(2 30 90\)", "(%d %d %d)" % bed["cells"])])
    nx, ny, nz = bed["lattice"]
    a = bed["spacing"]
    bed["particles"] = nx * ny * nz
    with open(os.path.join(dpm, "constant/kinematicCloudPositions"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class vectorField;"
                " location constant; object kinematicCloudPositions; }\n%d\n(\n"
                % bed["particles"])
        for k in range(bed["particles"]):
            i, j, layer = k % nx, (k // nx) % ny, k // (nx * ny)
            f.write("(%.5f %.5f %.5f)\n" % (a * (i - (nx - 1) / 2), a * (j - (ny - 1) / 2),
                                            a / 2 + a * layer))
        f.write(")\n")
    edit(os.path.join(dpm, "system/controlDict"), [
        (r"^deltaT\s+\S+;", "deltaT          1e-4;")])
else:
    bed["particles"] = 24750
# what compare.py needs to know of the bed
json.dump(bed, open(os.path.join(work, "bed.json"), "w"))

# frontAndBack: the tutorial's symmetry planes let the parcels' centres
# reach the planes (they rebound there), so its bed is a radius deeper
# on each side than the mesh. Both solvers get walls there instead (slip
# for the gas; DPMFoam's wallSpringSliderDashpot for its parcels), so the
# two beds are the same bed.
edit(os.path.join(dpm, "system/blockMeshDict"), [
    (r"(frontAndBack\s*\{\s*type\s+)symmetry;", r"\1wall;")])
edit(os.path.join(dpm, "0/U.air"), [
    (r"(frontAndBack\s*\{\s*type\s+)symmetry;", r"\1slip;")])
edit(os.path.join(dpm, "0/p"), [
    (r"(frontAndBack\s*\{\s*type\s+)symmetry;",
     r"\1fixedFluxPressure;\n        phi             phi.air;\n        value           uniform 0;")])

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
edit(os.path.join(ours, "0/U.air"), [
    (r"(bottom\s*\{).*?(\n    \})", r"""\1
        type            superficialInletVelocity;
        superficialVelocity constant (0 0 1.875);
        value           uniform (0 0 1.875);\2""")])

# the tutorial's parcels, as our positions file (x y z diameter)
positions = open(os.path.join(dpm, "constant/kinematicCloudPositions")).read()
points = re.findall(r"^\([ \t]*(\S+)[ \t]+(\S+)[ \t]+(\S+)[ \t]*\)", positions, re.M)
with open(os.path.join(ours, "constant/goldschmidtPositions"), "w") as f:
    f.write("// the %d parcels of the DPMFoam case: x y z diameter [m]\n" % len(points))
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
    threads         %d;     // DEM threads (the gas solve and tracking have one)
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
""" % threads)
print("cases in %s" % work)
