/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

\*---------------------------------------------------------------------------*/

#include "demCoupling.H"
#include "interpolation.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demCoupling::demCoupling(gasPhase& gas, const demEngine& engine)
:
    mesh_(gas.mesh()),
    gas_(gas),
    dragK_
    (
        IOobject("dragK", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar(dimDensity/dimTime, Zero),
        gasPhase::cellFieldPatchTypes(mesh_)
    ),
    dragSu_
    (
        IOobject("dragSu", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedVector(dimForce/dimVolume, Zero),
        gasPhase::cellFieldPatchTypes(mesh_)
    ),
    interpolation_(engine.gasInterpolation()),
    voidFractionMethod_(engine.voidFractionMethod()),
    alphaMin_(engine.voidFractionMinimum()),
    smoothingLength_(engine.voidFractionSmoothingLength()),
    removedImpulse_(Zero),
    particleVolume_(0),
    fieldSolidVolume_(0),
    unplacedVolume_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCoupling::setParticleGas
(
    const demParcelCloud& cloud,
    demEngine& engine
)
{
    const labelList ids(engine.ids());
    label maxId = -1;
    for (const label id : ids) maxId = max(maxId, id);

    labelList idToIndex(maxId + 1, -1);
    forAll(ids, i) idToIndex[ids[i]] = i;

    startCell_.setSize(maxId + 1);
    startCell_ = -1;

    const volScalarField& alpha = gas_.alpha();
    const volVectorField gradP(fvc::grad(gas_.p())*gas_.rho());

    autoPtr<interpolation<vector>> Uinterp
    (
        interpolation<vector>::New(interpolation_, gas_.U())
    );
    // The pressure gradient always from the host cell: the gas equation
    // carries -eps grad(p) of the cell, and the particles' -V_p grad(p)
    // must be the same cell's for the two to add up to grad(p) (model A's
    // momentum balance); an interpolated gradient near a bed surface would
    // create or lose momentum
    autoPtr<interpolation<vector>> gradPinterp
    (
        interpolation<vector>::New("cell", gradP)
    );

    vectorField Up(ids.size(), Zero);
    vectorField gradPp(ids.size(), Zero);
    scalarField alphap(ids.size(), 1.0);
    label nFound = 0;
    for (const demParcel& p : cloud)
    {
        const label id = p.origId();
        const label i = id <= maxId ? idToIndex[id] : -1;
        if (i < 0) continue;
        const label celli = p.cell();
        Up[i] = Uinterp->interpolate(p.coordinates(), p.currentTetIndices());
        gradPp[i] =
            gradPinterp->interpolate(p.coordinates(), p.currentTetIndices());
        alphap[i] = alpha[celli];
        startCell_[id] = celli;
        ++nFound;
    }
    if (nFound != ids.size())
    {
        FatalErrorInFunction
            << "the engine has " << ids.size() << " particles but only "
            << nFound << " have a parcel in the cloud" << exit(FatalError);
    }
    engine.setGasState(Up, gradPp, alphap);
    removedImpulse_ = Zero;
}


void Foam::demCoupling::storeParticleDrag(const demEngine& engine)
{
    dragIds_ = engine.ids();
    dragCoeffs_ = engine.dragCoefficients();
    dragImpulses_ = engine.dragImpulses();
}


void Foam::demCoupling::setDragSource
(
    const labelUList& removedIds,
    const scalar dt
)
{
    const labelList& ids = dragIds_;
    const scalarField& K = dragCoeffs_;
    const vectorField& impulses = dragImpulses_;
    const volVectorField& U = gas_.U();

    boolList removed(startCell_.size(), false);
    for (const label id : removedIds)
    {
        if (id < removed.size()) removed[id] = true;
    }

    const scalarField& V = mesh_.V().field();
    scalarField& Kc = dragK_.primitiveFieldRef();
    vectorField& Su = dragSu_.primitiveFieldRef();
    Kc = 0;
    Su = Zero;
    removedImpulse_ = Zero;

    forAll(ids, i)
    {
        const label celli = startCell_[ids[i]];
        // every particle's impulse leaves the gas
        Su[celli] -= impulses[i]/(dt*V[celli]);
        if (removed[ids[i]])
        {
            removedImpulse_ += impulses[i];
            continue;
        }
        // those staying receive the implicit part K (U_new - U_old) later
        Kc[celli] += K[i]/V[celli];
        Su[celli] += K[i]*U[celli]/V[celli];
    }
    dragK_.correctBoundaryConditions();
    dragSu_.correctBoundaryConditions();
}


Foam::demCoupling::exchange Foam::demCoupling::correctParticles
(
    demEngine& engine,
    const scalar dt
)
{
    const labelList ids(engine.ids());
    const volVectorField& U = gas_.U();
    const vectorField& Unew = U.primitiveField();
    const vectorField& Uold = U.oldTime().primitiveField();

    vectorField dU(ids.size(), Zero);
    forAll(ids, i)
    {
        const label celli = startCell_[ids[i]];
        dU[i] = Unew[celli] - Uold[celli];
    }
    engine.applyDragCorrection(dU, dt);

    exchange result;
    vector drag, pressure;
    engine.gasMomentum(drag, pressure);
    const vector receivedHere = drag + removedImpulse_;
    result.pressure = returnReduce(pressure, sumOp<vector>());

    const scalarField& V = mesh_.V().field();
    const vector lostHere = sum
    (
        (dragK_.primitiveField()*Unew - dragSu_.primitiveField())*V*dt
    );
    result.gasLost = returnReduce(lostHere, sumOp<vector>());
    result.particlesReceived = returnReduce(receivedHere, sumOp<vector>());
    result.worstProcessor =
        returnReduce(mag(lostHere - receivedHere), maxOp<scalar>());
    return result;
}


void Foam::demCoupling::solidVolumes
(
    scalar& particles,
    scalar& field,
    scalar& unplaced
) const
{
    particles = particleVolume_;
    field = fieldSolidVolume_;
    unplaced = unplacedVolume_;
}


// ************************************************************************* //
