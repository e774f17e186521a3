/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Class
    Foam::demParcel

Description
    An OpenFOAM particle that follows one DEM sphere of the Rust engine.

    The engine owns the physics; the parcel carries a copy of the sphere's
    diameter, velocity and angular velocity for output, and is moved to the
    engine's new position with OpenFOAM's barycentric tracking, so its host
    cell is always known, processor transfer happens inside Cloud::move,
    and a sphere that leaves through an open (non-wall) patch is removed.
    A centre that reaches a wall face has leaked through the wall: it is
    removed and counted, never silently kept.

    Every track ends (see tetTracking.H for why OpenFOAM's alone may not):
    a track that would run inside a tet face is aimed a millionth of a
    cell off it, then steps back to the engine's position; a parcel that
    still crosses more than maxFaceCrossings faces in one step is placed
    at its position directly afterwards (placeStuckParcels), and one whose
    position is outside the mesh is counted as having left or leaked.

    The parcel's origId is the engine's global particle id.

SourceFiles
    demParcel.C
    demParcelIO.C
    demParcelPlacement.C

\*---------------------------------------------------------------------------*/

#ifndef demParcel_H
#define demParcel_H

#include "particle.H"
#include "Cloud.H"
#include "IOstream.H"
#include "autoPtr.H"
#include "DynamicList.H"

namespace Foam
{

class demParcel;
typedef Cloud<demParcel> demParcelCloud;

Ostream& operator<<(Ostream&, const demParcel&);

/*---------------------------------------------------------------------------*                          Class demParcel Declaration
\*---------------------------------------------------------------------------*/

class demParcel
:
    public particle
{
    // Private data

        //- Diameter [m]
        scalar d_;

        //- Velocity [m/s]
        vector U_;

        //- Angular velocity [rad/s]
        vector omega_;

        //- Where the tracking takes the parcel this step [m]: the engine's
        //  position of its sphere, carried across a processor boundary to
        //  the rank that goes on tracking it
        vector target_;


public:

    friend class Cloud<demParcel>;

    //- What the tracking needs: the engine's target positions, and the
    //  lists of parcels that left the domain
    class trackingData
    :
        public particle::trackingData
    {
        //- Target position of each parcel, indexed by global id [m]
        const UList<vector>& target_;

        //- Index into target_ of each global id (-1: not on the engine)
        const labelUList& idToIndex_;

    public:

        //- Global ids that left through an open patch
        DynamicList<label> left;

        //- Patch each of those left through
        DynamicList<label> leftPatch;

        //- Global ids whose centre crossed a wall face (leaks)
        DynamicList<label> leaked;

        //- Global ids whose track gave up (placed directly afterwards)
        DynamicList<label> stuck;

        //- Tracks aimed off a tet face they would have run in
        label nAimedOff = 0;

        trackingData
        (
            const demParcelCloud& cloud,
            const UList<vector>& target,
            const labelUList& idToIndex
        )
        :
            particle::trackingData(cloud),
            target_(target),
            idToIndex_(idToIndex)
        {}

        //- Target position of the parcel with global id
        //  (its own position when the engine does not have it)
        const vector& target(const label id, const vector& here) const
        {
            const label i = id < idToIndex_.size() ? idToIndex_[id] : -1;
            return i >= 0 ? target_[i] : here;
        }

        //- Whether this rank's engine has the sphere of global id
        bool hasTarget(const label id) const
        {
            return id < idToIndex_.size() && idToIndex_[id] >= 0;
        }
    };


    // Static data

        //- Size in bytes of the fields
        static const std::size_t sizeofFields;

        //- Most mesh faces a parcel crosses in one step before its track
        //  is given up and it is placed at its position directly
        static const label maxFaceCrossings = 10000;


private:

    // Private Member Functions

        //- How a leg of a track ended
        enum class legEnd { reached, leftRank, stuck };

        //- The round-off of a parcel's position here, in a cell of the
        //  given size [m]: a displacement below it needs no tracking (a
        //  sphere at rest; what is left of a track after it ended on a
        //  face, in any direction), and a track across a plane by less than
        //  it runs in the plane
        static scalar roundOff(const point& here, const scalar cellSize);

        //- Whether the straight track along displacement from here (the
        //  parcel's position, of round-off tiny) is decided by
        //  geometry: it stays inside the current tet, or it runs in no tet
        //  face of the current cell
        bool clearTrack
        (
            const point& here,
            const vector& displacement,
            const scalar tiny
        ) const;

        //- Track to aim face by face. With mayAimOff, a track that would
        //  run inside a tet face moves aim off it (aim is changed);
        //  without, such a leg is not taken (reached, where it stands).
        //  advancesStep: the leg covers the rest of the step (else none).
        legEnd trackLeg
        (
            demParcelCloud& cloud,
            trackingData& td,
            point& aim,
            const bool mayAimOff,
            const bool advancesStep
        );


public:


    // Constructors

        //- Construct in a known tet of a known cell, with the engine's id
        demParcel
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
        );

        //- A parcel at a position in a known cell, placed in its tet from
        //  the position alone (particle's own constructor from a position
        //  tracks there from the cell centre, and such a track can spin).
        //  Null when the position is not in the cell.
        static autoPtr<demParcel> New
        (
            const polyMesh& mesh,
            const vector& position,
            const label celli,
            const label id,
            const scalar d,
            const vector& U,
            const vector& omega
        );

        //- Construct from Istream
        demParcel
        (
            const polyMesh& mesh,
            Istream& is,
            bool readFields = true,
            bool newFormat = true
        );

        //- Construct and return a clone
        virtual autoPtr<particle> clone() const
        {
            return autoPtr<particle>(new demParcel(*this));
        }

        //- Factory class to read-construct particles used for parallel transfer
        class iNew
        {
            const polyMesh& mesh_;

        public:

            iNew(const polyMesh& mesh)
            :
                mesh_(mesh)
            {}

            autoPtr<demParcel> operator()(Istream& is) const
            {
                return autoPtr<demParcel>::New(mesh_, is, true);
            }
        };


    // Member Functions

        // Access

            scalar d() const { return d_; }
            const vector& U() const { return U_; }
            const vector& omega() const { return omega_; }

        // Edit

            //- Copy the engine's state of this sphere
            void setState(const scalar d, const vector& U, const vector& omega)
            {
                d_ = d;
                U_ = U;
                omega_ = omega;
            }


        // Tracking

            //- Track to the engine's position of this sphere
            bool move(demParcelCloud&, trackingData&, const scalar);

            //- After Cloud::move: place the parcels whose track gave up
            //  (td.stuck) at their positions directly, with a warning naming
            //  the particle, the time and the cells; a position outside the
            //  mesh is a sphere that left (open patch) or leaked (wall).
            //  Returns the number placed.
            static label placeStuckParcels
            (
                demParcelCloud& cloud,
                trackingData& td,
                const word& timeName
            );


        // Patch interactions

            //- Open patches: leave, and say where
            bool hitPatch(demParcelCloud& cloud, trackingData& td);

            //- Processor patches: hand over to the neighbour rank
            void hitProcessorPatch(demParcelCloud& cloud, trackingData& td);

            //- Wall patches: the centre crossed a wall (a leak)
            void hitWallPatch(demParcelCloud& cloud, trackingData& td);

            //- Transform the physical properties across a cyclic or processor boundary
            virtual void transformProperties(const tensor& T);

            //- Transform the physical properties across a separated boundary
            virtual void transformProperties(const vector& separation);


        // I-O

            static void readFields(Cloud<demParcel>& c);

            static void writeFields(const Cloud<demParcel>& c);


    // Ostream Operator

        friend Ostream& operator<<(Ostream&, const demParcel&);
};


} // End namespace Foam

#endif

// ************************************************************************* //
