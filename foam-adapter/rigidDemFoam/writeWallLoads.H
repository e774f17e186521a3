if (wallLoadsFilePtr.valid())
{
    const List<vector> forces(engine.wallForces());
    const List<vector> moments(engine.wallMoments());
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
