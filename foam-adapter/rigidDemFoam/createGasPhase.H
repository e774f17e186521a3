// The gas phase, when constant/demProperties has a gas dictionary; a
// DEM-only scene reads and solves no gas fields at all.
autoPtr<gasPhase> gas;
if (engine.gasActive())
{
    Info<< "Creating the gas phase" << nl << endl;
    gas.reset(new gasPhase(mesh, g, engine));
    engine.setGasProperties(gas->rho().value(), gas->mu());
    gas->updateVoidFraction(cloud);
}
