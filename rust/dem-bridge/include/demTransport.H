/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).

Class
    dem::Transport

Description
    What the engine of one rank of a decomposed run calls to reach the other
    ranks: reductions and an exchange of flat buffers of doubles. The solver
    implements it with OpenFOAM's Pstream (demPstreamTransport); this header
    has no OpenFOAM type, so that the bridge's generated code compiles
    without OpenFOAM. The engine calls it from the solver's main thread only.

\*---------------------------------------------------------------------------*/

#ifndef demTransport_H
#define demTransport_H

#include "rust/cxx.h"

#include <cstddef>

namespace dem
{

class Transport
{
public:

    virtual ~Transport() = default;

    //- This rank's number, from 0
    virtual std::size_t my_rank() const = 0;

    //- Number of ranks
    virtual std::size_t n_ranks() const = 0;

    //- Smallest and largest of local over the ranks
    virtual double min_over_ranks(double local) = 0;
    virtual double max_over_ranks(double local) = 0;

    //- Send send[offset(q) .. offset(q) + sendCounts[q]) to each rank q
    //  (none when the count is 0; this rank's own part is not sent); on
    //  return recv holds what each rank q sent, recvCounts[q] values each,
    //  in rank order
    virtual void exchange
    (
        rust::Slice<const double> send,
        rust::Slice<const std::size_t> sendCounts,
        rust::Vec<double>& recv,
        rust::Vec<std::size_t>& recvCounts
    ) = 0;

    //- exchange when the counts each rank sends this one are known
    //  (recvCounts[q], 0 for this rank): recv holds them in rank order
    virtual void exchange_sized
    (
        rust::Slice<const double> send,
        rust::Slice<const std::size_t> sendCounts,
        rust::Slice<const std::size_t> recvCounts,
        rust::Vec<double>& recv
    ) = 0;
};

} // End namespace dem

#endif

// ************************************************************************* //
