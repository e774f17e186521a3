// One line per time step: time, particles, contacts, energy, estimated time left
{
    const scalar clock = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - startClock
    ).count();
    const scalar left = runTime.endTime().value() - runTime.value();
    const scalar dClock = clock - paceClock;
    const scalar dTime = runTime.value() - paceTime;
    if (dTime > 0)
    {
        // the first step carries the solvers' set-up: the pace starts after it
        if (paceTime > startTime)
        {
            const scalar now = dClock/dTime;
            pace = pace < 0 ? now : pace + (now - pace)*min(1.0, dClock/60.0);
        }
        paceClock = clock;
        paceTime = runTime.value();
    }
    const scalar eta = pace > 0 ? pace*left : 0;
    const label etaS = label(eta + 0.5);

    char etaText[32] = "-:--:--";
    if (pace > 0)
    {
        std::snprintf
        (
            etaText, sizeof(etaText), "%d:%02d:%02d",
            int(etaS/3600), int((etaS/60) % 60), int(etaS % 60)
        );
    }

    // (sums over the processors of a decomposed run)
    Info<< "Time = " << runTime.timeName()
        << "  particles " << returnReduce(engine.size(), sumOp<label>())
        << "  contacts " << returnReduce(engine.pairContacts(), sumOp<label>())
        << " + wall " << returnReduce(engine.wallContacts(), sumOp<label>())
        << "  max overlap "
        << 100*returnReduce(engine.maxOverlapFraction(), maxOp<scalar>())
        << " %"
        << "  kinetic energy "
        << returnReduce(engine.kineticEnergy(), sumOp<scalar>()) << " J"
        << "  DEM steps " << engine.stepsLastEvolve()
        << "  left " << returnReduce(nLeftTotal, sumOp<label>())
        << "  ETA " << etaText << endl;
}
