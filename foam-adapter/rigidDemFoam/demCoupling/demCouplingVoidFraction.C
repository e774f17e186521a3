/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Description
    Void fraction from the parcels: each sphere's volume goes to the cell
    holding its centre (hostCell, the method of the seed paper); method
    diffusion then smooths that field by one implicit diffusion step whose
    length is gas.voidFraction.smoothingLength (for cells not much larger
    than the particles). Both conserve the solid volume: the diffusion has
    zero flux through every boundary, and the bound at the minimum void
    fraction moves excess solid volume to neighbouring cells instead of
    clipping it.

\*---------------------------------------------------------------------------*/

#include "demCoupling.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCoupling::smooth(volScalarField& alphaS) const
{
    // One backward-Euler step of d(alphaS)/dtau = D laplacian(alphaS) with
    // D tau = L^2/2: a point source spreads with standard deviation about L
    const dimensionedScalar Dtau
    (
        "Dtau",
        dimArea,
        0.5*sqr(smoothingLength_)
    );
    const volScalarField alphaS0("alphaS0", alphaS);

    fvScalarMatrix smoothing
    (
        fvm::Sp(dimensionedScalar("one", dimless, 1.0), alphaS)
      - fvm::laplacian(Dtau, alphaS)
     ==
        alphaS0
    );

    // Converged tightly: the solid volume is conserved to the residual
    dictionary solverControls;
    solverControls.add("solver", "PCG");
    solverControls.add("preconditioner", "DIC");
    solverControls.add("tolerance", 1e-15);
    solverControls.add("relTol", 0.0);
    solverControls.add("maxIter", 1000);
    smoothing.solve(solverControls);
}


void Foam::demCoupling::boundSolidFraction(scalarField& alphaS)
{
    const scalar maxSolid = 1 - alphaMin_;
    const scalarField& V = mesh_.V().field();
    const labelListList& cellCells = mesh_.cellCells();

    // Sweeps push the excess outwards: to neighbours with room in
    // proportion to their room, or, where all are full, on to all of them
    for (label sweep = 0; sweep < 200; ++sweep)
    {
        bool moved = false;
        forAll(alphaS, celli)
        {
            if (alphaS[celli] <= maxSolid) continue;

            const labelList& nbrs = cellCells[celli];
            if (nbrs.empty()) continue;

            const scalar excess = (alphaS[celli] - maxSolid)*V[celli];
            scalar room = 0;
            for (const label n : nbrs)
            {
                room += max(maxSolid - alphaS[n], 0)*V[n];
            }
            if (room > 0)
            {
                const scalar share = min(excess, room)/room;
                scalar given = 0;
                for (const label n : nbrs)
                {
                    const scalar dv = share*max(maxSolid - alphaS[n], 0)*V[n];
                    alphaS[n] += dv/V[n];
                    given += dv;
                }
                alphaS[celli] -= given/V[celli];
            }
            else
            {
                const scalar each = excess/nbrs.size();
                for (const label n : nbrs)
                {
                    alphaS[n] += each/V[n];
                }
                alphaS[celli] = maxSolid;
            }
            moved = true;
        }
        if (!moved) break;
    }

    // What could not be placed is clipped, and reported in the log
    unplacedVolume_ = 0;
    forAll(alphaS, celli)
    {
        if (alphaS[celli] > maxSolid)
        {
            unplacedVolume_ += (alphaS[celli] - maxSolid)*V[celli];
            alphaS[celli] = maxSolid;
        }
    }
    reduce(unplacedVolume_, sumOp<scalar>());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCoupling::updateVoidFraction(const demParcelCloud& cloud)
{
    volScalarField alphaS
    (
        IOobject
        (
            "alphaSolid",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensionedScalar(dimless, Zero),
        gasPhase::cellFieldPatchTypes(mesh_)
    );

    const scalarField& V = mesh_.V().field();
    scalarField& solid = alphaS.primitiveFieldRef();
    particleVolume_ = 0;
    for (const demParcel& p : cloud)
    {
        const scalar volume = constant::mathematical::pi/6*pow3(p.d());
        solid[p.cell()] += volume/V[p.cell()];
        particleVolume_ += volume;
    }
    reduce(particleVolume_, sumOp<scalar>());

    if (voidFractionMethod_ == "diffusion")
    {
        alphaS.correctBoundaryConditions();
        smooth(alphaS);
    }

    boundSolidFraction(alphaS.primitiveFieldRef());
    fieldSolidVolume_ = gSum(alphaS.primitiveField()*V);

    volScalarField& alpha = gas_.alpha();
    alpha.primitiveFieldRef() = 1 - alphaS.primitiveField();
    alpha.correctBoundaryConditions();
}


// ************************************************************************* //
