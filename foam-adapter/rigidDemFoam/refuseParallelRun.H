// The engine holds every particle of the case in one process: a decomposed
// run would give each processor the whole scene and a part of the mesh.
// Refuse it before anything is read or written.
if (Pstream::parRun())
{
    FatalErrorInFunction
        << "rigidDemFoam does not run in parallel yet (-parallel on "
        << Pstream::nProcs() << " processors)." << nl
        << "    Run it serially, without decomposePar and mpirun; the DEM"
        << " uses the threads of solution.threads in"
        << " constant/demProperties." << nl
        << exit(FatalError);
}
