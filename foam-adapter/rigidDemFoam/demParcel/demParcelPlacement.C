/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Description
    Parcels placed at a position without tracking: new parcels (injection)
    and the rare parcel whose track gave up.

\*---------------------------------------------------------------------------*/

#include "demParcel.H"
#include "tetTracking.H"
#include "meshSearch.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::demParcel> Foam::demParcel::New
(
    const polyMesh& mesh,
    const vector& position,
    const label celli,
    const label id,
    const scalar d,
    const vector& U,
    const vector& omega
)
{
    barycentric coordinates;
    label tetFacei = -1;
    label tetPti = -1;
    if
    (
        !tetTracking::locateInCell
        (
            mesh, celli, position, coordinates, tetFacei, tetPti
        )
    )
    {
        return autoPtr<demParcel>();
    }

    return autoPtr<demParcel>
    (
        new demParcel
        (
            mesh, coordinates, celli, tetFacei, tetPti, id, d, U, omega
        )
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::demParcel::placeStuckParcels
(
    demParcelCloud& cloud,
    trackingData& td,
    const word& timeName
)
{
    if (td.stuck.empty())
    {
        return 0;
    }

    const polyMesh& mesh = cloud.pMesh();
    const polyBoundaryMesh& patches = mesh.boundaryMesh();

    labelHashSet stuckIds(td.stuck);
    DynamicList<demParcel*> stuck(td.stuck.size());
    for (demParcel& p : cloud)
    {
        if (stuckIds.found(p.origId()))
        {
            stuck.append(&p);
        }
    }

    static label nWarnings = 0;
    static const label maxWarnings = 20;

    autoPtr<meshSearch> search;
    label nPlaced = 0;

    for (demParcel* pPtr : stuck)
    {
        demParcel& p = *pPtr;
        const point here = p.position();
        const point target = td.target(p.origId(), here);
        const label fromCell = p.cell();
        const label toCell = mesh.findCell(target);

        autoPtr<demParcel> placed;
        if (toCell >= 0)
        {
            placed = New
            (
                mesh, target, toCell, p.origId(), p.d(), p.U(), p.omega()
            );
        }

        if (placed.valid())
        {
            placed->origProc() = p.origProc();
            if (nWarnings < maxWarnings)
            {
                WarningInFunction
                    << "Time = " << timeName << ": the track of particle "
                    << p.origId() << " gave up at " << here << " in cell "
                    << fromCell << "; placed at its position " << target
                    << " in cell " << toCell << " directly" << endl;
            }
            cloud.addParticle(placed.ptr());
            ++nPlaced;
        }
        else
        {
            // The position is outside the mesh: through which boundary face?
            if (!search.valid())
            {
                search.reset(new meshSearch(mesh));
            }
            const pointIndexHit hit = search->intersection(here, target);
            const label patchi =
                hit.hit() ? patches.whichPatch(hit.index()) : -1;

            const bool isWall =
                patchi < 0 || isA<wallPolyPatch>(patches[patchi]);
            if (isWall)
            {
                td.leaked.append(p.origId());
            }
            else
            {
                td.left.append(p.origId());
                td.leftPatch.append(patchi);
            }
            if (nWarnings < maxWarnings)
            {
                const std::string beyond =
                    patchi >= 0
                  ? " beyond patch " + patches[patchi].name()
                  : " (no boundary face found between them)";
                WarningInFunction
                    << "Time = " << timeName << ": the track of particle "
                    << p.origId() << " gave up at " << here << " in cell "
                    << fromCell << ", and its position " << target
                    << " is outside the mesh" << beyond.c_str() << ": "
                    << (isWall ? "counted as leaked" : "it left")
                    << " and removed" << endl;
            }
        }

        if (nWarnings == maxWarnings)
        {
            WarningInFunction
                << "further warnings of tracks that gave up are not shown;"
                << " the log's summary counts them" << endl;
        }
        ++nWarnings;

        cloud.deleteParticle(p);
    }

    return nPlaced;
}


// ************************************************************************* //
