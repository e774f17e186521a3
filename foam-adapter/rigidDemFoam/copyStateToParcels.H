// Copy the engine's state onto the parcels, for output
{
    const scalarField d(engine.diameters());
    const vectorField U(engine.velocities());
    const vectorField omega(engine.angularVelocities());
    const labelList idsNow(engine.ids());
    label maxId = -1;
    for (const label id : idsNow) maxId = max(maxId, id);
    for (const demParcel& p : cloud) maxId = max(maxId, p.origId());
    labelList idToIndex(maxId + 1, -1);
    forAll(idsNow, i) idToIndex[idsNow[i]] = i;
    for (demParcel& p : cloud)
    {
        const label i = idToIndex[p.origId()];
        if (i >= 0) p.setState(d[i], U[i], omega[i]);
    }
}
