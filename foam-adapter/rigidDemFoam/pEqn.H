// The pressure corrector of the volume-averaged gas: the face fluxes from
// the momentum coefficients of UEqn.H, the pressure, then the cell velocity
// rebuilt from the fluxes.
{
    const volVectorField H0("H0", UEqn0.H());

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        rAUf*fvc::flux(H0) + alphaf*rAUf*fvc::ddtCorr(U, phi)
    );

    // Patches that fix the velocity fix the flux
    {
        surfaceScalarField::Boundary& phib = phiHbyA.boundaryFieldRef();
        forAll(phib, patchi)
        {
            if (!U.boundaryField()[patchi].assignable())
            {
                phib[patchi] =
                    U.boundaryField()[patchi]
                  & mesh.Sf().boundaryField()[patchi];
            }
        }
    }

    if (p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
    }

    phiHbyA += phiForces;

    // The drag of the half cells next to the boundary: the flux there is
    // the patch velocity's, so HbyA carries no drag, and a fixedFluxPressure
    // inlet under a bed would see none of it
    {
        surfaceScalarField::Boundary& phib = phiHbyA.boundaryFieldRef();
        forAll(phib, patchi)
        {
            if (phib[patchi].coupled()) continue;
            phib[patchi] -=
                rAUf.boundaryField()[patchi]
               *dragKf.boundaryField()[patchi]/rho.value()
               *(
                    U.boundaryField()[patchi]
                  & mesh.Sf().boundaryField()[patchi]
                );
        }
    }

    // The pressure diffusivity of the eps-weighted gradient
    const surfaceScalarField Dp("Dp", alphaf*rAUf);

    constrainPressure(p, U, phiHbyA, Dp);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(alphaf*Dp, p)
         ==
            fvc::ddt(alpha) + fvc::div(alphaf*phiHbyA)
        );

        pEqn.setReference(pRefCell, pRefValue);

        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux()/alphaf;

            p.relax();

            // The cell velocity rebuilt from the conservative face fluxes
            // (superficial, then divided by the cell's void fraction; exact
            // for one-dimensional flow). The usual HbyA + rAU*reconstruct(...)
            // follows the cell-averaged pressure gradient, which in a bed
            // (drag large and changing from cell to cell, or next to an
            // inlet) differs from the flux by tens of per cent, and the drag
            // the particles feel would follow it.
            U = gas->cellVector(alphaf*phi)/alpha;
            U.correctBoundaryConditions();
        }
    }
    alphaPhi = alphaf*phi;
}
