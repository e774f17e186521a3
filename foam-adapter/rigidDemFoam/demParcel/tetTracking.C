/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

\*---------------------------------------------------------------------------*/

#include "tetTracking.H"
#include "polyMeshTetDecomposition.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// Whether the track from x0 along d runs inside the plane of the triangle
// (a, b, c): nearly parallel to it and touching it, to within the round-off
// of x0. across2 is the square of the largest crossing of a plane that
// counts as running in it, (parallelTolerance |d| + roundOff)^2. The common
// answer, "crosses at an angle", costs a cross and two dot products.
bool runsInPlane
(
    const point& a,
    const point& b,
    const point& c,
    const point& x0,
    const vector& d,
    const scalar across2,
    const scalar roundOff
)
{
    const vector n = (b - a) ^ (c - a);
    const scalar nd = n & d;
    const scalar nn = magSqr(n);
    if (nd*nd > across2*nn)
    {
        return false;
    }

    const scalar size = max(mag(b - a), mag(c - a));
    if (!(nn > sqr(SMALL*size*size)) || !(nn > VSMALL))
    {
        // A triangle without area spans no plane (and no tet)
        return false;
    }

    // Distance from the plane at both ends of the track
    const scalar magN = Foam::sqrt(nn);
    const scalar h0 = (n & (x0 - a))/magN;
    const scalar h1 = h0 + nd/magN;
    return
        h0*h1 <= 0
     || min(mag(h0), mag(h1))
     <= tetTracking::distanceTolerance*size + roundOff;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions  * * * * * * * * * * * * * * * //

bool Foam::tetTracking::runsInTetFace
(
    const polyMesh& mesh,
    const label celli,
    const point& start,
    const vector& displacement,
    const scalar roundOff
)
{
    const scalar magD = mag(displacement);
    if (!(magD > VSMALL))
    {
        return false;
    }

    const point& centre = mesh.cellCentres()[celli];
    const pointField& points = mesh.points();
    const scalar across2 = sqr(parallelTolerance*magD + roundOff);
    const auto inPlane = [&](const point& a, const point& b, const point& c)
    {
        return runsInPlane(a, b, c, start, displacement, across2, roundOff);
    };

    for (const label facei : mesh.cells()[celli])
    {
        const face& f = mesh.faces()[facei];
        const label n = f.size();
        const label base = max(label(0), mesh.tetBasePtIs()[facei]);
        const point& pBase = points[f[base]];

        // The tets of this face are (centre, base, k, k + 1): their faces
        // are the face's triangles and the planes through the centre and
        // each triangle edge, that is the polygon's edges and the base
        // point's diagonals
        for (label k = 1; k < n; ++k)
        {
            const point& pk = points[f[(base + k) % n]];

            // centre, base point and point k: the polygon edges at the base
            // point (k = 1, n - 1) and the diagonals (2 <= k <= n - 2)
            if (inPlane(centre, pBase, pk))
            {
                return true;
            }

            if (k < n - 1)
            {
                const point& pNext = points[f[(base + k + 1) % n]];

                // the face's triangle k, and the polygon edge (k, k + 1)
                if (inPlane(pBase, pk, pNext) || inPlane(centre, pk, pNext))
                {
                    return true;
                }
            }
        }
    }

    return false;
}


Foam::vector Foam::tetTracking::aimOffset(const label k, const scalar length)
{
    // Components of distinct irrational ratios: no two alike, none zero
    static const scalar r2 = std::sqrt(2.0);
    static const scalar r3 = std::sqrt(3.0);
    static const scalar r5 = std::sqrt(5.0);
    static const vector directions[nAimOffsets] =
    {
        vector(1, r2, r3),
        vector(r3, -1, r2),
        vector(-r2, r3, 1),
        vector(r5, r3, -1),
        vector(-1, -r5, r2),
        vector(r2, -r3, -r5)
    };

    const vector& u = directions[k % nAimOffsets];
    return (length/mag(u))*u;
}


bool Foam::tetTracking::barycentricIn
(
    const point& a,
    const point& b,
    const point& c,
    const point& d,
    const point& p,
    barycentric& y
)
{
    const vector ab = b - a;
    const vector ac = c - a;
    const vector ad = d - a;
    const vector ap = p - a;

    const scalar volume6 = ab & (ac ^ ad);
    const scalar size = max(max(mag(ab), mag(ac)), mag(ad));
    if (!(mag(volume6) > SMALL*size*size*size) || !std::isnormal(volume6))
    {
        return false;
    }

    const scalar yb = (ap & (ac ^ ad))/volume6;
    const scalar yc = (ab & (ap ^ ad))/volume6;
    const scalar yd = (ab & (ac ^ ap))/volume6;
    y = barycentric(1 - yb - yc - yd, yb, yc, yd);
    return true;
}


bool Foam::tetTracking::insideTet
(
    const polyMesh& mesh,
    const tetIndices& tet,
    const point& p,
    const scalar margin
)
{
    const triFace tri(tet.faceTriIs(mesh, false));
    const pointField& points = mesh.points();

    barycentric y;
    return
        barycentricIn
        (
            mesh.cellCentres()[tet.cell()],
            points[tri[0]], points[tri[1]], points[tri[2]],
            p, y
        )
     && cmptMin(y) > margin;
}


bool Foam::tetTracking::locateInCell
(
    const polyMesh& mesh,
    const label celli,
    const point& p,
    barycentric& coordinates,
    label& tetFacei,
    label& tetPti
)
{
    const pointField& points = mesh.points();
    const point& centre = mesh.cellCentres()[celli];

    scalar best = -GREAT;
    for
    (
        const tetIndices& tet
      : polyMeshTetDecomposition::cellTetIndices(mesh, celli)
    )
    {
        const triFace tri(tet.faceTriIs(mesh, false));
        barycentric y;
        if
        (
            barycentricIn
            (
                centre, points[tri[0]], points[tri[1]], points[tri[2]], p, y
            )
         && cmptMin(y) > best
        )
        {
            best = cmptMin(y);
            coordinates = y;
            tetFacei = tet.face();
            tetPti = tet.tetPt();
        }
    }

    // Outside every tet by more than round-off: not in this cell
    if (best < -1e-9)
    {
        return false;
    }

    for (direction i = 0; i < barycentric::nComponents; ++i)
    {
        coordinates[i] = max(scalar(0), coordinates[i]);
    }
    coordinates /= cmptSum(coordinates);
    return true;
}


// ************************************************************************* //
