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
    Foam::oversetFaceInterpolation

Description
    Mass-flux interpolation at the fringe of an overset mesh (the
    massFluxInterpolation option of the PIMPLE dictionary).

    On a face between an interpolated cell and a calculated cell of the
    same zone, the flux built from the two cell values does not see the
    other zone.  Here the velocity at the face centre is interpolated from
    the donor cells of the other zone that contain the face centre (the cell
    and its neighbours, inverse-distance weights, cell-point interpolation
    inside each) and the face-normal component of the interpolated cell's
    HbyA is set so that the linear face value matches it:

        HbyA_i.n = 2 U_face.n - HbyA_c.n        (i interpolated, c calculated)

    The donor stencils are built once per mesh motion (meshMoved()) and
    reused for both phases and all pressure correctors.

SourceFiles
    (header only, part of overSedDyMFoam)

\*---------------------------------------------------------------------------*/

#ifndef oversetFaceInterpolation_H
#define oversetFaceInterpolation_H

#include "fvMesh.H"
#include "volFields.H"
#include "fvMeshSubset.H"
#include "cellCellStencilObject.H"
#include "interpolationCellPoint.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class oversetFaceInterpolation
{
    // Private Data

        const fvMesh& mesh_;

        //- The stencils are out of date (the mesh moved)
        bool outOfDate_;

        //- Fringe faces: interpolated cell | calculated cell
        DynamicList<label> faces_;
        DynamicList<label> receptors_;
        DynamicList<label> calculated_;

        //- Donor cells of the other zone and their weights, per fringe face
        DynamicList<labelList> donors_;
        DynamicList<scalarField> weights_;


    // Private Member Functions

        void build()
        {
            faces_.clear();
            receptors_.clear();
            calculated_.clear();
            donors_.clear();
            weights_.clear();

            const cellCellStencilObject& overlap = Stencil::New(mesh_);
            const labelList& cellTypes = overlap.cellTypes();
            const labelIOList& zoneID = overlap.zoneID();
            const label nZones = gMax(zoneID) + 1;

            PtrList<fvMeshSubset> zoneMeshes(nZones);
            forAll(zoneMeshes, zonei)
            {
                zoneMeshes.set(zonei, new fvMeshSubset(mesh_, zonei, zoneID));
            }

            for (label facei = 0; facei < mesh_.nInternalFaces(); ++facei)
            {
                const label own = mesh_.faceOwner()[facei];
                const label nei = mesh_.faceNeighbour()[facei];

                label receptor = -1;
                label calc = -1;
                if
                (
                    cellTypes[own] == cellCellStencil::INTERPOLATED
                 && cellTypes[nei] == cellCellStencil::CALCULATED
                )
                {
                    receptor = own;
                    calc = nei;
                }
                else if
                (
                    cellTypes[own] == cellCellStencil::CALCULATED
                 && cellTypes[nei] == cellCellStencil::INTERPOLATED
                )
                {
                    receptor = nei;
                    calc = own;
                }
                else
                {
                    continue;
                }

                const point& fc = mesh_.faceCentres()[facei];

                for (label zonei = 0; zonei < nZones; ++zonei)
                {
                    if (zonei == zoneID[receptor])
                    {
                        continue;
                    }

                    const fvMesh& zoneMesh = zoneMeshes[zonei].subMesh();
                    const label donor = zoneMesh.findCell(fc);
                    if (donor == -1)
                    {
                        continue;
                    }

                    labelList stencil(zoneMesh.cellCells()[donor]);
                    stencil.append(donor);

                    scalarField w(stencil.size());
                    forAll(stencil, i)
                    {
                        w[i] =
                            1/max
                            (
                                mag(zoneMesh.cellCentres()[stencil[i]] - fc),
                                ROOTVSMALL
                            );
                        stencil[i] = zoneMeshes[zonei].cellMap()[stencil[i]];
                    }
                    w /= sum(w);

                    faces_.append(facei);
                    receptors_.append(receptor);
                    calculated_.append(calc);
                    donors_.append(stencil);
                    weights_.append(w);
                    break;
                }
            }
        }


public:

    explicit oversetFaceInterpolation(const fvMesh& mesh)
    :
        mesh_(mesh),
        outOfDate_(true)
    {}

    //- The mesh has moved: rebuild the stencils at the next use
    void meshMoved()
    {
        outOfDate_ = true;
    }

    //- Correct the face-normal component of HbyA in the interpolated cells
    //- of the fringe faces
    void correct(volVectorField& HbyA)
    {
        if (outOfDate_)
        {
            build();
            outOfDate_ = false;
        }

        // All face values from the unmodified field first: a receptor may
        // also be a donor of another fringe face
        const interpolationCellPoint<vector> interpolator(HbyA);
        vectorField Uface(faces_.size(), Zero);
        forAll(faces_, i)
        {
            const point& fc = mesh_.faceCentres()[faces_[i]];
            forAll(donors_[i], j)
            {
                Uface[i] +=
                    weights_[i][j]*interpolator.interpolate(fc, donors_[i][j]);
            }
        }

        const vectorField& Sf = mesh_.Sf();
        const scalarField& magSf = mesh_.magSf();
        vectorField& HbyAcells = HbyA.primitiveFieldRef();

        forAll(faces_, i)
        {
            const label facei = faces_[i];
            const vector n(Sf[facei]/magSf[facei]);
            vector& Ur = HbyAcells[receptors_[i]];
            const vector& Uc = HbyAcells[calculated_[i]];

            Ur += n*(2*(Uface[i] & n) - (Uc & n) - (Ur & n));
        }
    }
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
