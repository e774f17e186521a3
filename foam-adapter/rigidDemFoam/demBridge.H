/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Class
    Foam::demEngine

Description
    The Rust DEM engine seen with OpenFOAM types. This class and its .C file
    are the only places that include the cxx-generated header; everything
    else in the solver sees Foam:: types only. Arrays cross in bulk, a few
    calls per time step, never one call per particle. Any error the engine
    returns becomes a FatalError with the engine's message.

SourceFiles
    demBridge.C
    demBridgeDecomposed.C

\*---------------------------------------------------------------------------*/

#ifndef demBridge_H
#define demBridge_H

#include "dictionary.H"
#include "fileName.H"
#include "vectorField.H"
#include "scalarField.H"
#include "labelList.H"
#include "labelPair.H"
#include "polyPatch.H"
#include "faceList.H"
#include "pointField.H"

#include <memory>

namespace Foam
{

//- Run time of the engine's DEM passes so far [s], and the steps they took
struct demPassTimes
{
    scalar neighbourLists;      //!< neighbour-list builds
    scalar pairs;               //!< the pair pass, with the kicks
    scalar walls;               //!< the wall pass
    scalar stepTotals;          //!< the step totals
    scalar waiting;             //!< threads waiting in the pair pass, summed
    label threads;              //!< DEM threads
    label steps;                //!< DEM steps
    label builds;               //!< neighbour-list builds among them
};


//- A rank's ghosts and what it sent of them since the last read
struct demHaloTraffic
{
    label ghosts;               //!< ghosts held at the last step
    label messages;             //!< messages sent
    label bytes;                //!< bytes sent
    label steps;                //!< DEM steps counted
};

class demPstreamTransport;


/*---------------------------------------------------------------------------*\
                          Class demEngine Declaration
\*---------------------------------------------------------------------------*/

class demEngine
{
    // Private data

        //- The engine behind the bridge (defined in demBridge.C)
        struct handle;
        std::unique_ptr<handle> handle_;


public:

    // Constructors

        //- Construct from the scene dictionary; dictFile is its
        //  case-relative name, used in error messages
        demEngine(const dictionary& dict, const fileName& dictFile);

        //- Destructor
        ~demEngine();


    // Member Functions

        // Set-up

            //- Hand a wall patch (its points and polygon faces) to the engine
            void addWallPatch(const polyPatch& patch);

            //- Hand a wall patch as points and faces of point labels
            void addWallPatch
            (
                const word& name,
                const pointField& points,
                const faceList& faces
            );

            //- Gravitational acceleration [m/s^2]
            void setGravity(const vector& g);

            //- Create the dictionary's initial particles; returns how many
            label inject(const fileName& caseDir);

            //- Add particles read from a restart cloud
            void addParticles
            (
                const labelUList& ids,
                const UList<vector>& positions,
                const UList<scalar>& diameters,
                const UList<vector>& velocities,
                const UList<vector>& angularVelocities
            );

            //- Check the initial state, fix the DEM time step
            void finalise();

            //- finalise for one rank of a decomposed run: the time step and
            //  the reach from all ranks' particles
            void finalise(demPstreamTransport& transport);


        // Evolution

            //- Advance by deltaT [s] in DEM sub-steps
            void evolve(const scalar deltaT);

            //- Remove particles by global id; returns how many
            label removeParticles(const labelUList& ids);


        // Decomposed runs (demBridgeDecomposed.C)

            //- evolve for one rank, the ghosts exchanged through transport
            void evolve(const scalar deltaT, demPstreamTransport& transport);

            //- The particles of ids with their springs, packed for the
            //  rank that received their parcels
            List<scalar> packParticles(const labelUList& ids) const;

            //- Add the particles of packed records whose ids are wanted;
            //  returns the ids added
            labelList unpackParticles
            (
                const UList<scalar>& records,
                const labelUList& wanted
            );

            //- Take out the particles of ids, handed to other ranks (no
            //  removal from the run); returns how many
            label handOverParticles(const labelUList& ids);

            //- The ghosts' traffic since the last call
            demHaloTraffic takeHaloTraffic();


        // Access (copies)

            label size() const;
            labelList ids() const;
            tmp<vectorField> positions() const;
            tmp<vectorField> velocities() const;
            tmp<vectorField> angularVelocities() const;
            tmp<scalarField> diameters() const;

            //- Where the initial particle at index was defined
            //  (a file line or an injector), for messages
            std::string origin(const label index) const;

            //- Force [N] on each wall patch, averaged over the last evolve
            List<vector> wallForces() const;

            //- Moment about the origin [N m] on each wall patch
            List<vector> wallMoments() const;

            scalar kineticEnergy() const;
            scalar timeStep() const;
            label stepsLastEvolve() const;
            label pairContacts() const;
            label wallContacts() const;
            scalar maxOverlapFraction() const;

            //- Active models and settings, for the log
            std::string summary() const;


        // Contact history (restart files)

            //- Tangential springs [m] of the particle pairs in contact, and
            //  the global ids of each pair (two per contact)
            void pairHistory(labelList& ids, vectorField& springs) const;

            //- Tangential springs [m] of the wall contacts, with the
            //  particle's global id and the contact normal
            void wallHistory
            (
                labelList& ids,
                vectorField& normals,
                vectorField& springs
            ) const;

            //- Restore the springs of a restart (before finalise); with
            //  onlyOwn, those of particles this rank does not hold are
            //  passed over
            void setContactHistory
            (
                const labelUList& pairIds,
                const UList<vector>& pairSprings,
                const labelUList& wallIds,
                const UList<vector>& wallNormals,
                const UList<vector>& wallSprings,
                const bool onlyOwn = false
            );


        // Gas coupling (scenes with a gas dictionary)

            //- Whether the scene couples to a gas phase
            bool gasActive() const;

            //- gas.interpolation: cell or cellPoint
            word gasInterpolation() const;

            //- gas.voidFraction.method: hostCell or diffusion
            word voidFractionMethod() const;

            //- gas.voidFraction.minimum [-]
            scalar voidFractionMinimum() const;

            //- gas.voidFraction.smoothingLength [m] (0 if not given)
            scalar voidFractionSmoothingLength() const;

            //- Gas density [kg/m^3] and dynamic viscosity [Pa s]
            void setGasProperties(const scalar rho, const scalar mu);

            //- Gas velocity [m/s], pressure gradient [Pa/m] and void
            //  fraction at each particle, in the order of ids()
            void setGasState
            (
                const UList<vector>& U,
                const UList<vector>& gradP,
                const UList<scalar>& voidFraction
            );

            //- Frozen drag coefficient K [kg/s] of each particle
            tmp<scalarField> dragCoefficients() const;

            //- Drag impulse [N s] of each particle since setGasState
            tmp<vectorField> dragImpulses() const;

            //- Implicit drag part: K dU dt per particle, dU [m/s] the
            //  change of gas velocity over the fluid step dt [s]
            void applyDragCorrection(const UList<vector>& dU, const scalar dt);

            //- Summed drag and pressure-gradient impulse [N s] from the gas
            void gasMomentum(vector& drag, vector& pressure) const;

            //- Total momentum of the particles [kg m/s]
            vector momentum() const;

            //- Run time of the DEM passes so far, and the steps they took
            demPassTimes passTimes() const;
};


} // End namespace Foam

#endif

// ************************************************************************* //
