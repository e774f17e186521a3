/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Class
    Foam::stepWatchdog

Description
    A thread that watches the coupling steps: a step that runs longer than
    its limit stops the run with an error naming the step and the part it
    is in (the engine's DEM sub-steps, tracking, the gas solve, ...),
    instead of spinning until a batch job's wall time runs out.

    The limit of a step is the larger of maxStepClockTime [s] (optional in
    system/controlDict, default 600) and 100 times the slowest step so far,
    so a case whose steps are slow by nature is never stopped for it.

    The watchdog cannot unwind the main thread (it is stuck); it writes its
    message to standard output and error and ends the process with exit
    status 1. Times written before the step are complete; the step in
    progress is lost.

SourceFiles
    stepWatchdog.C

\*---------------------------------------------------------------------------*/

#ifndef stepWatchdog_H
#define stepWatchdog_H

#include "Time.H"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class stepWatchdog Declaration
\*---------------------------------------------------------------------------*/

class stepWatchdog
{
    // Private data

        //- Smallest limit of one step [s] (maxStepClockTime)
        const double minLimit_;

        //- The slowest step so far [s]
        double slowest_;

        //- Limit of the current step [s]
        std::atomic<double> limit_;

        //- Clock at the start of the current step [s]; negative between steps
        std::atomic<double> stepStart_;

        //- Simulated time the current step advances to [s]
        std::atomic<double> stepTime_;

        //- What the current step is doing (a static string)
        std::atomic<const char*> where_;

        //- Stop request for the thread
        bool stop_;
        std::mutex mutex_;
        std::condition_variable wake_;

        std::thread thread_;


    // Private Member Functions

        //- Seconds on the steady clock
        static double now();

        //- The thread's loop
        void watch();

        //- Report an overrun step and end the process
        [[noreturn]] void stopRun(const double elapsed) const;


public:

    // Constructors

        //- Start watching, with the limit of system/controlDict
        explicit stepWatchdog(const Time& runTime);

        stepWatchdog(const stepWatchdog&) = delete;
        void operator=(const stepWatchdog&) = delete;


    //- Destructor: stop the thread
    ~stepWatchdog();


    // Member Functions

        //- A coupling step to the given time starts
        void beginStep(const scalar time);

        //- The step enters a part (a static string: "tracking ...")
        void enter(const char* where)
        {
            where_.store(where);
        }

        //- The step ended
        void endStep();
};


} // End namespace Foam

#endif

// ************************************************************************* //
