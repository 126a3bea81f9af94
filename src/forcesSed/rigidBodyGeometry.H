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
    Foam::rigidBodyGeometry

Description
    Volume, centroid and second moments of the body enclosed by a set of
    patches (the face-area vectors Sf point into the body), from the
    divergence theorem restricted to the nD geometric directions of the mesh
    (x0: area-weighted patch centre, r = Cf - x0, ()_g geometric part):

    \verbatim
        V                 = -1/nD     sum_f r_g & Sf
        V (x_c - x0)_i    = -1/(nD+1) sum_f r_i (r_g & Sf)
        int r_i r_j dV    = -1/(nD+2) sum_f r_i r_j (r_g & Sf)   (i, j in g)
    \endverbatim

    The values are exact for the polyhedral surface of the patches.  In a
    one-cell-deep 2-D mesh the body is the slab inside the domain: the empty
    coordinate of the centroid is the patches' mean, and the second moment
    along the empty direction is V L^2/12 with L the mesh thickness.

SourceFiles
    rigidBodyGeometry.C

\*---------------------------------------------------------------------------*/

#ifndef rigidBodyGeometry_H
#define rigidBodyGeometry_H

#include "polyMesh.H"
#include "symmTensor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class rigidBodyGeometry Declaration
\*---------------------------------------------------------------------------*/

class rigidBodyGeometry
{
    // Private Data

        scalar volume_;

        point centroid_;

        //- int (x - x_c)(x - x_c) dV
        symmTensor secondMoment_;

        //- |sum Sf|/sum |Sf| in the geometric directions (0: closed)
        scalar openness_;

        //- Area-weighted centre of the patch faces (open patches too)
        point surfaceCentre_;


public:

    // Constructors

        //- Geometry of the body enclosed by the given patches (parallel
        //- reduced; processor patches must not be listed)
        rigidBodyGeometry(const polyMesh& mesh, const labelUList& patchIDs);

        //- The same with the patch faces placed at the given mesh points
        //- (e.g. the undisplaced points0 of a motion solver)
        rigidBodyGeometry
        (
            const polyMesh& mesh,
            const labelUList& patchIDs,
            const pointField& points
        );


    // Member Functions

        scalar volume() const
        {
            return volume_;
        }

        const point& centroid() const
        {
            return centroid_;
        }

        //- int (x - x_c)(x - x_c) dV
        const symmTensor& secondMoment() const
        {
            return secondMoment_;
        }

        //- Inertia tensor about the centroid of a body of density rho
        symmTensor inertia(const scalar rho) const
        {
            return rho*(tr(secondMoment_)*symmTensor::I - secondMoment_);
        }

        //- Do the patches form a closed surface with a positive volume?
        bool closed(const scalar tolerance = 1e-8) const
        {
            return openness_ <= tolerance && volume_ > 0;
        }

        scalar openness() const
        {
            return openness_;
        }

        //- Area-weighted centre of the patch faces, defined for open
        //- patches too (where the body is)
        const point& surfaceCentre() const
        {
            return surfaceCentre_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
