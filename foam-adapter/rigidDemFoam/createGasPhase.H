// The gas phase and its coupling to the particles, when constant/demProperties
// has a gas dictionary; a DEM-only scene reads and solves no gas fields at all.
autoPtr<gasPhase> gas;
autoPtr<demCoupling> coupling;
if (engine.gasActive())
{
    Info<< "Creating the gas phase" << nl << endl;
    gas.reset(new gasPhase(mesh, g));
    coupling.reset(new demCoupling(gas(), engine));
    engine.setGasProperties(gas->rho().value(), gas->mu());
    coupling->updateVoidFraction(cloud);
}

// Drag momentum over the run [N s]: what the gas lost and what the particles
// received, for the log
vector gasLostTotal(Zero);
vector particlesReceivedTotal(Zero);
