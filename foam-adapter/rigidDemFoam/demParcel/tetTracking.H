/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Namespace
    Foam::tetTracking

Description
    What demParcel needs to track through OpenFOAM's tet decomposition
    without ever spinning: a test for tracks that run inside a tet face,
    the directions that aim such a track off the face, and the placement
    of a particle in a cell from its position alone (no tracking).

    Why: OpenFOAM v1912 tracks a particle tet by tet (particle::trackToFace,
    which loops until a mesh face is hit, without a bound). A particle that
    lies on a tet face and moves within that face's plane has a local
    displacement across the face that is round-off: when its sign says
    "out", the face is hit after zero travel, the particle moves to the
    neighbouring tet, and there the same round-off can say "out" again, for
    ever. Every tet face lies in a mesh face or in a plane through the cell
    centre and an edge of a face's triangles, so spheres placed on mesh
    vertices, edge lines, face planes or cell centres and moving along them
    meet exactly this. A track that crosses every tet face plane of the
    cell at an angle is decided by geometry, not round-off, and ends.

    The tet decomposition is OpenFOAM's: each face is split into triangles
    from its base point (polyMesh::tetBasePtIs), each triangle with the
    cell centre is a tet.

SourceFiles
    tetTracking.C

\*---------------------------------------------------------------------------*/

#ifndef tetTracking_H
#define tetTracking_H

#include "polyMesh.H"
#include "barycentric.H"
#include "tetIndices.H"

namespace Foam
{
namespace tetTracking
{

    //- Tracks closer to parallel than this (|cos| of the angle between the
    //  track and the plane's normal) run inside the plane: the local
    //  displacement across it would be within a few round-offs of zero
    static const scalar parallelTolerance = 1e-9;

    //- A track passing this close to a plane (relative to the triangle's
    //  size) touches it
    static const scalar distanceTolerance = 1e-9;

    //- Length of an aim offset, relative to the cell size or the track,
    //  whichever is longer: far above round-off, far below any physics
    static const scalar aimOffsetLength = 1e-6;

    //- Number of aim offsets (fixed directions) tried for one track
    static const label nAimOffsets = 6;

    //- Whether the straight track from start along displacement runs
    //  inside (or within round-off of) one of the tet faces of cell celli:
    //  nearly parallel to the face's plane and touching it. roundOff [m]:
    //  the round-off of start; a track that crosses a plane by less runs
    //  in it (the crossing would be the round-off's, not the track's)
    bool runsInTetFace
    (
        const polyMesh& mesh,
        const label celli,
        const point& start,
        const vector& displacement,
        const scalar roundOff
    );

    //- The k-th aim offset, of the given length: fixed directions that are
    //  parallel to no coordinate plane, diagonal plane or to each other
    vector aimOffset(const label k, const scalar length);

    //- Barycentric coordinates of p in the tet (a, b, c, d), in OpenFOAM's
    //  order (cell centre first); false for a tet without volume
    bool barycentricIn
    (
        const point& a,
        const point& b,
        const point& c,
        const point& d,
        const point& p,
        barycentric& y
    );

    //- Whether p lies inside the tet with a margin: every barycentric
    //  coordinate above the margin
    bool insideTet
    (
        const polyMesh& mesh,
        const tetIndices& tet,
        const point& p,
        const scalar margin
    );

    //- The tet of cell celli that holds p, and p's coordinates in it,
    //  without tracking: the tet whose smallest coordinate is largest,
    //  with round-off below zero clamped. False when p is outside the cell
    //  by more than round-off.
    bool locateInCell
    (
        const polyMesh& mesh,
        const label celli,
        const point& p,
        barycentric& coordinates,
        label& tetFacei,
        label& tetPti
    );

} // End namespace tetTracking
} // End namespace Foam

#endif

// ************************************************************************* //
