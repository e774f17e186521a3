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
    fraction, the drag source (demCoupling.H) and the gas phase (PIMPLE,
    gasPhase.H);
    the fluid step follows the gas Courant number (adjustTimeStep, maxCo).
    Without a gas dictionary no gas is solved. The wall-type patches of the
    mesh are the walls. Writes the cloud (positions, d, U, omega, origId)
    and the gas fields (U.air, p, phi.air, alpha.air) at write times and the
    force and moment on each wall patch to postProcessing/wallForces.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "demCoupling.H"
#include "wallPolyPatch.H"
#include "OFstream.H"
#include "stepWatchdog.H"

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
    argList::addBoolOption
    (
        "checkScene",
        "Read and check the case (the scene, the wall patches, the particles,"
        " the gas), print the DEM set-up and exit without running or writing"
    );

    #include "setRootCaseLists.H"

    // The engine holds every particle of the case in one process: a
    // decomposed run would give each processor the whole scene and a part
    // of the mesh. Refuse it before anything is read or written.
    if (Pstream::parRun())
    {
        FatalErrorInFunction
            << "rigidDemFoam does not run in parallel yet (-parallel on "
            << Pstream::nProcs() << " processors)." << nl
            << "    Run it serially, without decomposePar and mpirun; the DEM"
            << " uses the threads of solution.threads in"
            << " constant/demProperties." << nl
            << exit(FatalError);
    }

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

    const scalar startTime = runTime.value();
    const auto startClock = std::chrono::steady_clock::now();
    // Wall seconds per simulated second, averaged over about the last
    // minute of run time (the estimate of the time left follows the
    // current pace: a bed settling runs faster than one bubbling)
    scalar pace = -1, paceClock = 0, paceTime = startTime;

    // Run time of the solver's own parts [s], for the log
    enum { timeGasSolve, timeTracking, timeVoidFraction, timeCoupling };
    List<scalar> partTimes(4, Zero);
    vector gasLostTotal(Zero);
    vector particlesReceivedTotal(Zero);

    // Seconds since the last lap: each part's run time is the laps it takes
    auto clock = std::chrono::steady_clock::now();
    const auto lap = [&clock]()
    {
        const auto now = std::chrono::steady_clock::now();
        const scalar s = std::chrono::duration<double>(now - clock).count();
        clock = now;
        return s;
    };

    while (runTime.run())
    {
        if (gas.valid())
        {
            #include "readTimeControls.H"
            scalar CoNum = gas->courantNumber();
            #include "setDeltaT.H"
        }

        ++runTime;
        watchdog.beginStep(runTime.value());
        lap();

        if (gas.valid())
        {
            watchdog.enter("setting the gas at the particles");
            coupling->setParticleGas(cloud, engine);
        }
        partTimes[timeCoupling] += lap();

        // (the engine times its own passes)
        watchdog.enter("the engine's DEM sub-steps");
        engine.evolve(runTime.deltaTValue());
        lap();

        if (gas.valid())
        {
            coupling->storeParticleDrag(engine);
        }
        partTimes[timeCoupling] += lap();

        watchdog.enter("tracking the parcels to the engine's positions");
        DynamicList<label> removedIds;
        #include "trackParcels.H"
        partTimes[timeTracking] += lap();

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

        watchdog.enter("writing the results");
        #include "copyStateToParcels.H"
        #include "writeWallLoads.H"
        #include "reportProgress.H"
        #include "writeContactHistory.H"

        if (runTime.writeTime())
        {
            #include "reportTimeShares.H"
        }

        runTime.write();
        watchdog.endStep();
    }

    #include "reportTimeShares.H"
    if (gas.valid())
    {
        Info<< "Drag momentum over the run: gas lost " << gasLostTotal
            << ", particles received " << particlesReceivedTotal << nl;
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
    Info<< nl << "Tracking: " << returnReduce(nAimedOffTotal, sumOp<label>())
        << " tracks aimed off a tet face they would have run in, "
        << returnReduce(nStuckTotal, sumOp<label>()) << " gave up ("
        << returnReduce(nPlacedTotal, sumOp<label>())
        << " placed at their position directly)" << nl;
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
