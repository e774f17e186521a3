/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Description
    The engine's calls for one rank of a decomposed run: finalise and
    evolve with the ghosts exchanged through Pstream, and the particles
    handed to another rank packed and unpacked.

\*---------------------------------------------------------------------------*/

#include "demBridgeCalls.H"
#include "demPstreamTransport.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demEngine::finalise(demPstreamTransport& transport)
{
    engineCall("checking the initial state", [&]
    {
        handle_->engine->finalise_decomposed(transport);
    });
}


void Foam::demEngine::evolve
(
    const scalar deltaT,
    demPstreamTransport& transport
)
{
    engineCall("advancing the DEM", [&]
    {
        handle_->engine->evolve_decomposed(deltaT, transport);
    });
}


Foam::List<Foam::scalar> Foam::demEngine::packParticles
(
    const labelUList& ids
) const
{
    const engineFpEnvironment fpEnvironment;
    const std::vector<int64_t> id64(ids.begin(), ids.end());
    const rust::Vec<double> packed
    (
        handle_->engine->pack_particles
        (
            rust::Slice<const int64_t>(id64.data(), id64.size())
        )
    );
    List<scalar> records(label(packed.size()));
    forAll(records, i)
    {
        records[i] = packed[i];
    }
    return records;
}


Foam::labelList Foam::demEngine::unpackParticles
(
    const UList<scalar>& records,
    const labelUList& wanted
)
{
    const engineFpEnvironment fpEnvironment;
    const std::vector<int64_t> wanted64(wanted.begin(), wanted.end());
    const rust::Vec<int64_t> added
    (
        handle_->engine->unpack_particles
        (
            rust::Slice<const double>(records.cdata(), size_t(records.size())),
            rust::Slice<const int64_t>(wanted64.data(), wanted64.size())
        )
    );
    labelList ids(label(added.size()));
    forAll(ids, i)
    {
        ids[i] = label(added[i]);
    }
    return ids;
}


Foam::label Foam::demEngine::handOverParticles(const labelUList& ids)
{
    const engineFpEnvironment fpEnvironment;
    const std::vector<int64_t> id64(ids.begin(), ids.end());
    return label
    (
        handle_->engine->hand_over_particles
        (
            rust::Slice<const int64_t>(id64.data(), id64.size())
        )
    );
}


Foam::demHaloTraffic Foam::demEngine::takeHaloTraffic()
{
    const dem::HaloTraffic t = handle_->engine->take_halo_traffic();
    return demHaloTraffic
    {
        label(t.ghosts),
        label(t.messages),
        label(t.bytes),
        label(t.steps)
    };
}


// ************************************************************************* //
