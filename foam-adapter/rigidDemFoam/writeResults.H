// The step's results: the engine's state on the parcels, the wall loads and
// the step's log line; at write times the contact springs and where the run
// time went
watchdog.enter("writing the results");
#include "copyStateToParcels.H"
#include "writeWallLoads.H"
#include "reportProgress.H"
#include "writeContactHistory.H"

if (runTime.writeTime())
{
    alphaParticles.primitiveFieldRef() = 0;
    for (const demParcel& p : cloud)
    {
        alphaParticles[p.cell()] +=
            constant::mathematical::pi/6*pow3(p.d())/mesh.V()[p.cell()];
    }
    alphaParticles.correctBoundaryConditions();

    #include "reportTimeShares.H"
    #include "reportRankBalance.H"
}
