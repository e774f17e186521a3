/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Class
    Foam::gasPhase

Description
    The continuous (gas) phase of a CFD-DEM run: its fields, transport,
    turbulence and PIMPLE controls, for the gas equations of rigidDemFoam's
    PIMPLE loop (UEqn.H, pEqn.H). They are a class's, not createFields.H's,
    because a DEM-only scene reads no gas fields at all. What passes between
    the gas and the particles is demCoupling's; the gas phase knows neither
    the engine nor the parcels.

    Volume-averaged incompressible Navier-Stokes in the form of Xu & Yu
    (1997), "model A", with eps the void fraction (alpha.air):

        d(eps)/dt + div(eps U) = 0
        d(eps U)/dt + div(eps U U) - div(eps R) =
            - eps grad(p) + eps g - (K/rho) (U - <v>)

    p is kinematic (p/rho) as in DPMFoam; K the drag coefficient per unit
    volume [kg/m^3/s] of the particles in a cell. The pressure-velocity
    coupling uses face momentum coefficients (the face drag coefficient
    eps_f mean(K/eps)) and rebuilds the cell velocity from the face fluxes,
    so that a bed's pressure drop is the drag its particles feel (UEqn.H,
    pEqn.H). Solved by PIMPLE, laminar or with OpenFOAM's turbulence
    framework (turbulenceProperties.<phase>).
    Field names follow DPMFoam: U.air, p, phi.air, alpha.air, with the phase
    name from constant/transportProperties (continuousPhase).

SourceFiles
    gasPhase.C

\*---------------------------------------------------------------------------*/

#ifndef gasPhase_H
#define gasPhase_H

#include "fvCFD.H"
#include "pimpleControl.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"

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

        //- Unit face normals, and per cell the inverse of
        //  sum_f (S_f S_f/|S_f|): the least-squares map from face fluxes to
        //  a cell vector (the mesh is static)
        const surfaceVectorField SfHat_;
        tensorField fluxToVectorInv_;


    // Private Member Functions

        //- The inverse of sum_f (S_f S_f/|S_f|) of each cell
        static tensorField fluxToVectorInverse
        (
            const fvMesh& mesh,
            const surfaceVectorField& SfHat
        );

        //- No copy
        gasPhase(const gasPhase&) = delete;
        void operator=(const gasPhase&) = delete;


public:

    // Constructors

        //- Read the gas fields and transport properties of the case
        gasPhase(const fvMesh& mesh, const uniformDimensionedVectorField& g);


    // Static Member Functions

        //- zeroGradient on every patch but the constraint ones (empty,
        //  symmetry, processor, ...), which keep their own type
        static wordList cellFieldPatchTypes(const fvMesh& mesh);


    // Member Functions

        // Access

            const fvMesh& mesh() const { return mesh_; }
            const word& phaseName() const { return phaseName_; }
            const dimensionedScalar& rho() const { return rho_; }

            const volVectorField& U() const { return U_; }
            volVectorField& U() { return U_; }

            const volScalarField& p() const { return p_; }
            volScalarField& p() { return p_; }

            surfaceScalarField& phi() { return phi_; }

            //- The void fraction, which the particles set
            const volScalarField& alpha() const { return alpha_; }
            volScalarField& alpha() { return alpha_; }

            //- The void fraction on the faces, and the phase's flux
            surfaceScalarField& alphaf() { return alphaf_; }
            surfaceScalarField& alphaPhi() { return alphaPhi_; }

            turbulenceModel& turbulence() { return *turbulence_; }
            pimpleControl& pimple() { return pimple_; }

            //- The pressure reference cell and value
            label pRefCell() const { return pRefCell_; }
            scalar pRefValue() const { return pRefValue_; }


        //- Dynamic viscosity [Pa s]
        scalar mu() const;

        //- Courant number of the gas
        scalar courantNumber() const;

        //- The cell vector whose face fluxes fit flux best (least squares),
        //  the reconstruction of fvc::reconstruct computed cell by cell:
        //  OpenFOAM v1912's fvc::reconstruct returned 4.7 m/s where this
        //  gives 3e-4 m/s (and an independent computation agrees) in a
        //  prism cell that snappyHexMesh cut at a tube, and the gas blew up
        tmp<volVectorField> cellVector(const surfaceScalarField& flux) const;

        //- Pressure drop [Pa] between the area-averaged p of two patches
        scalar pressureDifference(const word& patchA, const word& patchB) const;
};


} // End namespace Foam

#endif

// ************************************************************************* //
