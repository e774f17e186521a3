#!/usr/bin/python3
"""Stock DPMFoam's wall model (pairCollision, wallSpringSliderDashpot) on the
two cases of dem-wallcost, for the accuracy-against-cost chart.

- Roll: a sphere (R = 2 mm, 2500 kg/m^3) starts at (0.01, 0.013) on the
  floor z = 0 with (0.3, 0.17, 0) m/s and wall friction 0.4, and moves for
  0.1 s. The floor is the same jittered 10 x 10 mix of quads and triangles
  as dem-wallcost's (the mesh is that floor extruded 10 mm up, one layer of
  prisms and hexahedra, written here as a polyMesh). The error is the
  largest deviation of the centre, sampled every 4e-4 s, from DPMFoam's own
  path over a floor of one face, over R.
- Groove: the sphere at rest in a V-groove whose walls are inclined at 30°,
  each a strip of 20 quads along the groove (blockMesh, two blocks), with
  the sphere's centre above a shared edge of the strips, as in
  dem-wallcost. DPMFoam reports no wall force, so the force comes from the
  overlap the sphere settles at (its mean over 0.1 to 0.2 s), through
  DPMFoam's own calibration: the same sphere at rest on a flat floor of one
  face carries m g at overlap d_flat, so a wall of the groove carries
  m g (d / d_flat)^1.5 (its wallSpringSliderDashpot is Hertzian, kN d^1.5),
  against m g / (2 cos 30°). (A force counted twice at an edge shows as a
  smaller overlap.) The calibration is needed: on the flat floor DPMFoam's
  sphere settles at an overlap 1.3 % smaller than kN d^1.5 = m g gives, so
  that law taken at face value puts every resting force 1.9 % low.

The gas is there because DPMFoam always solves it, but no force couples it
to the sphere (particleForces: gravity only; coupled off). Run time is
DPMFoam's ExecutionTime, gas solve included. Appends one line to the
dem-wallcost table:  DPMFoam 0 roll_error roll_seconds groove_error groove_seconds

    python3 dpmfoamWalls.py <work dir> <Goldschmidt tutorial dir> >> walls.dat
"""
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../../../tutorials/common"))
from plotCloud import find_file, read_field  # noqa: E402

R, RHO, G = 0.002, 2500.0, 9.81
E, NU, E_WALL, NU_WALL = 1e8, 0.35, 1e8, 0.23
SAMPLE, N_SAMPLES = 4e-4, 250
HEADER = """FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}
"""


def write(case, rel, cls, body):
    path = os.path.join(case, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER % (cls, os.path.dirname(rel), os.path.basename(rel)) + body)


def floor_polygons(n):
    """dem-wallcost's floor over [0, 0.1]^2: points (x, y) and polygons."""
    l = 0.1
    if n == 1:
        return [(0, 0), (0, l), (l, l), (l, 0)], [[0, 1, 2, 3]]
    h = l / n
    pts = []
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = i * h, j * h
            if 0 < i < n and 0 < j < n:
                x += 0.2 * h * ((i * 7 + j * 3) % 5) / 5.0
                y += 0.2 * h * ((i * 3 + j * 11) % 5) / 5.0
            pts.append((x, y))
    idx = lambda i, j: i + (n + 1) * j  # noqa: E731
    polys = []
    for j in range(n):
        for i in range(n):
            a, b, c, d = idx(i, j), idx(i, j + 1), idx(i + 1, j + 1), idx(i + 1, j)
            polys += [[a, b, c, d]] if (i + j) % 2 == 0 else [[a, b, c], [a, c, d]]
    return pts, polys


