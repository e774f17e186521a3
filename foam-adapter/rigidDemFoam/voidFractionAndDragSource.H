// The void fraction of the parcels where the tracking left them, the face
// void fraction and phase flux that follow it, and the particles' drag
// source for the gas equations.
watchdog.enter("the void fraction and the drag source");
coupling->updateVoidFraction(cloud);
alphaf = fvc::interpolate(alpha);
alphaPhi = alphaf*phi;
coupling->setDragSource(removedIds, runTime.deltaTValue());
partTimes[timeVoidFraction] += lap();
