/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Description
    Input and output of demParcel: the base particle's fields plus d, U and
    omega, written as lagrangian fields so foamToVTK and ParaView show them.

\*---------------------------------------------------------------------------*/

#include "demParcel.H"
#include "IOstreams.H"
#include "IOField.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// d_, U_, omega_ and target_ are contiguous scalars after the particle base
// (target_ crosses processors with the parcel; it is not a cloud field)
const std::size_t Foam::demParcel::sizeofFields
(
    sizeof(scalar) + 3*sizeof(vector)
);


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demParcel::demParcel
(
    const polyMesh& mesh,
    Istream& is,
    bool readFields,
    bool newFormat
)
:
    particle(mesh, is, readFields, newFormat),
    d_(0),
    U_(Zero),
    omega_(Zero),
    target_(Zero)
{
    // (target_ is read with the fields of a transfer; a parcel read from a
    // cloud file gets it from the engine at its first move. position() may
    // not be used here: a transferred parcel's cell is not yet this
    // processor's)
    if (readFields)
    {
        if (is.format() == IOstream::ASCII)
        {
            is  >> d_ >> U_ >> omega_ >> target_;
        }
        else if (!is.checkLabelSize<>() || !is.checkScalarSize<>())
        {
            // Non-native label or scalar size
            is.beginRawRead();
            readRawScalar(is, &d_);
            readRawScalar(is, U_.data(), vector::nComponents);
            readRawScalar(is, omega_.data(), vector::nComponents);
            readRawScalar(is, target_.data(), vector::nComponents);
            is.endRawRead();
        }
        else
        {
            is.read(reinterpret_cast<char*>(&d_), sizeofFields);
        }
    }

    is.check(FUNCTION_NAME);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demParcel::readFields(Cloud<demParcel>& c)
{
    const bool valid = c.size();

    particle::readFields(c);

    IOField<scalar> d(c.fieldIOobject("d", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, d);

    IOField<vector> U(c.fieldIOobject("U", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, U);

    IOField<vector> omega(c.fieldIOobject("omega", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, omega);

    label i = 0;
    for (demParcel& p : c)
    {
        p.d_ = d[i];
        p.U_ = U[i];
        p.omega_ = omega[i];
        ++i;
    }
}


void Foam::demParcel::writeFields(const Cloud<demParcel>& c)
{
    particle::writeFields(c);

    const label np = c.size();

    IOField<scalar> d(c.fieldIOobject("d", IOobject::NO_READ), np);
    IOField<vector> U(c.fieldIOobject("U", IOobject::NO_READ), np);
    IOField<vector> omega(c.fieldIOobject("omega", IOobject::NO_READ), np);

    label i = 0;
    for (const demParcel& p : c)
    {
        d[i] = p.d_;
        U[i] = p.U_;
        omega[i] = p.omega_;
        ++i;
    }

    d.write(np > 0);
    U.write(np > 0);
    omega.write(np > 0);
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

Foam::Ostream& Foam::operator<<(Ostream& os, const demParcel& p)
{
    if (os.format() == IOstream::ASCII)
    {
        os  << static_cast<const particle&>(p)
            << token::SPACE << p.d_
            << token::SPACE << p.U_
            << token::SPACE << p.omega_
            << token::SPACE << p.target_;
    }
    else
    {
        os  << static_cast<const particle&>(p);
        os.write
        (
            reinterpret_cast<const char*>(&p.d_),
            demParcel::sizeofFields
        );
    }

    os.check(FUNCTION_NAME);
    return os;
}


// ************************************************************************* //
