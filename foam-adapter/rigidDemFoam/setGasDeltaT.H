// The fluid step follows the gas Courant number (adjustTimeStep, maxCo in
// controlDict); without gas the step of controlDict stays
if (gas.valid())
{
    #include "readTimeControls.H"
    scalar CoNum = gas->courantNumber();
    #include "setDeltaT.H"
}
