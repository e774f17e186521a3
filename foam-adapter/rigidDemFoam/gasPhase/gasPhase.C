/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

\*---------------------------------------------------------------------------*/

#include "gasPhase.H"
#include "extrapolatedCalculatedFvPatchField.H"
#include "findRefCell.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::word continuousPhase(const Foam::fvMesh& mesh)
{
    Foam::IOobject header
    (
        "transportProperties",
        mesh.time().constant(),
        mesh,
        Foam::IOobject::MUST_READ,
        Foam::IOobject::NO_WRITE,
        false
    );
    if (!header.typeHeaderOk<Foam::IOdictionary>(true))
    {
        FatalErrorInFunction
            << "constant/transportProperties is missing. constant/demProperties"
            << " has a gas dictionary (a CFD-DEM run), and the gas needs its"
            << " properties there, e.g." << Foam::nl
            << "    continuousPhase air;  rho.air 1.2;"
            << "  transportModel Newtonian;  nu 1.5e-05;" << Foam::nl
            << "    (or remove gas from constant/demProperties for a DEM-only"
            << " run)" << Foam::exit(Foam::FatalError);
    }
    Foam::IOdictionary transportProperties
    (
        Foam::IOobject
        (
            "transportProperties",
            mesh.time().constant(),
            mesh,
            Foam::IOobject::MUST_READ,
            Foam::IOobject::NO_WRITE,
            false
        )
    );
    if (!transportProperties.found("continuousPhase"))
    {
        FatalIOErrorInFunction(transportProperties)
            << "constant/transportProperties: entry 'continuousPhase' is"
            << " missing. A CFD-DEM scene (gas in constant/demProperties)"
            << " needs the gas phase's name, e.g." << Foam::nl
            << "    continuousPhase air;  rho.air 1.2;"
            << "  transportModel Newtonian;  nu 1.5e-05;"
            << Foam::exit(Foam::FatalIOError);
    }
    return transportProperties.get<Foam::word>("continuousPhase");
}


} // End anonymous namespace


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::wordList Foam::gasPhase::cellFieldPatchTypes(const fvMesh& mesh)
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    wordList types(patches.size());
    forAll(patches, patchi)
    {
        types[patchi] =
            polyPatch::constraintType(patches[patchi].type())
          ? patches[patchi].type()
          : zeroGradientFvPatchScalarField::typeName;
    }
    return types;
}


Foam::tensorField Foam::gasPhase::fluxToVectorInverse
(
    const fvMesh& mesh,
    const surfaceVectorField& SfHat
)
{
    const volTensorField T(fvc::surfaceSum(SfHat*mesh.Sf()));
    // A direction the mesh does not resolve (the normal of the empty
    // patches of a 2D case) has no faces: a unit diagonal there keeps the
    // tensor invertible, and the vector's component there is zero
    tensor unresolved(Zero);
    const Vector<label>& D = mesh.geometricD();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (D[d] < 0) unresolved(d, d) = 1;
    }
    tensorField result(mesh.nCells());
    forAll(result, celli)
    {
        result[celli] = inv(T[celli] + unresolved) - unresolved;
    }
    return result;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::gasPhase::gasPhase
(
    const fvMesh& mesh,
    const uniformDimensionedVectorField& g
)
:
    mesh_(mesh),
    g_(g),
    phaseName_(continuousPhase(mesh)),
    U_
    (
        IOobject
        (
            IOobject::groupName("U", phaseName_),
            mesh.time().timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        mesh
    ),
    p_
    (
        IOobject
        (
            "p",
            mesh.time().timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        mesh
    ),
    phi_
    (
        IOobject
        (
            IOobject::groupName("phi", phaseName_),
            mesh.time().timeName(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        fvc::flux(U_)
    ),
    alpha_
    (
        IOobject
        (
            IOobject::groupName("alpha", phaseName_),
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        cellFieldPatchTypes(mesh)
    ),
    alphaf_("alphaf", fvc::interpolate(alpha_)),
    alphaPhi_(IOobject::groupName("alphaPhi", phaseName_), alphaf_*phi_),
    transport_(U_, phi_),
    rho_
    (
        IOobject::groupName("rho", phaseName_),
        dimDensity,
        transport_
    ),
    turbulence_
    (
        turbulenceModel::New(alpha_, U_, alphaPhi_, phi_, transport_)
    ),
    pimple_(const_cast<fvMesh&>(mesh)),
    pRefCell_(0),
    pRefValue_(0),
    SfHat_("SfHat", mesh.Sf()/mesh.magSf()),
    fluxToVectorInv_(fluxToVectorInverse(mesh, SfHat_))
{
    setRefCell(p_, pimple_.dict(), pRefCell_, pRefValue_);
    mesh.setFluxRequired(p_.name());
    turbulence_->validate();

    if (!(rho_.value() > 0))
    {
        FatalErrorInFunction
            << "constant/transportProperties: " << rho_.name() << " = "
            << rho_.value() << " is not allowed: the gas density must be > 0"
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volVectorField> Foam::gasPhase::cellVector
(
    const surfaceScalarField& flux
) const
{
    const volVectorField sum(fvc::surfaceSum(SfHat_*flux));

    tmp<volVectorField> tresult
    (
        new volVectorField
        (
            IOobject
            (
                "cellVector(" + flux.name() + ')',
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh_,
            dimensioned<vector>(flux.dimensions()/dimArea, Zero),
            extrapolatedCalculatedFvPatchField<vector>::typeName
        )
    );
    vectorField& result = tresult.ref().primitiveFieldRef();
    forAll(result, celli)
    {
        result[celli] = fluxToVectorInv_[celli] & sum[celli];
    }
    tresult.ref().correctBoundaryConditions();
    return tresult;
}


Foam::scalar Foam::gasPhase::mu() const
{
    // Newtonian gas: uniform viscosity
    return rho_.value()*gMax(transport_.nu()().primitiveField());
}


Foam::scalar Foam::gasPhase::courantNumber() const
{
    const scalarField sumPhi
    (
        fvc::surfaceSum(mag(phi_))().primitiveField()
    );
    return 0.5*gMax(sumPhi/mesh_.V().field())*mesh_.time().deltaTValue();
}


Foam::scalar Foam::gasPhase::pressureDifference
(
    const word& patchA,
    const word& patchB
) const
{
    const label a = mesh_.boundaryMesh().findPatchID(patchA);
    const label b = mesh_.boundaryMesh().findPatchID(patchB);
    if (a < 0 || b < 0)
    {
        return 0;
    }
    const scalarField& magSfA = mesh_.magSf().boundaryField()[a];
    const scalarField& magSfB = mesh_.magSf().boundaryField()[b];
    const scalar pA =
        gSum(p_.boundaryField()[a]*magSfA)/max(gSum(magSfA), VSMALL);
    const scalar pB =
        gSum(p_.boundaryField()[b]*magSfB)/max(gSum(magSfB), VSMALL);
    return rho_.value()*(pA - pB);
}


// ************************************************************************* //