def write_extruded_mesh(case, pts2, polys, height):
    """One layer of cells over the floor polygons: polyMesh files, patches
    floor (the polygons), top and sides, all walls."""
    n = len(pts2)
    area = lambda p: sum(pts2[p[k]][0] * pts2[p[(k + 1) % len(p)]][1]  # noqa: E731
                         - pts2[p[(k + 1) % len(p)]][0] * pts2[p[k]][1] for k in range(len(p)))
    polys = [p if area(p) > 0 else p[::-1] for p in polys]          # counter-clockwise from above
    edges = {}
    for c, p in enumerate(polys):
        for k in range(len(p)):
            a, b = p[k], p[(k + 1) % len(p)]
            edges.setdefault((min(a, b), max(a, b)), []).append((c, a, b))
    internal, sides = [], []
    for key, uses in edges.items():
        if len(uses) == 2:
            (c0, a, b), (c1, _, _) = sorted(uses)
            internal.append((c0, c1, [a, b, b + n, a + n]))      # out of the owner c0
        else:
            c, a, b = uses[0]
            sides.append((c, [a, b, b + n, a + n]))
    internal.sort(key=lambda f: (f[0], f[1]))
    floor = [(c, p[::-1]) for c, p in enumerate(polys)]           # normal -z, out of the cell
    top = [(c, [v + n for v in p]) for c, p in enumerate(polys)]
    faces = [f for _, _, f in internal] + [f for _, f in floor] + [f for _, f in top] + [f for _, f in sides]
    owner = [o for o, _, _ in internal] + [c for c, _ in floor] + [c for c, _ in top] + [c for c, _ in sides]
    mesh = "constant/polyMesh/"
    pts3 = [(x, y, 0.0) for x, y in pts2] + [(x, y, height) for x, y in pts2]
    write(case, mesh + "points", "vectorField",
          "%d\n(\n%s\n)\n" % (len(pts3), "\n".join("(%.12g %.12g %.12g)" % p for p in pts3)))
    write(case, mesh + "faces", "faceList",
          "%d\n(\n%s\n)\n" % (len(faces), "\n".join("%d(%s)" % (len(f), " ".join(map(str, f))) for f in faces)))
    write(case, mesh + "owner", "labelList", "%d\n(\n%s\n)\n" % (len(owner), "\n".join(map(str, owner))))
    write(case, mesh + "neighbour", "labelList",
          "%d\n(\n%s\n)\n" % (len(internal), "\n".join(str(nb) for _, nb, _ in internal)))
    start = len(internal)
    patches = []
    for name, group in (("floor", floor), ("top", top), ("sides", sides)):
        patches.append("    %s { type wall; inGroups 1(wall); nFaces %d; startFace %d; }" % (name, len(group), start))
        start += len(group)
    write(case, mesh + "boundary", "polyBoundaryMesh", "%d\n(\n%s\n)\n" % (len(patches), "\n".join(patches)))


def groove_block_mesh(case):
    """The V-groove: two blocks either side of the valley line x = 0, each
    wall a strip of 20 quads along y in [-0.01, 0.01]."""
    ca, sa = math.cos(math.radians(30)), math.sin(math.radians(30))
    x, z, top = 0.02 * ca, 0.02 * sa, 0.02 * sa + 0.005
    write(case, "system/blockMeshDict", "dictionary", """
scale 1;
vertices
(
    (0 -0.01 0) (%(x)g -0.01 %(z)g) (%(x)g -0.01 %(t)g) (0 -0.01 %(t)g)
    (0  0.01 0) (%(x)g  0.01 %(z)g) (%(x)g  0.01 %(t)g) (0  0.01 %(t)g)
    (-%(x)g -0.01 %(z)g) (-%(x)g -0.01 %(t)g) (-%(x)g 0.01 %(z)g) (-%(x)g 0.01 %(t)g)
);
blocks
(
    hex (4 5 6 7 0 1 2 3) (1 1 20) simpleGrading (1 1 1)
    hex (10 4 7 11 8 0 3 9) (1 1 20) simpleGrading (1 1 1)
);
boundary
(
    right { type wall; faces ( (0 1 5 4) ); }
    left  { type wall; faces ( (8 0 4 10) ); }
    rest  { type wall; faces ( (3 2 6 7) (9 3 7 11) (1 2 6 5) (8 9 11 10) (0 3 2 1) (8 9 3 0) (4 5 6 7) (10 4 7 11) ); }
);
""" % dict(x=x, z=z, t=top))


