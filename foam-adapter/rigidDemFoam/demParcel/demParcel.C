/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

\*---------------------------------------------------------------------------*/

#include "demParcel.H"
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
    const vector& position,
    const label celli,
    const label id,
    const scalar d,
    const vector& U,
    const vector& omega
)
:
    particle(mesh, position, celli),
    d_(d),
    U_(U),
    omega_(omega)
{
    origId() = id;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::demParcel::move
(
    demParcelCloud& cloud,
    trackingData& td,
    const scalar trackTime
)
{
    td.switchProcessor = false;
    td.keepParticle = true;

    const vector target = td.target(origId(), position());

    // A sphere that has not moved (a fixed bed, a sphere at rest) needs no
    // tracking; zero displacement from a tet vertex (a cell centre) would
    // not advance the step fraction
    if (mag(target - position()) <= 1e-12*d_)
    {
        stepFraction() = 1;
        return td.keepParticle;
    }

    while (td.keepParticle && !td.switchProcessor && stepFraction() < 1)
    {
        // The remaining displacement, over the remaining fraction of the step;
        // recomputed after every face so a processor hand-over resumes exactly.
        const scalar f = 1 - stepFraction();
        trackToAndHitFace(target - position(), f, cloud, td);
    }

    return td.keepParticle;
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
