// rigidDemFoam -checkScene: read and check the case, then stop
argList::addBoolOption
(
    "checkScene",
    "Read and check the case (the scene, the wall patches, the particles,"
    " the gas), print the DEM set-up and exit without running or writing"
);
