// The gas at each particle to the engine, for the drag of its DEM sub-steps
if (gas.valid())
{
    watchdog.enter("setting the gas at the particles");
    coupling->setParticleGas(cloud, engine);
}
partTimes[timeCoupling] += lap();
