#!/usr/bin/python3
"""Write two copies of one turbulent channel: for /usr/bin/pimpleFoam and for
rigidDemFoam's gas phase with OpenFOAM's k-epsilon model.

A plane channel 50 mm wide (walls at x = 0 and x = W) and 500 mm long (z),
one cell deep (y, empty front and back), 20 x 50 cells; air enters at the
bottom at 10 m/s (Re = 3.3e4 on the width) with 5 % turbulence intensity and
leaves at the top (p = 0). Standard wall functions (the first cell centre
sits at y+ of about 40). No gravity: the pressure fields compare as they are.

The rigidDemFoam copy names its fields for the phase air (U.air, k.air,
epsilon.air, nut.air, turbulenceProperties.air) and holds one fixed glass
sphere of 50 um near the outlet, the least a DEM scene can have: its solid
fraction in its cell is 1e-5 and its drag 1e-4 of the momentum flux through
that cell. Every other entry (schemes, solvers, time step) is the same.

    python3 makeCases.py <directory>      # writes <directory>/{pimpleFoam,rigidDemFoam}
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../common"))
from gasColumn import write  # noqa: E402

W, L, NX, NZ, DEPTH = 0.05, 0.5, 20, 50, 0.0025
U_IN, NU = 10.0, 1.5e-5
K_IN = 1.5 * (0.05 * U_IN) ** 2                 # 5 % intensity
EPS_IN = 0.09**0.75 * K_IN**1.5 / (0.07 * W)    # mixing length 0.07 W
DELTA_T, END_TIME = 2.5e-4, 0.2                 # Courant 0.25; four flow-throughs


def field(case, name, cls, dims, internal, walls, inlet, outlet):
    write(os.path.join(case, "0", name), cls, "0", name, """
dimensions      %s;
internalField   uniform %s;
boundaryField
{
    walls        { %s }
    inlet        { %s }
    outlet       { %s }
    frontAndBack { type empty; }
}
""" % (dims, internal, walls, inlet, outlet))


def make(case, ours):
    sfx = ".air" if ours else ""
    phi = "alphaPhi.air" if ours else "phi"
    write(os.path.join(case, "system/blockMeshDict"), "dictionary", "system", "blockMeshDict", """
scale 1;
vertices
(
    (0 0 0) (%(W)g 0 0) (%(W)g %(D)g 0) (0 %(D)g 0)
    (0 0 %(L)g) (%(W)g 0 %(L)g) (%(W)g %(D)g %(L)g) (0 %(D)g %(L)g)
);
blocks ( hex (0 1 2 3 4 5 6 7) (%(NX)d 1 %(NZ)d) simpleGrading (1 1 1) );
boundary
(
    walls        { type wall;  faces ( (0 4 7 3) (1 2 6 5) ); }
    frontAndBack { type empty; faces ( (0 1 5 4) (3 7 6 2) ); }
    inlet        { type patch; faces ( (0 3 2 1) ); }
    outlet       { type patch; faces ( (4 5 6 7) ); }
);
""" % dict(W=W, L=L, D=DEPTH, NX=NX, NZ=NZ))

    write(os.path.join(case, "system/controlDict"), "dictionary", "system", "controlDict", """
