/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

\*---------------------------------------------------------------------------*/

#include "stepWatchdog.H"
#include "Pstream.H"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

double Foam::stepWatchdog::now()
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now().time_since_epoch()
    ).count();
}


void Foam::stepWatchdog::watch()
{
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_)
    {
        // Look often enough to stop within a tenth of the limit over it
        const double period = std::min(1.0, 0.1*limit_.load());
        wake_.wait_for(lock, std::chrono::duration<double>(period));

        const double start = stepStart_.load();
        if (!stop_ && start >= 0)
        {
            const double elapsed = now() - start;
            if (elapsed > limit_.load())
            {
                stopRun(elapsed);
            }
        }
    }
}


void Foam::stepWatchdog::stopRun(const double elapsed) const
{
    char text[1024];
    std::snprintf
    (
        text, sizeof(text),
        "\n--> FOAM FATAL ERROR: (rigidDemFoam's step watchdog%s)\n"
        "    The coupling step to Time = %.9g has run %.3g s, over its"
        " limit of %.3g s\n"
        "    (the larger of maxStepClockTime in system/controlDict, %.3g s,"
        " and 100 times the slowest step so far, %.3g s).\n"
        "    It is in: %s.\n"
        "    Stopping: the times written before this step are complete."
        " If this case's steps are\n"
        "    this slow by nature, raise maxStepClockTime.\n\n",
        Pstream::parRun()
      ? (" on rank " + std::to_string(Pstream::myProcNo())).c_str()
      : "",
        stepTime_.load(), elapsed, limit_.load(), minLimit_, slowest_,
        where_.load()
    );

    // The main thread is stuck: write past OpenFOAM's streams
    std::fputs(text, stdout);
    std::fflush(stdout);
    std::fputs(text, stderr);
    std::fflush(stderr);
    std::_Exit(1);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::stepWatchdog::stepWatchdog(const Time& runTime)
:
    minLimit_
    (
        runTime.controlDict().lookupOrDefault<scalar>("maxStepClockTime", 600)
    ),
    slowest_(0),
    limit_(minLimit_),
    stepStart_(-1),
    stepTime_(runTime.value()),
    where_("starting"),
    stop_(false)
{
    if (!(minLimit_ > 0) || !std::isfinite(minLimit_))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "maxStepClockTime " << minLimit_ << " is not allowed: it is"
            << " the wall-clock limit of one coupling step [s] and must be"
            << " > 0 (default 600)" << nl << exit(FatalIOError);
    }

    thread_ = std::thread(&stepWatchdog::watch, this);
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::stepWatchdog::~stepWatchdog()
{
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::stepWatchdog::beginStep(const scalar time)
{
    stepTime_.store(time);
    where_.store("starting the step");
    stepStart_.store(now());
}


void Foam::stepWatchdog::endStep()
{
    const double elapsed = now() - stepStart_.load();
    stepStart_.store(-1);
    where_.store("between steps");

    std::lock_guard<std::mutex> lock(mutex_);
    slowest_ = std::max(slowest_, elapsed);
    limit_.store(std::max(minLimit_, 100*slowest_));
}


// ************************************************************************* //
