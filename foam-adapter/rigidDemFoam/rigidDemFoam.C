/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Application
    rigidDemFoam

Group
    grpLagrangianSolvers

Description
    Soft-sphere DEM with exact wall contact, its physics in a Rust engine.

    Each time step of controlDict is one coupling interval: the engine runs
    its DEM sub-steps (constant/demProperties sets the DEM step), then every
    parcel of the cloud "demCloud" is tracked by OpenFOAM to the engine's new
    position, so host cells are known and spheres leaving through open
    patches are removed. The wall-type patches of the mesh are the walls.
    Writes the cloud (positions, d, U, omega, origId) at write times and the
    force and moment on each wall patch to postProcessing/wallForces.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "demBridge.H"
#include "demParcel.H"
#include "wallPolyPatch.H"
#include "OFstream.H"

#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Soft-sphere DEM with exact (RIGID) wall contact;"
        " scene in constant/demProperties"
    );

    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFields.H"
    #include "createDemScene.H"
    #include "createWallLoadsFile.H"

    Info<< "\nStarting time loop\n" << endl;

    const scalar startTime = runTime.value();
    const auto startClock = std::chrono::steady_clock::now();

    while (runTime.run())
    {
        ++runTime;

        engine.evolve(runTime.deltaTValue());

        #include "trackParcels.H"
        #include "writeWallLoads.H"
        #include "reportProgress.H"
        #include "writeContactHistory.H"

        runTime.write();
    }

    forAll(nLeftPerPatch, patchi)
    {
        if (returnReduce(nLeftPerPatch[patchi], sumOp<label>()) > 0)
        {
            Info<< "Particles left through patch "
                << mesh.boundaryMesh()[patchi].name() << ": "
                << returnReduce(nLeftPerPatch[patchi], sumOp<label>()) << nl;
        }
    }
    Info<< nl << "Particles left through open patches: " << nLeftTotal
        << ", leaked through walls: " << nLeakedTotal
        << ", remaining: " << engine.size() << nl
        << "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
        << "  ClockTime = " << runTime.elapsedClockTime() << " s"
        << nl << endl;

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
