#!/usr/bin/python3
"""Write an OpenFOAM case of a gas column with particles for rigidDemFoam.

A box [0, lx] x [0, ly] x [0, lz] meshed by blockMesh with nx x ny x nz
cells; side walls are wall patches (particles meet them through RIGID);
the bottom is either a closed wall or a gas inlet (patch 'inlet', a wall
for the particles too, since gas enters through a porous plate) and the
top a closed wall or an outlet (patch 'outlet', open to particles, fixed
pressure). Used by the gas-phase case tests; every entry written here is
the one documented in the tutorials.

    python3 gasColumn.py <case dir> <json of parameters>
"""
import json
import os
import sys

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  =========                 |
  \\\\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\\\    /   O peration     | Version:  v1912
    \\\\  /    A nd           | rigidDemFoam case test
     \\\\/     M anipulation  |
\\*---------------------------------------------------------------------------*/
FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    location    "{loc}";
    object      {obj};
}}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""

DEFAULTS = {
    "lx": 0.01, "ly": 0.01, "lz": 0.05, "nx": 5, "ny": 5, "nz": 25,
    "inlet": False,          # bottom: gas inlet (superficial velocity)
    "inletVelocity": 0.0,    # [m/s], or a table [[t, U], ...]
    "outlet": False,         # top: open, p = 0
    "sideWalls": "noSlip",   # gas condition on the side walls: noSlip | slip
    "rho": 1.2, "nu": 1.5e-5, "g": [0, 0, -9.81],
    "endTime": 0.1, "deltaT": 1e-4, "writeInterval": 0.05, "maxCo": 0.5,
    "adjustTimeStep": "no",
    "density": 2500,
    "stiffness": 100, "restitution": 0.5, "friction": 0.3, "wallFriction": 0.3,
    "drag": "ErgunWenYu", "interpolation": "cellPoint",
    "voidFraction": "hostCell", "smoothingLength": None, "minimum": 0.3,
    "fixed": False,
    "injection": "",         # text of the injection dictionary's body
    "timeStepFraction": 0.05,
}


# Area-averaged kinematic pressure on the inlet and the outlet, every step,
# by OpenFOAM's own function objects (postProcessing/<name>/0/*.dat)
FUNCTIONS = """
functions
{
    pInlet
    {
        type            surfaceFieldValue;
        libs            ("libfieldFunctionObjects.so");
        writeControl    timeStep;
        writeFields     false;
        log             false;
        regionType      patch;
        name            inlet;
        operation       areaAverage;
        fields          (p);
    }
    pOutlet
    {
        $pInlet;
        name            outlet;
    }
}
"""


def write(path, cls, loc, obj, body):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER.format(cls=cls, loc=loc, obj=obj) + body)
        f.write("\n// ************************************************************************* //\n")


def inlet_value(p):
    """The inlet: superficial velocity (constant or a table [[t, U], ...])."""
    v = p["inletVelocity"]
    if isinstance(v, list):
        rows = "\n".join("            (%g (0 0 %g))" % (t, u) for t, u in v)
        value = "table\n        (\n%s\n        )" % rows
    else:
        value = "constant (0 0 %g)" % v
    return """superficialInletVelocity;
        superficialVelocity %s;
        value           uniform (0 0 0);""" % value


