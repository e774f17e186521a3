// A decomposed run: the spheres whose parcels crossed to other processors in
// this step's tracking go to those processors' engines, and the spheres of
// the parcels that came here join this one's. It comes after the gas solve:
// a sphere takes the implicit drag of the cell it was in during the step
// (dragToParticles.H), which is on its old processor.
if (Pstream::parRun())
{
    watchdog.enter("handing spheres over to other processors");
    const labelList lost
    (
        demDecomposition::handOver(engine, cloud, departed, runTime.timeName())
    );
    engine.handOverParticles(departed);
    nHandedOver += departed.size();
    if (lost.size())
    {
        WarningInFunction
            << "Time = " << runTime.timeName() << ": " << lost.size()
            << " particles whose parcels left processor "
            << Pstream::myProcNo() << " reached no processor (ids "
            << flatOutput(SubList<label>(lost, min(lost.size(), 10)))
            << ") and are removed" << endl;
    }
    nLeakedTotal += lost.size();
    partTimes[timeTracking] += lap();
}
