/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

\*---------------------------------------------------------------------------*/

#include "demDecomposition.H"
#include "labelIOList.H"
#include "wallPolyPatch.H"
#include "PstreamBuffers.H"
#include "IFstream.H"
#include "Map.H"
#include "SortableList.H"
#include "globalIndex.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- decomposePar's addressing of this rank's mesh to the serial one
Foam::labelList procAddressing(const Foam::fvMesh& mesh, const Foam::word& name)
{
    using namespace Foam;
    IOobject io
    (
        name,
        mesh.facesInstance(),
        polyMesh::meshSubDir,
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<labelIOList>(true))
    {
        FatalErrorInFunction
            << io.objectPath() << " is missing." << nl
            << "    A decomposed run of rigidDemFoam numbers the wall faces"
            << " as the serial mesh does, from decomposePar's " << name
            << "." << nl
            << "    Decompose the case with decomposePar (any method)."
            << exit(FatalError);
    }
    return labelIOList(io);
}


//- Every rank's list, in rank order, on every rank
template<class T>
Foam::List<T> allGathered(const T& mine)
{
    using namespace Foam;
    List<T> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = mine;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    return all;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demDecomposition::addWallPatches
(
    const fvMesh& mesh,
    demEngine& engine
)
{
    const labelList faceAddr(procAddressing(mesh, "faceProcAddressing"));
    const labelList pointAddr(procAddressing(mesh, "pointProcAddressing"));

    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    forAll(patches, patchi)
    {
        const polyPatch& pp = patches[patchi];
        if (!isA<wallPolyPatch>(pp))
        {
            continue;
        }

        // This rank's faces by serial face and point labels, and its points
        // (a boundary face is on one rank; its label is stored plus one)
        labelList faceIds(pp.size());
        faceList faces(pp.size());
        forAll(pp, i)
        {
            faceIds[i] = mag(faceAddr[pp.start() + i]) - 1;
            const face& f = pp[i];
            face g(f.size());
            forAll(f, k)
            {
                g[k] = pointAddr[f[k]];
            }
            faces[i] = g;
        }
        labelList pointIds(pp.meshPoints().size());
        forAll(pointIds, k)
        {
            pointIds[k] = pointAddr[pp.meshPoints()[k]];
        }

        const List<labelList> allFaceIds(allGathered(faceIds));
        const List<faceList> allFaces(allGathered(faces));
        const List<labelList> allPointIds(allGathered(pointIds));
        const List<pointField> allPoints(allGathered(pp.localPoints()));

        // The faces in serial order
        DynamicList<label> serialId;
        DynamicList<labelPair> where;
        forAll(allFaceIds, proci)
        {
            forAll(allFaceIds[proci], i)
            {
                serialId.append(allFaceIds[proci][i]);
                where.append(labelPair(proci, i));
            }
        }
        SortableList<label> order(serialId);
        Map<point> coordinates(2*pointIds.size() + 16);
        forAll(allPointIds, proci)
        {
            forAll(allPointIds[proci], k)
            {
                coordinates.set(allPointIds[proci][k], allPoints[proci][k]);
            }
        }

        // Points numbered as PrimitivePatch numbers a patch's: in order of
        // first appearance in its faces
        Map<label> local(2*coordinates.size() + 16);
        DynamicList<point> points(coordinates.size());
        faceList patchFaces(order.size());
        forAll(order, j)
        {
            const labelPair& w = where[order.indices()[j]];
            const face& g = allFaces[w.first()][w.second()];
            face f(g.size());
            forAll(g, k)
            {
                const auto found = local.cfind(g[k]);
                if (found.found())
                {
                    f[k] = *found;
                }
                else
                {
                    f[k] = points.size();
                    local.insert(g[k], points.size());
                    points.append(coordinates[g[k]]);
                }
            }
            patchFaces[j] = f;
        }

        engine.addWallPatch(pp.name(), pointField(points), patchFaces);
    }
}


Foam::labelList Foam::demDecomposition::keepOwnInitialParticles
(
    const fvMesh& mesh,
    demEngine& engine
)
{
    const labelList ids(engine.ids());
    const vectorField pos(engine.positions());

    labelList cells(ids.size(), -1);
    DynamicList<label> found;
    forAll(ids, i)
    {
        cells[i] = mesh.findCell(pos[i]);
        if (cells[i] >= 0)
        {
            found.append(i);
        }
    }

    // Which rank keeps each: the lowest that found it in its cells
    const List<labelList> allFound(allGathered(labelList(found)));
    labelList keeper(ids.size(), -1);
    forAll(allFound, proci)
    {
        for (const label i : allFound[proci])
        {
            if (keeper[i] < 0)
            {
                keeper[i] = proci;
            }
        }
    }

    label nOutside = 0;
    DynamicList<label> others;
    DynamicList<label> kept;
    forAll(ids, i)
    {
        if (keeper[i] < 0)
        {
            if (nOutside < 10 && Pstream::master())
            {
                SeriousError
                    << engine.origin(i).c_str() << ": particle " << ids[i]
                    << " at " << pos[i] << " lies in the cells of no"
                    << " processor" << endl;
            }
            ++nOutside;
        }
        else if (keeper[i] == Pstream::myProcNo())
        {
            kept.append(cells[i]);
        }
        else
        {
            others.append(ids[i]);
        }
    }
    if (nOutside)
    {
        FatalErrorInFunction
            << nOutside << " of " << ids.size() << " initial particles lie"
            << " outside the mesh of every processor (the first are listed"
            << " above)." << nl
            << "    Move the injection region of constant/demProperties"
            << " (or constant/<positions file>) inside the mesh." << nl
            << exit(FatalError);
    }

    engine.removeParticles(others);
    return labelList(kept);
}


Foam::labelList Foam::demDecomposition::handOver
(
    demEngine& engine,
    const demParcelCloud& cloud,
    const labelUList& departed,
    const word& timeName
)
{
    // The parcels that arrived: in the cloud, not in the engine
    const labelList ids(engine.ids());
    label maxId = -1;
    for (const label id : ids) maxId = max(maxId, id);
    for (const demParcel& p : cloud) maxId = max(maxId, p.origId());
    boolList inEngine(maxId + 1, false);
    for (const label id : ids) inEngine[id] = true;
    DynamicList<label> arrived;
    for (const demParcel& p : cloud)
    {
        if (!inEngine[p.origId()])
        {
            arrived.append(p.origId());
        }
    }

    // The departed spheres' records to every rank that has arrivals (a
    // parcel crosses to a neighbour, or through several in one step)
    const bool anyMoved =
        returnReduce(departed.size() + arrived.size(), sumOp<label>()) > 0;
    if (!anyMoved)
    {
        return labelList();
    }
    const List<scalar> records(engine.packParticles(departed));
    const boolList wants(allGathered(bool(arrived.size())));

    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci != Pstream::myProcNo() && wants[proci] && records.size())
        {
            UOPstream os(proci, buffers);
            os << records;
        }
    }
    labelList recvSizes;
    buffers.finishedSends(recvSizes);

    DynamicList<label> taken;
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci != Pstream::myProcNo() && recvSizes[proci] > 0)
        {
            UIPstream is(proci, buffers);
            const List<scalar> theirs(is);
            taken.append(engine.unpackParticles(theirs, arrived));
        }
    }

    // A parcel that arrived without its sphere is a fault of the hand-over
    if (taken.size() != arrived.size())
    {
        labelHashSet got(taken);
        DynamicList<label> missing;
        for (const label id : arrived)
        {
            if (!got.found(id)) missing.append(id);
        }
        FatalErrorInFunction
            << "Time = " << timeName << ": processor " << Pstream::myProcNo()
            << " received the parcels of " << missing.size()
            << " particles that no processor handed over (ids "
            << flatOutput(SubList<label>(missing, min(missing.size(), 10)))
            << ")" << exit(FatalError);
    }

    // Departed spheres that no rank took: their parcels were lost
    const List<labelList> allTaken(allGathered(labelList(taken)));
    labelHashSet tookThem;
    for (const labelList& t : allTaken)
    {
        tookThem.insert(t);
    }
    DynamicList<label> lost;
    for (const label id : departed)
    {
        if (!tookThem.found(id)) lost.append(id);
    }
    return labelList(lost);
}


