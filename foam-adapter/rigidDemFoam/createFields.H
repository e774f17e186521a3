// Gravity from constant/g
#include "readGravitationalAcceleration.H"

// The scene: constant/demProperties, read with OpenFOAM's own parser
Info<< "Reading demProperties\n" << endl;

IOdictionary demProperties
(
    IOobject
    (
        "demProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);

// The cloud of parcels that follow the engine's spheres (read on restart)
const word cloudName("demCloud");
demParcelCloud cloud(mesh, cloudName, false);
demParcel::readFields(cloud);   // d, U, omega of a restart

// The spheres' volume fraction of each cell (by host cell, at write times):
// the bed as a field on the mesh for ParaView and foamToVTK, and in a
// decomposed run a field that gives every processor a directory at each
// write (decomposePar makes none for a processor without fields or parcels,
// and a restart on such a processor would not find its start time)
volScalarField alphaParticles
(
    IOobject
    (
        "alpha.particles",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar(dimless, Zero)
);
