/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Class
    Foam::superficialInletVelocityFvPatchVectorField

Description
    Gas inlet given by its superficial velocity U_s (volume flow per unit
    area, a Function1 of time: constant, table, ...). The solver's U is the
    interstitial velocity, so the patch value is U_s/alpha with alpha the
    void fraction at the patch: the volume flow in is U_s times the area
    whatever the particles next to the inlet do. The way to feed a bed
    resting on a porous distributor.

Usage
    \verbatim
    inlet
    {
        type                 superficialInletVelocity;
        superficialVelocity  table ((0 (0 0 0)) (1 (0 0 0.5)));   // [m/s]
        alpha                alpha.air;     // optional, this is the default
        value                uniform (0 0 0);
    }
    \endverbatim

SourceFiles
    superficialInletVelocityFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef superficialInletVelocityFvPatchVectorField_H
#define superficialInletVelocityFvPatchVectorField_H

#include "fixedValueFvPatchFields.H"
#include "Function1.H"

namespace Foam
{

class superficialInletVelocityFvPatchVectorField
:
    public fixedValueFvPatchVectorField
{
    // Private data

        //- Superficial velocity against time [m/s]
        autoPtr<Function1<vector>> superficialVelocity_;

        //- Name of the void-fraction field
        word alphaName_;


public:

    //- Runtime type information
    TypeName("superficialInletVelocity");


    // Constructors

        superficialInletVelocityFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        superficialInletVelocityFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        superficialInletVelocityFvPatchVectorField
        (
            const superficialInletVelocityFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        superficialInletVelocityFvPatchVectorField
        (
            const superficialInletVelocityFvPatchVectorField&
        );

        superficialInletVelocityFvPatchVectorField
        (
            const superficialInletVelocityFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new superficialInletVelocityFvPatchVectorField(*this)
            );
        }

        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new superficialInletVelocityFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- Set U = U_s(t)/alpha
        virtual void updateCoeffs();

        virtual void write(Ostream&) const;
};


} // End namespace Foam

#endif

// ************************************************************************* //
