/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Class
    Foam::demDecomposition

Description
    What a decomposed run (decomposePar, mpirun -np N rigidDemFoam -parallel)
    needs beyond the engine's ghosts, using OpenFOAM's own decomposition:

    - every rank's engine holds the whole wall surface, face for face and
      point for point as the serial mesh numbers it (decomposePar's
      faceProcAddressing and pointProcAddressing), so RIGID's edge and
      vertex rules see the faces of every rank and sum a sphere's wall
      contacts in the serial order;
    - each initial particle belongs to the one rank whose cells hold its
      centre (on a face between ranks, the lower rank);
    - after the tracking, a sphere whose parcel went to another rank is
      handed to that rank's engine with its velocities, forces and springs;
    - a restart reads the one contact-history file of all ranks
      (writeContactHistory.H writes it).

SourceFiles
    demDecomposition.C

\*---------------------------------------------------------------------------*/

#ifndef demDecomposition_H
#define demDecomposition_H

#include "fvMesh.H"
#include "demBridge.H"
#include "DynamicList.H"
#include "demParcel.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class demDecomposition Declaration
\*---------------------------------------------------------------------------*/

class demDecomposition
{
public:

    //- Hand every wall patch of the whole mesh to the engine, in the
    //  serial mesh's face and point order
    static void addWallPatches(const fvMesh& mesh, demEngine& engine);

    //- Keep the engine's initial particles whose centres lie in this
    //  rank's cells; a centre in no rank's cells is a fatal error naming
    //  the particle's origin. Returns the cell of each particle kept, in
    //  the engine's new order.
    static labelList keepOwnInitialParticles
    (
        const fvMesh& mesh,
        demEngine& engine
    );

    //- After the tracking: hand the spheres whose parcels left for other
    //  ranks (departed) to them, and take those whose parcels arrived
    //  here. Returns the departed ids that no rank took (lost).
    static labelList handOver
    (
        demEngine& engine,
        const demParcelCloud& cloud,
        const labelUList& departed,
        const word& timeName
    );

    //- Read <case>/<time>/uniform/demContactHistory, when the start time
    //  has one (the master reads, every rank takes the springs of its own
    //  particles); returns whether it was there
    static bool readContactHistory(const Time& runTime, demEngine& engine);
};


} // End namespace Foam

#endif

// ************************************************************************* //
