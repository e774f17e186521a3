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
    CFD-DEM: soft-sphere DEM with exact wall contact, its physics in a Rust
    engine, coupled both ways to a volume-averaged gas phase.

    Each time step of controlDict is one coupling interval: the gas at each
    particle goes to the engine (when constant/demProperties has a gas
    dictionary), the engine runs its DEM sub-steps (constant/demProperties
    sets the DEM step), then every parcel of the cloud "demCloud" is tracked
    by OpenFOAM to the engine's new position, so host cells are known and
    spheres leaving through open patches are removed. Then the void
    fraction and the drag source (demCoupling.H), the gas phase by PIMPLE
    (UEqn.H, pEqn.H; the model in gasPhase.H) and the implicit drag back to
    the particles; the fluid step follows the gas Courant number
    (adjustTimeStep, maxCo). Without a gas dictionary no gas is solved. The
    wall-type patches of the mesh are the walls. Writes the cloud
    (positions, d, U, omega, origId) and the gas fields (U.air, p, phi.air,
    alpha.air) at write times and the force and moment on each wall patch
    to postProcessing/wallForces.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "gasPhase.H"
#include "demCoupling.H"
#include "wallPolyPatch.H"
#include "OFstream.H"
#include "ListListOps.H"
#include "stepWatchdog.H"
#include "demPstreamTransport.H"
#include "demDecomposition.H"

#include <chrono>
#include <fstream>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Soft-sphere DEM with exact (RIGID) wall contact;"
        " scene in constant/demProperties"
    );
    #include "addCheckSceneOption.H"

    #include "setRootCaseLists.H"
    #include "createTime.H"

    // Stops a coupling step that runs far longer than it should
    stepWatchdog watchdog(runTime);

    #include "createMesh.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "createDemScene.H"

    if (args.found("checkScene"))
    {
        #include "reportSceneCheck.H"
        return 0;
    }

    #include "createWallLoadsFile.H"

    Info<< "\nStarting time loop\n" << endl;

    #include "createRunClock.H"

    while (runTime.run())
    {
        #include "setGasDeltaT.H"

        ++runTime;
        watchdog.beginStep(runTime.value());
        lap();

        #include "gasToParticles.H"
        #include "evolveDem.H"
        #include "trackParcels.H"

        if (gas.valid())
        {
            #include "gasFieldRefs.H"
            #include "voidFractionAndDragSource.H"

            watchdog.enter("the gas solve (PIMPLE)");
            while (pimple.loop())
            {
                #include "UEqn.H"

                while (pimple.correct())
                {
                    #include "pEqn.H"
                }

                if (pimple.turbCorr())
                {
                    turbulence.correct();
                }
            }
            partTimes[timeGasSolve] += lap();

            #include "dragToParticles.H"
        }

        #include "handOverParticles.H"

        #include "writeResults.H"
        runTime.write();
        watchdog.endStep();
    }

    #include "reportTimeShares.H"
    #include "reportRunTotals.H"

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