bool Foam::demDecomposition::readContactHistory
(
    const Time& runTime,
    demEngine& engine
)
{
    const fileName file
    (
        runTime.globalPath()/runTime.timeName()/"uniform"/"demContactHistory"
    );
    bool found = Pstream::master() && isFile(file);
    Pstream::scatter(found);
    if (!found)
    {
        return false;
    }

    // (the lists are sent, not the dictionary: a dictionary sent in binary
    // cannot be parsed into lists again)
    labelList pairIds, wallIds;
    vectorField pairSprings, wallNormals, wallSprings;
    if (Pstream::master())
    {
        IFstream is(file);
        const dictionary history(is);
        history.readEntry("pairIds", pairIds);
        history.readEntry("pairSprings", pairSprings);
        history.readEntry("wallIds", wallIds);
        history.readEntry("wallNormals", wallNormals);
        history.readEntry("wallSprings", wallSprings);
    }
    Pstream::scatter(pairIds);
    Pstream::scatter(pairSprings);
    Pstream::scatter(wallIds);
    Pstream::scatter(wallNormals);
    Pstream::scatter(wallSprings);

    engine.setContactHistory
    (
        pairIds, pairSprings, wallIds, wallNormals, wallSprings, true
    );
    return true;
}


// ************************************************************************* //
