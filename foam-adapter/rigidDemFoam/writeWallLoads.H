// The force and moment on each wall patch this step, summed over the
// processors of a decomposed run (each rank's engine has the loads of its own
// particles), to postProcessing/wallForces
{
    List<vector> forces(engine.wallForces());
    List<vector> moments(engine.wallMoments());
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(forces, plusEqOp<vector>());
        Pstream::listCombineGather(moments, plusEqOp<vector>());
    }
    if (wallLoadsFilePtr.valid())
    {
        OFstream& os = wallLoadsFilePtr();
        os  << runTime.value();
        forAll(forces, i)
        {
            os  << tab << forces[i].x() << tab << forces[i].y() << tab
                << forces[i].z() << tab << moments[i].x() << tab
                << moments[i].y() << tab << moments[i].z();
        }
        os  << endl;
    }
}
