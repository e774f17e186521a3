/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Description
    What the two source files of demEngine share: the engine handle, the
    calls with floating-point traps off and errors turned into FatalError,
    and the conversions of arrays (included by demBridge.C and
    demBridgeDecomposed.C only).

\*---------------------------------------------------------------------------*/

#ifndef demBridgeCalls_H
#define demBridgeCalls_H
#include "demBridge.H"
#include "dictionaryToJson.H"
#include "error.H"

#include "rust/cxx.h"
#include "dem-bridge/src/lib.rs.h"

#include <cfenv>

// Vectors cross the bridge as flat xyz arrays of doubles.
static_assert
(
    sizeof(Foam::vector) == 3*sizeof(double),
    "rigidDemFoam needs a double-precision (WM_DP) OpenFOAM"
);

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Floating-point traps off while the engine runs, restored afterwards.
//  OpenFOAM traps division by zero and invalid operations (FOAM_SIGFPE);
//  compiled Rust assumes the default, untrapped environment and may compute
//  a quotient it then discards (a speculated branch). The engine checks its
//  own results for non-finite values. Its worker threads are created inside
//  the first call, so they inherit the untrapped environment too.
class engineFpEnvironment
{
    std::fenv_t saved_;

public:

    engineFpEnvironment()
    {
        std::feholdexcept(&saved_);
    }

    ~engineFpEnvironment()
    {
        std::fesetenv(&saved_);
    }
};

//- Report an engine error as OpenFOAM's fatal error and stop. The engine's
//  message names the file and entry; 'stage' says what the solver was doing.
[[noreturn]] void engineFailed(const char* stage, const rust::Error& e)
{
    Foam::FatalError
        << e.what() << Foam::nl
        << "    (rigidDemFoam: " << stage << ")" << Foam::nl
        << Foam::exit(Foam::FatalError);
    std::abort();   // not reached: exit(FatalError) does not return
}

//- One call into the engine: floating-point traps off while it runs, and
//  an engine error reported as OpenFOAM's fatal error naming the stage
template<class Call>
auto engineCall(const char* stage, Call&& call) -> decltype(call())
{
    const engineFpEnvironment fpEnvironment;
    try
    {
        return call();
    }
    catch (const rust::Error& e)
    {
        engineFailed(stage, e);
    }
}


inline rust::Slice<const double> flat(const Foam::UList<Foam::vector>& v)
{
    return rust::Slice<const double>
    (
        v.size() ? v.cdata()->cdata() : nullptr,
        size_t(3*v.size())
    );
}

inline Foam::tmp<Foam::vectorField> toVectorField(rust::Slice<const double> xyz)
{
    const Foam::label n = Foam::label(xyz.size()/3);
    Foam::tmp<Foam::vectorField> tfld(new Foam::vectorField(n));
    Foam::vectorField& fld = tfld.ref();
    for (Foam::label i = 0; i < n; ++i)
    {
        fld[i] = Foam::vector(xyz[3*i], xyz[3*i + 1], xyz[3*i + 2]);
    }
    return tfld;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Private Data * * * * * * * * * * * * * * //

struct Foam::demEngine::handle
{
    rust::Box<dem::Engine> engine;

    explicit handle(rust::Box<dem::Engine>&& e)
    :
        engine(std::move(e))
    {}
};

#endif

// ************************************************************************* //
