// Hand the scene, the walls and the initial particles to the engine. In a
// decomposed run each rank's engine holds the whole wall surface and the
// particles whose centres lie in the rank's cells (demDecomposition.H).

demEngine engine(demProperties, "constant/demProperties");

// How a decomposed run's engines reach each other (Pstream)
demPstreamTransport transport;

// Wall-type patches of the mesh are the walls the spheres meet
DynamicList<label> wallPatchIDs;
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    forAll(patches, patchi)
    {
        if (isA<wallPolyPatch>(patches[patchi]))
        {
            if (!Pstream::parRun())
            {
                engine.addWallPatch(patches[patchi]);
            }
            wallPatchIDs.append(patchi);
        }
    }
    if (wallPatchIDs.empty())
    {
        FatalErrorInFunction
            << "constant/polyMesh/boundary: the mesh has no patch of type wall."
            << nl << "    rigidDemFoam's spheres meet the wall-type patches;"
            << " the patches are " << patches.names()
            << " of types " << patches.types() << nl
            << "    Set 'type wall;' for the walls in blockMeshDict"
            << " (or the boundary file)." << nl
            << exit(FatalError);
    }
}

if (Pstream::parRun())
{
    demDecomposition::addWallPatches(mesh, engine);
}

engine.setGravity(g.value());

if (returnReduce(cloud.size(), sumOp<label>()) > 0)
{
    // Restart: the cloud written at the start time holds the spheres
    Info<< "Restarting from " << returnReduce(cloud.size(), sumOp<label>())
        << " particles of cloud " << cloudName << " at time "
        << runTime.timeName() << nl << endl;

    const label n = cloud.size();
    labelList ids(n);
    vectorField pos(n), U(n), omega(n);
    scalarField d(n);
    label i = 0;
    for (const demParcel& p : cloud)
    {
        ids[i] = p.origId();
        pos[i] = p.position();
        d[i] = p.d();
        U[i] = p.U();
        omega[i] = p.omega();
        ++i;
    }
    engine.addParticles(ids, pos, d, U, omega);

    // The tangential springs of the contacts, when the restart time has them
    // (in a decomposed run one file of all ranks' in the case's time
    // directory: each rank takes those of its particles)
    IOobject historyHeader
    (
        "demContactHistory",
        runTime.timeName(),
        "uniform",
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (Pstream::parRun())
    {
        if (demDecomposition::readContactHistory(runTime, engine))
        {
            Info<< "Read the contact history of " << runTime.timeName()
                << "/uniform/demContactHistory" << nl << endl;
        }
        else
        {
            Info<< "No " << runTime.timeName()
                << "/uniform/demContactHistory: contacts restart without"
                << " tangential springs" << nl << endl;
        }
    }
    else if (historyHeader.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary history(historyHeader);
        engine.setContactHistory
        (
            labelList(history.lookup("pairIds")),
            vectorField(history.lookup("pairSprings")),
            labelList(history.lookup("wallIds")),
            vectorField(history.lookup("wallNormals")),
            vectorField(history.lookup("wallSprings"))
        );
        Info<< "Read the contact history of " << runTime.timeName()
            << "/uniform/demContactHistory" << nl << endl;
    }
    else
    {
        Info<< "No " << runTime.timeName() << "/uniform/demContactHistory:"
            << " contacts restart without tangential springs" << nl << endl;
    }
}
else
{
    const label nInjected = engine.inject(runTime.globalPath());
    Info<< "Injected " << nInjected << " particles" << nl << endl;

    // Each rank keeps those in its cells (and finds that every one is in
    // some rank's)
    labelList ownCells;
    if (Pstream::parRun())
    {
        ownCells = demDecomposition::keepOwnInitialParticles(mesh, engine);
    }

    // Every sphere must start inside the mesh
    const labelList ids(engine.ids());
    const vectorField pos(engine.positions());
    const vectorField U(engine.velocities());
    const vectorField omega(engine.angularVelocities());
    const scalarField d(engine.diameters());

    label nOutside = 0;
    forAll(ids, i)
    {
        const label celli =
            Pstream::parRun() ? ownCells[i] : mesh.findCell(pos[i]);
        if (celli < 0)
        {
            if (nOutside < 10)
            {
                SeriousError
                    << engine.origin(i).c_str() << ": particle " << ids[i]
                    << " at " << pos[i] << " is outside the mesh" << endl;
            }
            ++nOutside;
            continue;
        }
        autoPtr<demParcel> p
        (
            demParcel::New(mesh, pos[i], celli, ids[i], d[i], U[i], omega[i])
        );
        if (!p.valid())
        {
            FatalErrorInFunction
                << engine.origin(i).c_str() << ": particle " << ids[i]
                << " at " << pos[i] << " lies in no tet of cell " << celli
                << ", which polyMesh::findCell gave for it: the cell's tet"
                << " decomposition is broken (run checkMesh)"
                << exit(FatalError);
        }
        cloud.addParticle(p.ptr());
    }
    if (nOutside)
    {
        FatalErrorInFunction
            << nOutside << " of " << ids.size() << " initial particles lie"
            << " outside the mesh (the first are listed above; mesh bounds "
            << mesh.bounds() << ")." << nl
            << "    Move the injection region of constant/demProperties"
            << " (or constant/<positions file>) inside the mesh." << nl
            << exit(FatalError);
    }
}

#include "createGasPhase.H"

if (Pstream::parRun())
{
    engine.finalise(transport);
}
else
{
    engine.finalise();
}

Info<< engine.summary().c_str() << nl
    << "    coupling step      : " << runTime.deltaTValue() << " s ("
    << label(std::ceil(runTime.deltaTValue()/engine.timeStep() - 1e-9))
    << " DEM steps)"
    << (gas.valid() && adjustTimeStep ? ", set by the gas Courant number" : "")
    << nl
    << "    cloud              : " << cloudName << " ("
    << returnReduce(cloud.size(), sumOp<label>()) << " parcels)" << nl << endl;

label nLeftTotal = 0;
label nLeakedTotal = 0;
// Tracks aimed off a tet face they would have run in, tracks that gave up,
// and parcels placed at their position directly after giving up
label nAimedOffTotal = 0;
label nStuckTotal = 0;
label nPlacedTotal = 0;
// Spheres this processor handed to others since the last write
label nHandedOver = 0;
// (the patches of the whole mesh: a processor has its own processor patches
// after them)
labelList nLeftPerPatch(mesh.boundaryMesh().nNonProcessor(), 0);
