// The gas phase's fields and controls, and the particles' drag fields, under
// the names the gas equations use (UEqn.H, pEqn.H): the gas is optional, so
// they live in gasPhase and demCoupling, not in main's scope.
volVectorField& U = gas->U();
volScalarField& p = gas->p();
surfaceScalarField& phi = gas->phi();
const volScalarField& alpha = gas->alpha();
surfaceScalarField& alphaf = gas->alphaf();
surfaceScalarField& alphaPhi = gas->alphaPhi();
const dimensionedScalar& rho = gas->rho();
gasPhase::turbulenceModel& turbulence = gas->turbulence();
pimpleControl& pimple = gas->pimple();
const label pRefCell = gas->pRefCell();
const scalar pRefValue = gas->pRefValue();
const volScalarField& dragK = coupling->dragK();
const volVectorField& dragSu = coupling->dragSu();
