/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Class
    Foam::demPstreamTransport

Description
    The engine's reach to the other ranks of a decomposed run, through
    OpenFOAM's Pstream on the communicator of the run (so no second MPI
    binding): reductions with returnReduce, and buffers of doubles sent to
    the ranks named by the engine through PstreamBuffers. It keeps the
    wall-clock time spent in its calls: the part of a step a rank waits for
    the others or for its messages.

SourceFiles
    demPstreamTransport.C

\*---------------------------------------------------------------------------*/

#ifndef demPstreamTransport_H
#define demPstreamTransport_H

#include "demTransport.H"
#include "scalar.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class demPstreamTransport Declaration
\*---------------------------------------------------------------------------*/

class demPstreamTransport
:
    public dem::Transport
{
    // Private data

        //- Wall-clock time in the calls so far [s]
        scalar waited_;


public:

    // Constructors

        demPstreamTransport();


    // Member Functions

        //- Wall-clock time spent in the calls so far [s]
        scalar waited() const
        {
            return waited_;
        }

        std::size_t my_rank() const override;
        std::size_t n_ranks() const override;
        double min_over_ranks(double local) override;
        double max_over_ranks(double local) override;
        void exchange
        (
            rust::Slice<const double> send,
            rust::Slice<const std::size_t> sendCounts,
            rust::Vec<double>& recv,
            rust::Vec<std::size_t>& recvCounts
        ) override;

        //- Non-blocking messages of known sizes, to and from the ranks
        //  with counts only (no exchange of sizes first)
        void exchange_sized
        (
            rust::Slice<const double> send,
            rust::Slice<const std::size_t> sendCounts,
            rust::Slice<const std::size_t> recvCounts,
            rust::Vec<double>& recv
        ) override;
};


} // End namespace Foam

#endif

// ************************************************************************* //
