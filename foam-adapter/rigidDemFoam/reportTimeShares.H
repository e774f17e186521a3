// Where the run time went: gas, tracking, void fraction, DEM passes
{
    const demPassTimes dem(engine.passTimes());
    const scalar total = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - startClock
    ).count();
    const scalar known =
        partTimes[timeGasSolve] + partTimes[timeTracking]
      + partTimes[timeVoidFraction] + partTimes[timeCoupling]
      + dem.neighbourLists + dem.pairs + dem.walls + dem.stepTotals;
    const scalar t = max(total, VSMALL);

    Info<< "Run time shares (" << total << " s):"
        << " gas solve " << 100*partTimes[timeGasSolve]/t << " %,"
        << " tracking " << 100*partTimes[timeTracking]/t << " %,"
        << " void fraction " << 100*partTimes[timeVoidFraction]/t << " %,"
        << " gas-particle exchange " << 100*partTimes[timeCoupling]/t << " %,"
        << " DEM neighbour lists " << 100*dem.neighbourLists/t << " %"
        << " (" << dem.builds << " builds in " << dem.steps << " steps),"
        << " DEM pairs with the kicks " << 100*dem.pairs/t << " %,"
        << " DEM walls " << 100*dem.walls/t << " %";
    // the pair pass (pairs and walls) on several threads: how much of
    // their time in it they spent waiting for each other
    if (dem.threads > 1)
    {
        Info<< " (" << dem.threads << " threads, waiting "
            << 100*dem.waiting/max(dem.threads*(dem.pairs + dem.walls), VSMALL)
            << " % of their time in it)";
    }
    Info<< ","
        << " DEM step totals " << 100*dem.stepTotals/t << " %,"
        << " other " << 100*max(total - known, 0)/t << " %" << endl;
}
