// Track every parcel to its sphere's new position; remove the spheres that
// left through open patches or leaked through walls from the engine too
// (their ids are left in removedIds, for the drag source). In a decomposed
// run a parcel that crossed to another processor takes its sphere along
// later in the step (departed, handOverParticles.H).
watchdog.enter("tracking the parcels to the engine's positions");
DynamicList<label> removedIds;
DynamicList<label> departed;
{
    const labelList ids(engine.ids());
    const vectorField target(engine.positions());

    label maxId = -1;
    for (const label id : ids) maxId = max(maxId, id);
    for (const demParcel& p : cloud) maxId = max(maxId, p.origId());

    labelList idToIndex(maxId + 1, -1);
    forAll(ids, i)
    {
        idToIndex[ids[i]] = i;
    }

    demParcel::trackingData td(cloud, target, idToIndex);
    cloud.move(cloud, td, runTime.deltaTValue());
    nPlacedTotal += demParcel::placeStuckParcels(cloud, td, runTime.timeName());
    nStuckTotal += td.stuck.size();
    nAimedOffTotal += td.nAimedOff;

    // Spheres the engine has but the cloud lost (tracking failures) go too;
    // in a decomposed run those are first offered to the other processors,
    // for the parcels that crossed to them
    // (parcels that came from other processors may carry higher ids)
    for (const demParcel& p : cloud) maxId = max(maxId, p.origId());
    boolList inCloud(maxId + 1, false);
    for (const demParcel& p : cloud) inCloud[p.origId()] = true;
    for (const label id : td.left) inCloud[id] = true;
    for (const label id : td.leaked) inCloud[id] = true;
    DynamicList<label> lost;
    for (const label id : ids)
    {
        if (!inCloud[id]) lost.append(id);
    }
    if (Pstream::parRun())
    {
        departed.transfer(lost);
    }

    if (td.leaked.size())
    {
        WarningInFunction
            << "Time = " << runTime.timeName() << ": " << td.leaked.size()
            << " particle centres crossed a wall face and were removed"
            << " (ids "
            << flatOutput(SubList<label>(td.leaked, min(td.leaked.size(), 10)))
            << "); the wall contact failed to hold them" << endl;
    }
    if (lost.size())
    {
        WarningInFunction
            << "Time = " << runTime.timeName() << ": " << lost.size()
            << " particles were lost by the tracking and are removed" << endl;
    }

    removedIds = td.left;
    removedIds.append(td.leaked);
    removedIds.append(lost);
    engine.removeParticles(removedIds);
    nLeftTotal += td.left.size();
    for (const label patchi : td.leftPatch)
    {
        ++nLeftPerPatch[patchi];
    }
    nLeakedTotal += td.leaked.size() + lost.size();
}
partTimes[timeTracking] += lap();
