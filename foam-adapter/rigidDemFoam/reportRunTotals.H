// The run's totals for the log: drag momentum, particles that left, tracks
// that went astray, and the run time
if (gas.valid())
{
    Info<< "Drag momentum over the run: gas lost " << gasLostTotal
        << ", particles received " << particlesReceivedTotal << nl;
}

forAll(nLeftPerPatch, patchi)
{
    if (returnReduce(nLeftPerPatch[patchi], sumOp<label>()) > 0)
    {
        Info<< "Particles left through patch "
            << mesh.boundaryMesh()[patchi].name() << ": "
            << returnReduce(nLeftPerPatch[patchi], sumOp<label>()) << nl;
    }
}
Info<< nl << "Tracking: " << returnReduce(nAimedOffTotal, sumOp<label>())
    << " tracks aimed off a tet face they would have run in, "
    << returnReduce(nStuckTotal, sumOp<label>()) << " gave up ("
    << returnReduce(nPlacedTotal, sumOp<label>())
    << " placed at their position directly)" << nl;
Info<< nl << "Particles left through open patches: "
    << returnReduce(nLeftTotal, sumOp<label>())
    << ", leaked through walls: "
    << returnReduce(nLeakedTotal, sumOp<label>())
    << ", remaining: " << returnReduce(engine.size(), sumOp<label>()) << nl
    << "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
    << "  ClockTime = " << runTime.elapsedClockTime() << " s"
    << nl << endl;