def common_files(case, tutorial, friction, positions, velocity, end, write_every):
    for rel in ("system/fvSchemes", "constant/transportProperties",
                "constant/turbulenceProperties.air"):
        os.makedirs(os.path.dirname(os.path.join(case, rel)), exist_ok=True)
        shutil.copy(os.path.join(tutorial, rel), os.path.join(case, rel))
    write(case, "system/controlDict", "dictionary", """
application     DPMFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         %g;
deltaT          %g;
writeControl    timeStep;
writeInterval   %d;
purgeWrite      0;
writeFormat     ascii;
writePrecision  12;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable no;
""" % (end, SAMPLE, write_every))
    # (GAMG builds no coarse level on a mesh of one to a hundred cells)
    write(case, "system/fvSolution", "dictionary", """
solvers
{
    "(p|pFinal)" { solver PCG; preconditioner DIC; tolerance 1e-8; relTol 0; }
    "(U.air|U.airFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0; }
}
PIMPLE
{
    nOuterCorrectors 1;
    nCorrectors     2;
    momentumPredictor yes;
    nNonOrthogonalCorrectors 0;
    pRefCell        0;
    pRefValue       0;
}
""")
    write(case, "constant/g", "uniformDimensionedVectorField", "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 -%g);\n" % G)
    write(case, "0/U.air", "volVectorField",
          "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
          "boundaryField { \".*\" { type noSlip; } }\n")
    write(case, "0/p", "volScalarField",
          "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
          "boundaryField { \".*\" { type fixedFluxPressure; phi phi.air; value uniform 0; } }\n")
    write(case, "constant/kinematicCloudPositions", "vectorField",
          "(\n(%.12g %.12g %.12g)\n)\n" % positions)
    write(case, "constant/kinematicCloudProperties", "dictionary", """
solution
{
    active          true;
    coupled         false;
    transient       yes;
    cellValueSourceCorrection off;
    interpolationSchemes { rho.air cell; U.air cellPoint; mu.air cell; }
    integrationSchemes { U Euler; }
    sourceTerms { schemes { U semiImplicit 1; } }
}
constantProperties
{
    parcelTypeId    1;
    rhoMin          1e-15;
    minParcelMass   1e-15;
    rho0            %(rho)g;
    youngsModulus   %(E)g;
    poissonsRatio   %(nu)g;
    constantVolume  false;
    alphaMax        0.99;
}
subModels
{
    particleForces { gravity; }
    injectionModels
    {
        sphere
        {
            type            manualInjection;
            massTotal       0;
            parcelBasisType fixed;
            nParticle       1;
            SOI             0;
            positionsFile   "kinematicCloudPositions";
            U0              (%(u)g %(v)g %(w)g);
            sizeDistribution { type fixedValue; fixedValueDistribution { value %(d)g; } }
        }
    }
    dispersionModel none;
    patchInteractionModel standardWallInteraction;
    standardWallInteractionCoeffs { type rebound; e 1; mu 0; }
    heatTransferModel none;
    surfaceFilmModel none;
    collisionModel pairCollision;
    pairCollisionCoeffs
    {
        maxInteractionDistance  %(d)g;
        writeReferredParticleCloud no;
        pairModel pairSpringSliderDashpot;
        pairSpringSliderDashpotCoeffs
        {
            useEquivalentSize no; alpha 0.12; b 1.5; mu %(mu)g;
            cohesionEnergyDensity 0; collisionResolutionSteps 12;
        };
        wallModel wallSpringSliderDashpot;
        wallSpringSliderDashpotCoeffs
        {
            useEquivalentSize no; collisionResolutionSteps 12;
            youngsModulus %(Ew)g; poissonsRatio %(nuw)g;
            alpha 0.12; b 1.5; mu %(mu)g; cohesionEnergyDensity 0;
        };
        U     U.air;
    }
    stochasticCollisionModel none;
    radiation off;
}
cloudFunctions {}
""" % dict(rho=RHO, E=E, nu=NU, Ew=E_WALL, nuw=NU_WALL, d=2 * R, mu=friction,
           u=velocity[0], v=velocity[1], w=velocity[2]))


