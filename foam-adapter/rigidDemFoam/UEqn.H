// The gas momentum predictor (model A; see gasPhase.H) and the face
// coefficients and body-force fluxes the pressure corrector (pEqn.H) uses.

// The gas momentum without the drag ...
fvVectorMatrix UEqn0
(
    fvm::ddt(alpha, U) + fvm::div(alphaPhi, U)
  - fvm::Sp(fvc::ddt(alpha) + fvc::div(alphaPhi), U)
  + turbulence.divDevRhoReff(U)
);
UEqn0.relax();

// ... and with it, implicit, for the momentum predictor
fvVectorMatrix UEqn(UEqn0 + fvm::Sp(dragK/rho, U));

// Face coefficients from face-interpolated diagonals. A face's drag
// K_f u_f, with u_f = U_s/eps_f its interstitial velocity, is the
// mean of its two cells' drag K U_s/eps: K_f = eps_f mean(K/eps).
// Summed over a column, the drag the pressure carries is then the
// drag the particles feel, and the gas-particle momentum balance
// closes (with the usual interpolate(1/A), or the plain mean of K,
// the pressure under a bubbling or slugging bed carries 5-10 % less
// than the bed's weight).
const surfaceScalarField dragKf
(
    alphaf*fvc::interpolate(dragK/alpha)
);
const surfaceScalarField rAUf
(
    "Dp",
    1.0/(fvc::interpolate(UEqn0.A()) + dragKf/rho)
);

// Body forces as face fluxes: the explicit drag and eps g
const surfaceScalarField phiForces
(
    rAUf*(fvc::flux(dragSu/rho) + alphaf*(g & mesh.Sf()))
);

if (pimple.momentumPredictor())
{
    solve
    (
        UEqn
     ==
        gas->cellVector
        (
            phiForces/rAUf - alphaf*fvc::snGrad(p)*mesh.magSf()
        )
    );
}
