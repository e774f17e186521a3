// A decomposed run's balance, at write times: each processor's particles and
// ghosts, what it sent per DEM step, the share of the run it spent in the
// exchanges (waiting for the others included), and the imbalance of the
// particles (largest over mean)
if (Pstream::parRun())
{
    const demHaloTraffic traffic(engine.takeHaloTraffic());
    const scalar clock = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - startClock
    ).count();
    const scalar steps = max(scalar(traffic.steps), 1.0);
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = scalarList
    ({
        scalar(engine.size()),
        scalar(traffic.ghosts),
        traffic.messages/steps,
        traffic.bytes/steps,
        100*transport.waited()/max(clock, VSMALL),
        scalar(nHandedOver)
    });
    nHandedOver = 0;
    Pstream::gatherList(all);

    if (Pstream::master())
    {
        scalar most = 0, sum = 0;
        Info<< "Processors: particles, ghosts, messages and bytes sent per DEM"
            << " step and spheres handed to other processors since the last"
            << " write, share of the run in exchanges" << nl;
        forAll(all, proci)
        {
            const scalarList& r = all[proci];
            Info<< "    processor" << proci << ": " << label(r[0])
                << " particles, " << label(r[1]) << " ghosts, "
                << r[2] << " messages and " << label(r[3] + 0.5)
                << " bytes per step, " << label(r[5]) << " handed over, "
                << r[4] << " % in exchanges" << nl;
            most = max(most, r[0]);
            sum += r[0];
        }
        Info<< "    imbalance (largest over mean particles): "
            << most/max(sum/all.size(), VSMALL) << nl << endl;
    }
}
