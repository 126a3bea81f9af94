/*---------------------------------------------------------------------------*\
  overSedDyMFoam: two-phase sediment transport with moving rigid bodies
  on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of overSedDyMFoam.

    overSedDyMFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.  See the file LICENSE.

\*---------------------------------------------------------------------------*/

#include "rigidBodyGeometry.H"
#include "PstreamReduceOps.H"
#include "SubField.H"
#include "primitivePatch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidBodyGeometry::rigidBodyGeometry
(
    const polyMesh& mesh,
    const labelUList& patchIDs
)
:
    rigidBodyGeometry(mesh, patchIDs, mesh.points())
{}


Foam::rigidBodyGeometry::rigidBodyGeometry
(
    const polyMesh& mesh,
    const labelUList& patchIDs,
    const pointField& points
)
:
    volume_(0),
    centroid_(Zero),
    secondMoment_(Zero),
    openness_(0),
    surfaceCentre_(Zero)
{
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();

    // Face areas and centres of the patches at the given points
    PtrList<vectorField> faceAreas(pbm.size());
    PtrList<vectorField> faceCentres(pbm.size());
    for (const label patchi : patchIDs)
    {
        const primitivePatch placed
        (
            SubList<face>(mesh.faces(), pbm[patchi].size(), pbm[patchi].start()),
            points
        );
        faceAreas.set(patchi, new vectorField(placed.faceAreas()));
        faceCentres.set(patchi, new vectorField(placed.faceCentres()));
    }

    // Geometric directions: mask 1 (geometric) or 0 (empty)
    const Vector<label>& geomD = mesh.geometricD();
    vector mask(Zero);
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        mask[d] = (geomD[d] > 0 ? 1 : 0);
    }
    const scalar nD = mesh.nGeometricD();

    // Reference point x0: area-weighted patch centre (limits round-off and
    // gives the coordinate of the empty direction); closure sum of Sf
    scalar sumA = 0;
    vector sumACf(Zero);
    vector sumSf(Zero);

    for (const label patchi : patchIDs)
    {
        const vectorField& Sf = faceAreas[patchi];
        const scalarField magSf(mag(Sf));
        sumA += sum(magSf);
        sumACf += sum(magSf*faceCentres[patchi]);
        sumSf += sum(Sf);
    }

    reduce(sumA, sumOp<scalar>());
    reduce(sumACf, sumOp<vector>());
    reduce(sumSf, sumOp<vector>());

    surfaceCentre_ = sumA > 0 ? point(sumACf/sumA) : point(Zero);
    const point& x0 = surfaceCentre_;

    scalar sumV = 0;
    vector sumR(Zero);
    symmTensor sumRR(Zero);

    for (const label patchi : patchIDs)
    {
        const vectorField r(faceCentres[patchi] - x0);
        const scalarField rgSf(cmptMultiply(r, mask) & faceAreas[patchi]);

        sumV += sum(rgSf);
        sumR += sum(r*rgSf);
        sumRR += sum(sqr(r)*rgSf);
    }

    reduce(sumV, sumOp<scalar>());
    reduce(sumR, sumOp<vector>());
    reduce(sumRR, sumOp<symmTensor>());

    // Sf points into the body: minus signs
    volume_ = -sumV/nD;
    openness_ = sumA > 0 ? mag(cmptMultiply(sumSf, mask))/sumA : 0;

    centroid_ = x0;
    if (mag(volume_) > VSMALL)
    {
        const vector dx(-sumR/((nD + 1)*volume_));
        centroid_ += cmptMultiply(dx, mask);

        // About x0 in the geometric directions, then shifted to x_c
        const vector dxg(cmptMultiply(dx, mask));
        tensor S(-sumRR/(nD + 2) - volume_*sqr(dxg));

        // Empty direction of a 2-D mesh: a slab of the mesh thickness L
        // centred on the centroid
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (!mask[d])
            {
                const scalar L = mesh.bounds().span()[d];
                for (direction e = 0; e < vector::nComponents; ++e)
                {
                    S(d, e) = 0;
                }
                S(d, d) = volume_*sqr(L)/12;
            }
        }

        secondMoment_ = symm(S);
    }
}


// ************************************************************************* //
