/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

\*---------------------------------------------------------------------------*/

#include "demPstreamTransport.H"
#include "PstreamBuffers.H"
#include "PstreamReduceOps.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include "scalarList.H"
#include "SubList.H"

#include <chrono>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Adds the wall-clock time of its scope to a total
class clockIn
{
    Foam::scalar& total_;
    const std::chrono::steady_clock::time_point start_;

public:

    explicit clockIn(Foam::scalar& total)
    :
        total_(total),
        start_(std::chrono::steady_clock::now())
    {}

    ~clockIn()
    {
        total_ += std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - start_
        ).count();
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demPstreamTransport::demPstreamTransport()
:
    waited_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::size_t Foam::demPstreamTransport::my_rank() const
{
    return std::size_t(Pstream::myProcNo());
}


std::size_t Foam::demPstreamTransport::n_ranks() const
{
    return std::size_t(Pstream::nProcs());
}


double Foam::demPstreamTransport::min_over_ranks(double local)
{
    const clockIn clock(waited_);
    return returnReduce(scalar(local), minOp<scalar>());
}


double Foam::demPstreamTransport::max_over_ranks(double local)
{
    const clockIn clock(waited_);
    return returnReduce(scalar(local), maxOp<scalar>());
}


void Foam::demPstreamTransport::exchange
(
    rust::Slice<const double> send,
    rust::Slice<const std::size_t> sendCounts,
    rust::Vec<double>& recv,
    rust::Vec<std::size_t>& recvCounts
)
{
    const clockIn clock(waited_);
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();

    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    std::size_t offset = 0;
    for (label proci = 0; proci < nProcs; ++proci)
    {
        const std::size_t n =
            proci < label(sendCounts.size()) ? sendCounts[proci] : 0;
        if (n && proci != me && offset + n <= send.size())
        {
            UOPstream os(proci, buffers);
            os  << SubList<scalar>
                (
                    UList<scalar>(const_cast<double*>(send.data()), label(send.size())),
                    label(n),
                    label(offset)
                );
        }
        offset += n;
    }

    labelList recvSizes;
    buffers.finishedSends(recvSizes);

    recvCounts.reserve(nProcs);
    for (label proci = 0; proci < nProcs; ++proci)
    {
        std::size_t n = 0;
        if (proci != me && recvSizes[proci] > 0)
        {
            UIPstream is(proci, buffers);
            const scalarList part(is);
            n = std::size_t(part.size());
            recv.reserve(recv.size() + n);
            for (const scalar x : part)
            {
                recv.push_back(x);
            }
        }
        recvCounts.push_back(n);
    }
}


void Foam::demPstreamTransport::exchange_sized
(
    rust::Slice<const double> send,
    rust::Slice<const std::size_t> sendCounts,
    rust::Slice<const std::size_t> recvCounts,
    rust::Vec<double>& recv
)
{
    const clockIn clock(waited_);
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    // (a tag of its own: these messages never meet OpenFOAM's)
    const int tag = 31415;

    std::size_t total = 0;
    for (label proci = 0; proci < nProcs && proci < label(recvCounts.size()); ++proci)
    {
        if (proci != me) total += recvCounts[proci];
    }
    recv.reserve(total);
    for (std::size_t i = 0; i < total; ++i)
    {
        recv.push_back(0);
    }

    const label startOfRequests = UPstream::nRequests();
    std::size_t offset = 0;
    for (label proci = 0; proci < nProcs && proci < label(recvCounts.size()); ++proci)
    {
        const std::size_t n = proci == me ? 0 : recvCounts[proci];
        if (n)
        {
            UIPstream::read
            (
                UPstream::commsTypes::nonBlocking,
                proci,
                reinterpret_cast<char*>(recv.data() + offset),
                std::streamsize(n*sizeof(double)),
                tag
            );
        }
        offset += n;
    }
    offset = 0;
    for (label proci = 0; proci < nProcs && proci < label(sendCounts.size()); ++proci)
    {
        const std::size_t n = sendCounts[proci];
        if (n && proci != me && offset + n <= send.size())
        {
            UOPstream::write
            (
                UPstream::commsTypes::nonBlocking,
                proci,
                reinterpret_cast<const char*>(send.data() + offset),
                std::streamsize(n*sizeof(double)),
                tag
            );
        }
        offset += n;
    }
    UPstream::waitRequests(startOfRequests);
}


// ************************************************************************* //
