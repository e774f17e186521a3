// Where the run time went: gas, tracking, void fraction, DEM passes
{
    const List<scalar> dem(engine.passTimes());
    const labelPair counts(engine.stepCounts());
    const scalar total = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - startClock
    ).count();
    const scalar known =
        partTimes[timeGasSolve] + partTimes[timeTracking]
      + partTimes[timeVoidFraction] + partTimes[timeCoupling]
      + dem[0] + dem[1] + dem[2] + dem[3];
    const scalar t = max(total, VSMALL);

    Info<< "Run time shares (" << total << " s):"
        << " gas solve " << 100*partTimes[timeGasSolve]/t << " %,"
        << " tracking " << 100*partTimes[timeTracking]/t << " %,"
        << " void fraction " << 100*partTimes[timeVoidFraction]/t << " %,"
        << " gas-particle exchange " << 100*partTimes[timeCoupling]/t << " %,"
        << " DEM neighbour lists " << 100*dem[0]/t << " %"
        << " (" << counts.second() << " builds in " << counts.first()
        << " steps),"
        << " DEM pairs with the kicks " << 100*dem[1]/t << " %,"
        << " DEM walls " << 100*dem[2]/t << " %";
    // the pair pass (pairs and walls) on several threads: how much of
    // their time in it they spent waiting for each other
    const scalar threads = max(dem[5], scalar(1));
    if (threads > 1)
    {
        Info<< " (" << label(threads) << " threads, waiting "
            << 100*dem[4]/max(threads*(dem[1] + dem[2]), VSMALL)
            << " % of their time in it)";
    }
    Info<< ","
        << " DEM step totals " << 100*dem[3]/t << " %,"
        << " other " << 100*max(total - known, 0)/t << " %" << endl;
}