application     %s;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         %g;
deltaT          %g;
writeControl    adjustableRunTime;
writeInterval   0.1;
purgeWrite      0;
writeFormat     ascii;
writePrecision  12;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable no;
adjustTimeStep  no;
""" % ("rigidDemFoam" if ours else "pimpleFoam", END_TIME, DELTA_T))

    write(os.path.join(case, "system/fvSchemes"), "dictionary", "system", "fvSchemes", """
ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes
{
    default         none;
    div(%(phi)s,U%(s)s)        Gauss linearUpwindV unlimited;
    div(%(phi)s,k%(s)s)        Gauss upwind;
    div(%(phi)s,epsilon%(s)s)  Gauss upwind;
    %(visc)s Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
""" % dict(phi=phi, s=sfx, visc="div(((alpha.air*nuEff.air)*dev2(T(grad(U.air)))))" if ours
           else "div((nuEff*dev2(T(grad(U)))))"))

    write(os.path.join(case, "system/fvSolution"), "dictionary", "system", "fvSolution", """
solvers
{
    p
    {
        solver          GAMG;
        tolerance       1e-10;
        relTol          0.01;
        smoother        GaussSeidel;
    }
    pFinal
    {
        $p;
        relTol          0;
    }
    "(U|k|epsilon)%s.*"
    {
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-10;
        relTol          0;
    }
}
PIMPLE
{
    nOuterCorrectors 1;
    nCorrectors     2;
    momentumPredictor yes;
    nNonOrthogonalCorrectors 0;
}
""" % (".air" if ours else ""))

    turb = """
simulationType  RAS;
RAS
{
    RASModel        kEpsilon;
    turbulence      on;
    printCoeffs     on;
}
"""
    if ours:
        write(os.path.join(case, "constant/transportProperties"), "dictionary", "constant",
              "transportProperties", "\ncontinuousPhase air;\nrho.air         1.2;\n"
              "transportModel  Newtonian;\nnu              %g;\n" % NU)
        write(os.path.join(case, "constant/turbulenceProperties.air"), "dictionary", "constant",
              "turbulenceProperties.air", turb)
        write(os.path.join(case, "constant/g"), "uniformDimensionedVectorField", "constant", "g",
              "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 0);\n")
        with open(os.path.join(case, "constant/sphere"), "w") as f:
            f.write("// x y z  diameter [m]: one sphere, held fixed near the outlet\n")
            f.write("%g %g %g  5e-5\n" % (0.5 * W + 0.3e-3, 0.5 * DEPTH, L - 0.015))
        write(os.path.join(case, "constant/demProperties"), "dictionary", "constant", "demProperties", """
particles { density 2500; fixed yes; }
collision
{
    contactModel linearSpringDashpot;
    linearSpringDashpotCoeffs { stiffness 100; restitution 0.5; friction 0.3; }
}
walls
{
    method rigid;
    contactModel linearSpringDashpot;
    linearSpringDashpotCoeffs { stiffness 100; restitution 0.5; friction 0.3; }
}
gas
{
    dragModel       DiFelice;
    interpolation   cell;
    voidFraction    { method hostCell; minimum 0.3; }
}
injection
{
    probe { type file; file sphere; }
}
""")
    else:
        write(os.path.join(case, "constant/transportProperties"), "dictionary", "constant",
              "transportProperties", "\ntransportModel  Newtonian;\nnu              %g;\n" % NU)
        write(os.path.join(case, "constant/turbulenceProperties"), "dictionary", "constant",
              "turbulenceProperties", turb)

    vdims, kdims = "[0 1 -1 0 0 0 0]", "[0 2 -2 0 0 0 0]"
    out = "type inletOutlet;%s" % (" phi phi.air;" if ours else "")
    field(case, "U" + sfx, "volVectorField", vdims, "(0 0 %g)" % U_IN, "type noSlip;",
          "type fixedValue; value uniform (0 0 %g);" % U_IN,
          out + " inletValue uniform (0 0 0); value uniform (0 0 %g);" % U_IN)
    field(case, "p", "volScalarField", kdims, "0", "type zeroGradient;", "type zeroGradient;",
          "type fixedValue; value uniform 0;")
    field(case, "k" + sfx, "volScalarField", kdims, "%g" % K_IN,
          "type kqRWallFunction; value uniform %g;" % K_IN, "type fixedValue; value uniform %g;" % K_IN,
          out + " inletValue uniform %g; value uniform %g;" % (K_IN, K_IN))
    field(case, "epsilon" + sfx, "volScalarField", "[0 2 -3 0 0 0 0]", "%g" % EPS_IN,
          "type epsilonWallFunction; value uniform %g;" % EPS_IN,
          "type fixedValue; value uniform %g;" % EPS_IN,
          out + " inletValue uniform %g; value uniform %g;" % (EPS_IN, EPS_IN))
    field(case, "nut" + sfx, "volScalarField", "[0 2 -1 0 0 0 0]", "0",
          "type nutkWallFunction; value uniform 0;", "type calculated; value uniform 0;",
          "type calculated; value uniform 0;")


if __name__ == "__main__":
    for solver in ("pimpleFoam", "rigidDemFoam"):
        make(os.path.join(sys.argv[1], solver), solver == "rigidDemFoam")
