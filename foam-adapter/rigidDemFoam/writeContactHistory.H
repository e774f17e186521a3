// At write times: the tangential springs of every contact, so that a restart
// continues with them (<time>/uniform/demContactHistory; in a decomposed run
// the case's, with every rank's)
if (runTime.writeTime() && Pstream::parRun())
{
    demDecomposition::writeContactHistory(runTime, engine);
}
else if (runTime.writeTime())
{
    IOdictionary history
    (
        IOobject
        (
            "demContactHistory",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    labelList pairIds, wallIds;
    vectorField pairSprings, wallNormals, wallSprings;
    engine.pairHistory(pairIds, pairSprings);
    engine.wallHistory(wallIds, wallNormals, wallSprings);
    history.add("pairIds", pairIds);
    history.add("pairSprings", pairSprings);
    history.add("wallIds", wallIds);
    history.add("wallNormals", wallNormals);
    history.add("wallSprings", wallSprings);
    history.regIOobject::write();
}
