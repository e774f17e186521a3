/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Class
    Foam::gasPhase

Description
    The continuous (gas) phase of a CFD-DEM run and its coupling to the
    particles of the DEM engine.

    Volume-averaged incompressible Navier-Stokes in the form of Xu & Yu
    (1997), "model A", with eps the void fraction (alpha.air):

        d(eps)/dt + div(eps U) = 0
        d(eps U)/dt + div(eps U U) - div(eps R) =
            - eps grad(p) + eps g - (K/rho) (U - <v>)

    p is kinematic (p/rho) as in DPMFoam; K the drag coefficient per unit
    volume [kg/m^3/s] of the particles in a cell. The pressure-velocity
    coupling uses face momentum coefficients (the face drag coefficient
    eps_f mean(K/eps)) and rebuilds the cell velocity from the face fluxes,
    so that a bed's pressure drop is the drag its particles feel (see
    solve()). Solved by PIMPLE, laminar
    or with OpenFOAM's turbulence framework (turbulenceProperties.<phase>).
    Field names follow DPMFoam: U.air, p, phi.air, alpha.air, with the phase
    name from constant/transportProperties (continuousPhase).

    Coupling, once per fluid step:
    - setParticleGas(): gas velocity (interpolated), pressure gradient and
      void fraction at each particle to the engine, which freezes each
      particle's drag coefficient K_p for the step; remembers the host cell
      of each particle.
    - (the engine runs its DEM sub-steps; parcels are tracked)
    - updateVoidFraction(): solid volume of the parcels to the mesh
      (hostCell, or diffusion-smoothed), with the minimum void fraction kept
      by moving excess solid volume to neighbouring cells: solid volume is
      conserved to round-off by both methods.
    - setDragSource(): the drag source of the gas, built from the impulse
      each particle actually received and from K_p, implicit in U.
    - solve(): PIMPLE.
    - correctParticles(): each particle receives K_p (U_new - U_old) dt of
      its host cell, the implicit part of the drag: the gas loses exactly
      the momentum the particles gain.

SourceFiles
    gasPhase.C
    gasPhaseVoidFraction.C

\*---------------------------------------------------------------------------*/

#ifndef gasPhase_H
#define gasPhase_H

#include "fvCFD.H"
#include "pimpleControl.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "demBridge.H"
#include "demParcel.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class gasPhase Declaration
\*---------------------------------------------------------------------------*/

class gasPhase
{
public:

    typedef PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>
        turbulenceModel;

    //- Momentum exchanged over the last fluid step [N s]
    struct exchange
    {
        //- Drag momentum the gas lost, from the gas fields
        vector gasLost;
        //- Drag momentum the particles received (engine and removed ones)
        vector particlesReceived;
        //- Pressure-gradient impulse on the particles [N s]
        vector pressure;
    };


private:

    // Private data

        const fvMesh& mesh_;

        const uniformDimensionedVectorField& g_;

        //- Phase name (continuousPhase in transportProperties)
        word phaseName_;

        volVectorField U_;

        volScalarField p_;

        surfaceScalarField phi_;

        //- Void fraction [-]
        volScalarField alpha_;

        surfaceScalarField alphaf_;

        surfaceScalarField alphaPhi_;

        singlePhaseTransportModel transport_;

        dimensionedScalar rho_;

        autoPtr<turbulenceModel> turbulence_;

        pimpleControl pimple_;

        label pRefCell_;

        scalar pRefValue_;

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

        //- Drag impulse of the particles removed during the step [N s]
        vector removedImpulse_;

        //- Solid volume of the particles and of the field [m^3], last update
        scalar particleVolume_;
        scalar fieldSolidVolume_;

        //- Solid volume the bounding could not place [m^3], last update
        scalar unplacedVolume_;

        //- Unit face normals, and per cell the inverse of
        //  sum_f (S_f S_f/|S_f|): the least-squares map from face fluxes to
        //  a cell vector (the mesh is static)
        const surfaceVectorField SfHat_;
        tensorField fluxToVectorInv_;


    // Private Member Functions

        //- zeroGradient on every patch but the constraint ones (empty,
        //  symmetry, processor, ...), which keep their own type
        static wordList cellFieldPatchTypes(const fvMesh& mesh);

        //- Spread solid fraction above 1 - alphaMin to neighbours,
        //  conserving its volume
        void boundSolidFraction(scalarField& alphaS);

        //- Smooth the solid fraction by one implicit diffusion step
        void smooth(volScalarField& alphaS) const;

        //- The cell vector whose face fluxes fit flux best (least squares),
        //  the reconstruction of fvc::reconstruct computed cell by cell:
        //  OpenFOAM v1912's fvc::reconstruct returned 4.7 m/s where this
        //  gives 3e-4 m/s (and an independent computation agrees) in a
        //  prism cell that snappyHexMesh cut at a tube, and the gas blew up
        tmp<volVectorField> cellVector(const surfaceScalarField& flux) const;

        //- No copy
        gasPhase(const gasPhase&) = delete;
        void operator=(const gasPhase&) = delete;


public:

    // Constructors

        //- Read the gas fields and transport properties of the case
        gasPhase
        (
            const fvMesh& mesh,
            const uniformDimensionedVectorField& g,
            const demEngine& engine
        );


    // Member Functions

        const volVectorField& U() const { return U_; }
        const volScalarField& alpha() const { return alpha_; }
        const dimensionedScalar& rho() const { return rho_; }
        const word& phaseName() const { return phaseName_; }

        //- Dynamic viscosity [Pa s]
        scalar mu() const;

        //- Courant number of the gas
        scalar courantNumber() const;

        //- Void fraction from the parcels' volumes and host cells
        void updateVoidFraction(const demParcelCloud& cloud);

        //- Gas at each particle, to the engine; remembers host cells
        void setParticleGas(const demParcelCloud& cloud, demEngine& engine);

        //- The drag source of the gas from the particles' coefficients K
        //  [kg/s] and drag impulses [N s] over the step (by global id, in
        //  the engine's order after the DEM sub-steps); particles removed
        //  by the tracking (removedIds) give their impulse only, as they
        //  receive no implicit part
        void setDragSource
        (
            const labelUList& ids,
            const UList<scalar>& K,
            const UList<vector>& impulses,
            const labelUList& removedIds,
            const scalar dt
        );

        //- Solve the gas phase (PIMPLE)
        void solve();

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

        //- Pressure drop [Pa] between the area-averaged p of two patches
        scalar pressureDifference(const word& patchA, const word& patchB) const;
};


} // End namespace Foam

#endif

// ************************************************************************* //
