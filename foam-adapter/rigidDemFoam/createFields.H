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
