// The implicit part of the drag back to the particles, after the gas solve,
// and the momentum and solid-volume balances of the step for the log.
{
    watchdog.enter("the drag back to the particles");
    const demCoupling::exchange exch =
        coupling->correctParticles(engine, runTime.deltaTValue());
    partTimes[timeCoupling] += lap();

    gasLostTotal += exch.gasLost;
    particlesReceivedTotal += exch.particlesReceived;

    scalar solidParticles, solidField, solidUnplaced;
    coupling->solidVolumes(solidParticles, solidField, solidUnplaced);

    const scalar scale = max(mag(exch.gasLost), VSMALL);
    Info<< "Gas: Courant " << gas->courantNumber()
        << "  void fraction min " << gMin(gas->alpha().primitiveField())
        << "  drag momentum gas lost " << exch.gasLost
        << " particles received " << exch.particlesReceived
        << " (relative difference "
        << mag(exch.gasLost - exch.particlesReceived)/scale << ")";
    if (Pstream::parRun())
    {
        Info<< " (on the worst processor " << exch.worstProcessor/scale << ")";
    }
    Info
        << "  pressure force on particles "
        << exch.pressure/runTime.deltaTValue() << " N"
        << "  solid volume particles " << solidParticles
        << " field " << solidField
        << " (relative difference "
        << mag(solidField + solidUnplaced - solidParticles)
          /max(solidParticles, VSMALL)
        << ", unplaced " << solidUnplaced << ")" << endl;

    if (solidUnplaced > 1e-9*solidParticles)
    {
        WarningInFunction
            << "Time = " << runTime.timeName() << ": " << solidUnplaced
            << " m^3 of solid could not be placed below the void fraction"
            << " minimum " << engine.voidFractionMinimum()
            << " (constant/demProperties: gas.voidFraction.minimum)" << endl;
    }
}
