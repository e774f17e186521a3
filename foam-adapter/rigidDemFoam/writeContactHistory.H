// At write times: the tangential springs of every contact, so that a restart
// continues with them. One file, <case>/<time>/uniform/demContactHistory, in
// the case's own time directory (not a processor's), where a restart on any
// number of processors, or serially, and reconstructPar find it. In a
// decomposed run the master gathers and writes every processor's springs;
// each pair comes from the processor that holds its particle of lower id.
if (runTime.writeTime())
{
    const label me = Pstream::myProcNo();
    List<labelList> pairIds(Pstream::nProcs()), wallIds(Pstream::nProcs());
    List<vectorField> pairSprings(Pstream::nProcs());
    List<vectorField> wallNormals(Pstream::nProcs());
    List<vectorField> wallSprings(Pstream::nProcs());
    engine.pairHistory(pairIds[me], pairSprings[me]);
    engine.wallHistory(wallIds[me], wallNormals[me], wallSprings[me]);
    Pstream::gatherList(pairIds);
    Pstream::gatherList(pairSprings);
    Pstream::gatherList(wallIds);
    Pstream::gatherList(wallNormals);
    Pstream::gatherList(wallSprings);

    if (Pstream::master())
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
        history.add
        (
            "pairIds",
            ListListOps::combine<labelList>(pairIds, accessOp<labelList>())
        );
        history.add
        (
            "pairSprings",
            ListListOps::combine<vectorField>
            (
                pairSprings, accessOp<vectorField>()
            )
        );
        history.add
        (
            "wallIds",
            ListListOps::combine<labelList>(wallIds, accessOp<labelList>())
        );
        history.add
        (
            "wallNormals",
            ListListOps::combine<vectorField>
            (
                wallNormals, accessOp<vectorField>()
            )
        );
        history.add
        (
            "wallSprings",
            ListListOps::combine<vectorField>
            (
                wallSprings, accessOp<vectorField>()
            )
        );

        const fileName dir
        (
            runTime.globalPath()/runTime.timeName()/"uniform"
        );
        mkDir(dir);
        OFstream os(dir/"demContactHistory");
        history.writeHeader(os);
        history.writeData(os);
        IOobject::writeEndDivider(os);
    }
}