def run(case, *apps):
    for app in apps:
        with open(os.path.join(case, "log." + app), "w") as log:
            if subprocess.call([app], cwd=case, stdout=log, stderr=subprocess.STDOUT) != 0:
                sys.exit("%s failed in %s (see log.%s)" % (app, case, app))
    return float(re.findall(r"ExecutionTime = (\S+) s", open(os.path.join(case, "log.DPMFoam")).read())[-1])


def centre(case, time):
    pos = read_field(find_file(os.path.join(case, time, "lagrangian", "kinematicCloud", "positions")))
    return pos[0, :3]


def mean_centre(case, after):
    """The sphere's mean centre over the writes after time `after`."""
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.e-]+", d) and float(d) > after]
    return np.mean([centre(case, t) for t in times], axis=0)


def k_normal():
    e_star = 1 / ((1 - NU**2) / E + (1 - NU_WALL**2) / E_WALL)
    return 4.0 / 3.0 * math.sqrt(R) * e_star


def main(work, tutorial):
    mass = RHO * 4 / 3 * math.pi * R**3
    z0 = R - (mass * G / k_normal()) ** (2 / 3)                       # at rest on the floor
    paths, seconds = {}, {}
    for n in (1, 10):
        case = os.path.join(work, "roll%d" % n)
        shutil.rmtree(case, ignore_errors=True)
        write_extruded_mesh(case, *floor_polygons(n), 0.01)
        common_files(case, tutorial, 0.4, (0.01, 0.013, z0), (0.3, 0.17, 0.0), SAMPLE * N_SAMPLES, 1)
        seconds[n] = run(case, "checkMesh", "DPMFoam")
        times = sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e-]+", d) and d != "0"), key=float)
        paths[n] = np.array([centre(case, t) for t in times])
    m = min(len(paths[1]), len(paths[10]))
    roll_error = np.linalg.norm(paths[10][:m] - paths[1][:m], axis=1).max() / R

    # the calibration: at rest on the one-face floor
    case = os.path.join(work, "flat")
    shutil.rmtree(case, ignore_errors=True)
    write_extruded_mesh(case, *floor_polygons(1), 0.01)
    common_files(case, tutorial, 0.0, (0.01, 0.013, z0), (0, 0, 0), 0.2, 5)
    run(case, "DPMFoam")
    overlap_flat = R - mean_centre(case, 0.1)[2]

    case = os.path.join(work, "groove")
    shutil.rmtree(case, ignore_errors=True)
    ca = math.cos(math.radians(30))
    common_files(case, tutorial, 0.0, (0.0, 0.0, R / ca + 1e-4), (0, 0, 0), 0.2, 5)
    groove_block_mesh(case)
    groove_seconds = run(case, "blockMesh", "checkMesh", "DPMFoam")
    c = mean_centre(case, 0.1)
    sa = math.sin(math.radians(30))
    expected = mass * G / (2 * ca)
    errors = []
    for normal in ((sa, 0, ca), (-sa, 0, ca)):                         # the right and the left wall
        overlap = R - float(np.dot(normal, c))
        errors.append(abs(mass * G * (max(overlap, 0) / overlap_flat) ** 1.5 / expected - 1))
    print("DPMFoam 0 %.4e %.4e %.4e %.4e" % (roll_error, seconds[10], max(errors), groove_seconds))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
