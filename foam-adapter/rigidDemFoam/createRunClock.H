// The clock of the run: the pace for the estimate of the time left
// (reportProgress.H) and the run time of the solver's own parts
// (reportTimeShares.H)
const scalar startTime = runTime.value();
const auto startClock = std::chrono::steady_clock::now();
// Wall seconds per simulated second, averaged over about the last minute of
// run time (the estimate of the time left follows the current pace: a bed
// settling runs faster than one bubbling)
scalar pace = -1, paceClock = 0, paceTime = startTime;

// Run time of the solver's own parts [s], for the log
enum { timeGasSolve, timeTracking, timeVoidFraction, timeCoupling };
List<scalar> partTimes(4, Zero);

// Seconds since the last lap: each part's run time is the laps it takes
auto clock = std::chrono::steady_clock::now();
const auto lap = [&clock]()
{
    const auto now = std::chrono::steady_clock::now();
    const scalar s = std::chrono::duration<double>(now - clock).count();
    clock = now;
    return s;
};
