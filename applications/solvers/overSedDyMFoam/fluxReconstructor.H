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

Class
    Foam::fluxReconstructor

Description
    Cell vectors from face fluxes, the least-squares reconstruction

        U_c = (sum_f n_f Sf_f)^-1 . sum_f n_f phi_f

    as fvc::reconstruct, with the inverse tensor kept between mesh motions
    (it is reused by every pressure corrector) and the directions that the
    mesh does not solve (empty, wedge) removed explicitly, cell by cell.

\*---------------------------------------------------------------------------*/

#ifndef fluxReconstructor_H
#define fluxReconstructor_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "fvcSurfaceIntegrate.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fluxReconstructor
{
    // Private Data

        const fvMesh& mesh_;

        //- (sum_f n_f Sf_f)^-1 per cell, solved directions only
        tensorField inverse_;

        //- The inverse tensors are out of date (the mesh moved)
        bool outOfDate_;


public:

    explicit fluxReconstructor(const fvMesh& mesh)
    :
        mesh_(mesh),
        outOfDate_(true)
    {}

    //- The mesh has moved: recompute the inverse tensors at the next use
    void meshMoved()
    {
        outOfDate_ = true;
    }

    //- Recompute the inverse tensors if the mesh moved since the last call
    void update()
    {
        if (!outOfDate_)
        {
            return;
        }
        outOfDate_ = false;

        const surfaceVectorField SfHat(mesh_.Sf()/mesh_.magSf());
        const tensorField sumNSf
        (
            fvc::surfaceSum(SfHat*mesh_.Sf())().primitiveField()
        );

        const Vector<label>& solutionD = mesh_.solutionD();

        inverse_.setSize(sumNSf.size());
        forAll(sumNSf, celli)
        {
            tensor t(sumNSf[celli]);
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (solutionD[d] == -1)
                {
                    for (direction e = 0; e < vector::nComponents; ++e)
                    {
                        t(d, e) = 0;
                        t(e, d) = 0;
                    }
                    t(d, d) = 1;
                }
            }
            inverse_[celli] = inv(t);
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (solutionD[d] == -1)
                {
                    inverse_[celli](d, d) = 0;
                }
            }
        }
    }

    //- Reconstructed cell vectors (zero-gradient boundary values)
    tmp<volVectorField> operator()(const surfaceScalarField& flux)
    {
        update();

        const surfaceVectorField SfHat(mesh_.Sf()/mesh_.magSf());

        tmp<volVectorField> tU
        (
            new volVectorField
            (
                IOobject
                (
                    "reconstruct(" + flux.name() + ')',
                    mesh_.time().timeName(),
                    mesh_
                ),
                mesh_,
                dimensionedVector(flux.dimensions()/dimArea, Zero),
                extrapolatedCalculatedFvPatchField<vector>::typeName
            )
        );
        volVectorField& U = tU.ref();

        U.primitiveFieldRef() =
            inverse_ & fvc::surfaceSum(SfHat*flux)().primitiveField();
        U.correctBoundaryConditions();

        return tU;
    }
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
