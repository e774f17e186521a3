// postProcessing/wallForces/<startTime>/wallForces.dat: force [N] and moment
// about the origin [N m] on each wall patch, averaged over each time step
autoPtr<OFstream> wallLoadsFilePtr;
if (Pstream::master())
{
    const fileName dir
    (
        runTime.globalPath()/"postProcessing"/"wallForces"/runTime.timeName()
    );
    mkDir(dir);
    wallLoadsFilePtr.reset(new OFstream(dir/"wallForces.dat"));
    OFstream& os = wallLoadsFilePtr();
    os  << "# Force [N] on each wall patch and moment about the origin [N m],"
        << " averaged over each time step" << nl
        << "# Time";
    for (const label patchi : wallPatchIDs)
    {
        const word& name = mesh.boundaryMesh()[patchi].name();
        os  << tab << name << ":Fx" << tab << name << ":Fy" << tab << name
            << ":Fz" << tab << name << ":Mx" << tab << name << ":My" << tab
            << name << ":Mz";
    }
    os  << endl;
}
