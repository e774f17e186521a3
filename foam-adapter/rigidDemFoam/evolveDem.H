// The engine's DEM sub-steps over the fluid step (the engine times its own
// passes), then what the gas gave each particle, taken before the tracking
// removes any
watchdog.enter("the engine's DEM sub-steps");
if (Pstream::parRun())
{
    engine.evolve(runTime.deltaTValue(), transport);
}
else
{
    engine.evolve(runTime.deltaTValue());
}
lap();

if (gas.valid())
{
    coupling->storeParticleDrag(engine);
}
partTimes[timeCoupling] += lap();
