// rigidDemFoam -checkScene: the case was read and the engine set up (the
// summary above lists the models, the contact times and the DEM step); say
// so, with the memory the set-up holds, and stop before anything is written.
{
    // Resident memory of the process after set-up (mesh, scene, neighbour
    // lists, gas fields), from the kernel: what a run starts with
    scalar residentMiB = -1;
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
    {
        if (line.compare(0, 6, "VmRSS:") == 0)
        {
            residentMiB = std::stod(line.substr(6))/1024;
        }
    }

    Info<< "Scene check (-checkScene): constant/demProperties, the "
        << wallPatchIDs.size() << " wall patches and the " << engine.size()
        << " particles are valid; nothing was run or written." << nl
        << "    memory after set-up: ";
    if (residentMiB >= 0)
    {
        Info<< label(residentMiB + 0.5) << " MiB resident (mesh, scene,"
            << " neighbour lists, gas fields)" << nl;
    }
    else
    {
        Info<< "unknown (no /proc/self/status)" << nl;
    }
    Info<< nl << "End" << nl << endl;
}
