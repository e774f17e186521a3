/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

\*---------------------------------------------------------------------------*/

#include "demParcel.H"
#include "tetTracking.H"
#include "wallPolyPatch.H"
#include "processorPolyPatch.H"
#include "coupledPolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"
#include "wedgePolyPatch.H"
#include "transform.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTemplateTypeNameAndDebug(Cloud<demParcel>, 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demParcel::demParcel
(
    const polyMesh& mesh,
    const barycentric& coordinates,
    const label celli,
    const label tetFacei,
    const label tetPti,
    const label id,
    const scalar d,
    const vector& U,
    const vector& omega
)
:
    particle(mesh, coordinates, celli, tetFacei, tetPti),
    d_(d),
    U_(U),
    omega_(omega),
    target_(position())
{
    origId() = id;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::demParcel::roundOff
(
    const point& here,
    const scalar cellSize
)
{
    // Positions come from barycentric coordinates: their round-off (a few
    // units in the last place) scales with the tet's size and with the
    // coordinates' magnitude; a thousand times that
    return 1e-13*(cellSize + mag(here));
}


bool Foam::demParcel::clearTrack
(
    const point& here,
    const vector& displacement,
    const scalar tiny
) const
{
    // Most parcels move a small part of a tet per step: a track that starts
    // and ends strictly inside the current tet touches none of its faces
    static const scalar margin = 1e-9;
    if
    (
        cmptMin(coordinates()) > margin
     && tetTracking::insideTet
        (
            mesh(), currentTetIndices(), here + displacement, margin
        )
    )
    {
        return true;
    }

    return !tetTracking::runsInTetFace
    (
        mesh(), cell(), here, displacement, tiny
    );
}


Foam::demParcel::legEnd Foam::demParcel::trackLeg
(
    demParcelCloud& cloud,
    trackingData& td,
    point& aim,
    const bool mayAimOff,
    const bool advancesStep
)
{
    for (label nFaces = 0; nFaces <= maxFaceCrossings; ++nFaces)
    {
        const point here = position();
        const scalar cellSize = cbrt(mesh().cellVolumes()[cell()]);
        const scalar tiny = roundOff(here, cellSize);
        vector displacement = aim - here;

        // A track that ends on a face leaves a remainder of round-off, in
        // any direction, after the crossing: following it would cross the
        // face back and forth
        if (mag(displacement) <= tiny)
        {
            return legEnd::reached;
        }

        if (!clearTrack(here, displacement, tiny))
        {
            if (!mayAimOff)
            {
                return legEnd::reached;
            }

            // Aim off the face, by a length far above round-off and far
            // below anything the physics or the output can see
            const scalar length =
                tetTracking::aimOffsetLength*max(cellSize, mag(displacement));
            const point aim0 = aim;
            label k = 0;
            do
            {
                if (k == tetTracking::nAimOffsets)
                {
                    return legEnd::stuck;
                }
                aim = aim0 + tetTracking::aimOffset(k++, length);
                displacement = aim - here;
            } while (!clearTrack(here, displacement, tiny));

            ++td.nAimedOff;
        }

        // (the displacement covers what is left of the step, or none of it)
        trackToAndHitFace
        (
            displacement,
            advancesStep ? 1 - stepFraction() : 0,
            cloud,
            td
        );

        if (!td.keepParticle || td.switchProcessor)
        {
            return legEnd::leftRank;
        }
        if (!onFace())
        {
            // The track ended inside the cell
            return legEnd::reached;
        }
    }

    return legEnd::stuck;
}


bool Foam::demParcel::move
(
    demParcelCloud& cloud,
    trackingData& td,
    const scalar
)
{
    td.switchProcessor = false;
    td.keepParticle = true;

    // Cloud::move moves every parcel again after a processor transfer: one
    // that reached its position this step is done
    if (stepFraction() >= 1)
    {
        return true;
    }

    // (a parcel that came from another processor in this move carries its
    // target: this rank's engine does not have its sphere yet)
    if (td.hasTarget(origId()))
    {
        target_ = td.target(origId(), position());
    }
    const point target = target_;

    // Leg 1: to the target, or to a point a millionth of a cell off it
    // where the straight track would run inside a tet face
    point aim = target;
    legEnd end = trackLeg(cloud, td, aim, true, true);

    // Leg 2: back from an aim off the target to the target itself, when
    // that track is clear (else the parcel stays within the offset of it)
    if (end == legEnd::reached && aim != target)
    {
        aim = target;
        end = trackLeg(cloud, td, aim, false, false);
    }

    if (end == legEnd::leftRank)
    {
        return td.keepParticle;
    }
    if (end == legEnd::stuck)
    {
        td.stuck.append(origId());
    }

    stepFraction() = 1;
    return true;
}


bool Foam::demParcel::hitPatch(demParcelCloud&, trackingData& td)
{
    const polyPatch& pp = mesh().boundaryMesh()[patch()];

    // Patches with their own behaviour are dispatched by particle::hitFace
    if
    (
        isA<wallPolyPatch>(pp)
     || isA<coupledPolyPatch>(pp)
     || isA<symmetryPlanePolyPatch>(pp)
     || isA<symmetryPolyPatch>(pp)
     || isA<wedgePolyPatch>(pp)
    )
    {
        return false;
    }

    // An open patch (inlet, outlet, atmosphere): the sphere leaves the domain
    td.left.append(origId());
    td.leftPatch.append(patch());
    td.keepParticle = false;
    return true;
}


void Foam::demParcel::hitProcessorPatch(demParcelCloud&, trackingData& td)
{
    td.switchProcessor = true;
}


void Foam::demParcel::hitWallPatch(demParcelCloud&, trackingData& td)
{
    td.leaked.append(origId());
    td.keepParticle = false;
}


void Foam::demParcel::transformProperties(const tensor& T)
{
    particle::transformProperties(T);
    U_ = transform(T, U_);
    omega_ = transform(T, omega_);
}


void Foam::demParcel::transformProperties(const vector& separation)
{
    particle::transformProperties(separation);
}


// ************************************************************************* //
