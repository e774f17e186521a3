/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Class
    Foam::demCoupling

Description
    What passes between the gas phase and the particles of the DEM engine,
    both ways; the gas phase itself (gasPhase) knows neither the engine nor
    the parcels.

    Once per fluid step:
    - setParticleGas(): gas velocity (interpolated), pressure gradient and
      void fraction at each particle to the engine, which freezes each
      particle's drag coefficient K_p for the step; remembers the host cell
      of each particle.
    - (the engine runs its DEM sub-steps)
    - storeParticleDrag(): K_p and the drag impulse each particle received,
      taken before the tracking removes any particle.
    - (the parcels are tracked)
    - updateVoidFraction(): solid volume of the parcels to the mesh
      (hostCell, or diffusion-smoothed), with the minimum void fraction kept
      by moving excess solid volume to neighbouring cells: solid volume is
      conserved to round-off by both methods.
    - setDragSource(): the drag source of the gas, built from the impulse
      each particle actually received and from K_p, implicit in U.
    - (the gas is solved: UEqn.H, pEqn.H)
    - correctParticles(): each particle receives K_p (U_new - U_old) dt of
      its host cell, the implicit part of the drag: the gas loses exactly
      the momentum the particles gain.

SourceFiles
    demCoupling.C
    demCouplingVoidFraction.C

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_H
#define demCoupling_H

#include "gasPhase.H"
#include "demBridge.H"
#include "demParcel.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class demCoupling Declaration
\*---------------------------------------------------------------------------*/

class demCoupling
{
public:

    //- Momentum exchanged over the last fluid step [N s]
    struct exchange
    {
        //- Drag momentum the gas lost, from the gas fields
        vector gasLost;
        //- Drag momentum the particles received (engine and removed ones)
        vector particlesReceived;
        //- Pressure-gradient impulse on the particles [N s]
        vector pressure;
        //- The largest |gas lost - particles received| of one processor
        //  (each couples its own particles to its own cells)
        scalar worstProcessor;
    };


private:

    // Private data

        const fvMesh& mesh_;

        gasPhase& gas_;

        //- Drag coefficient of the particles per unit volume [kg/m^3/s]
        volScalarField dragK_;

        //- Explicit part of the drag source [N/m^3]
        volVectorField dragSu_;

        //- Coupling settings from the engine (gas in demProperties)
        word interpolation_;
        word voidFractionMethod_;
        scalar alphaMin_;
        scalar smoothingLength_;

        //- Host cell of each particle id at the start of the fluid step
        //  (-1: none)
        labelList startCell_;

        //- The particles after the DEM sub-steps (global ids, the engine's
        //  order), their drag coefficients K [kg/s] and drag impulses [N s]
        labelList dragIds_;
        scalarField dragCoeffs_;
        vectorField dragImpulses_;

        //- Drag impulse of the particles removed during the step [N s]
        vector removedImpulse_;

        //- Solid volume of the particles and of the field [m^3], last update
        scalar particleVolume_;
        scalar fieldSolidVolume_;

        //- Solid volume the bounding could not place [m^3], last update
        scalar unplacedVolume_;


    // Private Member Functions

        //- Spread solid fraction above 1 - alphaMin to neighbours,
        //  conserving its volume
        void boundSolidFraction(scalarField& alphaS);

        //- Smooth the solid fraction by one implicit diffusion step
        void smooth(volScalarField& alphaS) const;

        //- No copy
        demCoupling(const demCoupling&) = delete;
        void operator=(const demCoupling&) = delete;


public:

    // Constructors

        //- Couple the gas to the engine with the engine's gas settings
        demCoupling(gasPhase& gas, const demEngine& engine);


    // Member Functions

        //- Drag coefficient of the particles per unit volume [kg/m^3/s]
        const volScalarField& dragK() const { return dragK_; }

        //- Explicit part of the drag source [N/m^3]
        const volVectorField& dragSu() const { return dragSu_; }

        //- Void fraction of the gas from the parcels' volumes and host cells
        void updateVoidFraction(const demParcelCloud& cloud);

        //- Gas at each particle, to the engine; remembers host cells
        void setParticleGas(const demParcelCloud& cloud, demEngine& engine);

        //- What the gas gave each particle over the DEM sub-steps, before
        //  the tracking removes any
        void storeParticleDrag(const demEngine& engine);

        //- The drag source of the gas from the stored coefficients and
        //  impulses; particles removed by the tracking (removedIds) give
        //  their impulse only, as they receive no implicit part
        void setDragSource(const labelUList& removedIds, const scalar dt);

        //- Implicit drag to the particles; returns the momentum balance
        exchange correctParticles(demEngine& engine, const scalar dt);

        //- Solid volume of particles and field and what bounding left
        //  unplaced [m^3], for the log
        void solidVolumes
        (
            scalar& particles,
            scalar& field,
            scalar& unplaced
        ) const;
};


} // End namespace Foam

#endif

// ************************************************************************* //