def main(case, params):
    p = dict(DEFAULTS)
    p.update(params)
    bottom = "inlet" if p["inlet"] else "bottom"
    top = "outlet" if p["outlet"] else "top"
    top_type = "patch" if p["outlet"] else "wall"

    write(os.path.join(case, "system/blockMeshDict"), "dictionary", "system", "blockMeshDict", """
scale 1;
vertices
(
    (0 0 0) (%(lx)g 0 0) (%(lx)g %(ly)g 0) (0 %(ly)g 0)
    (0 0 %(lz)g) (%(lx)g 0 %(lz)g) (%(lx)g %(ly)g %(lz)g) (0 %(ly)g %(lz)g)
);
blocks ( hex (0 1 2 3 4 5 6 7) (%(nx)d %(ny)d %(nz)d) simpleGrading (1 1 1) );
boundary
(
    sides  { type wall; faces ( (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) ); }
    %(bottom)s { type wall; faces ( (0 3 2 1) ); }
    %(top)s { type %(top_type)s; faces ( (4 5 6 7) ); }
);
""" % dict(p, bottom=bottom, top=top, top_type=top_type))

    write(os.path.join(case, "system/controlDict"), "dictionary", "system", "controlDict", """
application     rigidDemFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         %(endTime)g;
deltaT          %(deltaT)g;
writeControl    adjustableRunTime;
writeInterval   %(writeInterval)g;
purgeWrite      0;
writeFormat     ascii;
writePrecision  12;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable no;
adjustTimeStep  %(adjustTimeStep)s;
maxCo           %(maxCo)g;
maxDeltaT       %(deltaT)g;
%(functions)s""" % dict(p, functions=FUNCTIONS if p["inlet"] and p["outlet"] else ""))

    write(os.path.join(case, "system/fvSchemes"), "dictionary", "system", "fvSchemes", """
ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes
{
    default         none;
    div(alphaPhi.air,U.air)    Gauss linearUpwindV unlimited;
    div(((alpha.air*nuEff.air)*dev2(T(grad(U.air))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
""")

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
    "U.air.*"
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
    pRefCell        0;
    pRefValue       0;
}
""")

    write(os.path.join(case, "constant/g"), "uniformDimensionedVectorField", "constant", "g",
          "dimensions [0 1 -2 0 0 0 0];\nvalue (%g %g %g);\n" % tuple(p["g"]))
    write(os.path.join(case, "constant/transportProperties"), "dictionary", "constant",
          "transportProperties", """
continuousPhase air;
rho.air         %(rho)g;
transportModel  Newtonian;
nu              %(nu)g;
""" % p)
    write(os.path.join(case, "constant/turbulenceProperties.air"), "dictionary", "constant",
          "turbulenceProperties.air", "simulationType laminar;\n")

    side = "slip" if p["sideWalls"] == "slip" else "noSlip"
    bottom_u = ("type            " + inlet_value(p)) if p["inlet"] else "type            noSlip;"
    top_u = ("type            pressureInletOutletVelocity;\n        phi             phi.air;\n        value           uniform (0 0 0);"
             if p["outlet"] else "type            noSlip;")
    write(os.path.join(case, "0/U.air"), "volVectorField", "0", "U.air", """
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{
    sides  { type %s; }
    %s
    {
        %s
    }
    %s
    {
        %s
    }
}
""" % (side, bottom, bottom_u, top, top_u))
    top_p = "type fixedValue; value uniform 0;" if p["outlet"] else "type fixedFluxPressure; value uniform 0;"
    write(os.path.join(case, "0/p"), "volScalarField", "0", "p", """
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{
    sides  { type fixedFluxPressure; value uniform 0; }
    %s { type fixedFluxPressure; value uniform 0; }
    %s { %s }
}
""" % (bottom, top, top_p))

    vf = "method %s; minimum %g;" % (p["voidFraction"], p["minimum"])
    if p["smoothingLength"]:
        vf += " smoothingLength %g;" % p["smoothingLength"]
    law = """contactModel linearSpringDashpot;
    linearSpringDashpotCoeffs { stiffness %g; restitution %g; friction %g; }"""
    write(os.path.join(case, "constant/demProperties"), "dictionary", "constant", "demProperties", """
solution { timeStepFraction %(timeStepFraction)g; }
particles { density %(density)g; fixed %(fixed)s; }
collision
{
    %(pairLaw)s
}
walls
{
    method rigid;
    %(wallLaw)s
}
gas
{
    dragModel       %(drag)s;
    interpolation   %(interpolation)s;
    voidFraction    { %(vf)s }
}
injection
{
%(injection)s
}
""" % dict(p, fixed="yes" if p["fixed"] else "no",
           pairLaw=law % (p["stiffness"], p["restitution"], p["friction"]),
           wallLaw=law % (p["stiffness"], p["restitution"], p["wallFriction"]), vf=vf))


if __name__ == "__main__":
    main(sys.argv[1], json.loads(sys.argv[2]))
