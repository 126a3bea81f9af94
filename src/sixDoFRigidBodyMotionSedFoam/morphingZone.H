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
    Foam::morphingZone

Description
    The zone of a morphing mesh that follows a rigid body, and how far the
    body can travel before its cells fold.

    Each point moves with the body weighted by
        s(d) = (1 - cos(pi l))/2,  l = (outerDistance - d)/(outerDistance - innerDistance)
    (l clipped to [0, 1]), d the distance of the point from the body patches
    in the undisplaced mesh: rigidly within innerDistance, not at all beyond
    outerDistance.  A translation by Delta maps x to x + s(x) Delta, whose
    Jacobian determinant, the ratio of a cell's volume to its initial one,
    is 1 + Delta.grad(s).  Ahead of the body grad(s) points against Delta
    and |grad(s)| reaches pi/(2 (outerDistance - innerDistance)) half-way
    through the zone, so the cells there fold when the body has travelled
        L = 2 (outerDistance - innerDistance)/pi
    from its initial position, whatever the size of the domain: a larger
    domain moves the limit only if outerDistance grows with it.  Rotation
    shears the zone (a twist, of unit Jacobian) without folding it, so only
    the translation is limited: the travel is that of the centre of mass
    from its initial position.

    The limit is printed at start-up.  When the body has travelled
    maxTravelFraction L (the cells ahead then keep 1 - maxTravelFraction of
    their volume) overSedDyMFoam's solution guard stops the run, writing the
    last good time, with "Mesh folding at displacement X m, limit Y m",
    rather than later, when the time step has collapsed on the crushed
    cells (travelFault; other applications are not stopped).  A zone without blended points (an
    overset component moving rigidly as a whole: innerDistance beyond the
    mesh) has no limit.

Usage
    In the coefficients of sixDoFRigidBodyMotion (constant/dynamicMeshDict):
    \verbatim
    sixDoFRigidBodyMotionCoeffs
    {
        patches             (sphere);
        innerDistance       0.005;
        outerDistance       0.049;      // limit 2 (0.049 - 0.005)/pi = 0.028 m
        maxTravelFraction   0.9;        // stop after 0.025 m
        ...
    }
    \endverbatim

    \table
        Property          | Description                              | Required | Default
        innerDistance     | Distance from the body within which the mesh moves rigidly [m], >= 0 | yes |
        outerDistance     | Distance beyond which the mesh does not move [m], > innerDistance | yes |
        maxTravelFraction | Fraction of the folding travel L at which the run stops, 0 < f <= 1 | no | 0.9
    \endtable

SourceFiles
    morphingZone.C

\*---------------------------------------------------------------------------*/

#ifndef morphingZone_H
#define morphingZone_H

#include "pointFields.H"
#include "wordRes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class morphingZone Declaration
\*---------------------------------------------------------------------------*/

class morphingZone
{
    // Private Data

        //- Name of the body, for the messages
        const word bodyName_;

        //- Distance within which the mesh moves rigidly with the body
        const scalar innerDistance_;

        //- Distance beyond which the mesh does not move
        const scalar outerDistance_;

        //- Fraction of the folding travel at which the run stops
        const scalar maxTravelFraction_;

        //- Point weights: 1 up to innerDistance, 0 beyond outerDistance
        pointScalarField scale_;

        //- Whether any point is blended (0 < s < 1)
        bool blended_;


    // Private Member Functions

        //- Weights from the patch distance in the undisplaced mesh
        void calcScale
        (
            const polyMesh& mesh,
            const wordRes& patches,
            const pointField& points0
        );

        //- No copy construct
        morphingZone(const morphingZone&) = delete;

        //- No copy assignment
        void operator=(const morphingZone&) = delete;


public:

    // Constructors

        //- Read innerDistance, outerDistance and maxTravelFraction from
        //- coeffs; the weights from the distance to patches in points0
        morphingZone
        (
            const word& bodyName,
            const polyMesh& mesh,
            const dictionary& coeffs,
            const wordRes& patches,
            const pointField& points0
        );


    // Member Functions

        //- Point weights of the SLERP interpolation of the body motion
        const pointScalarField& scale() const
        {
            return scale_;
        }

        //- Travel at which the cells fold, 2 (outer - inner)/pi [m];
        //- GREAT without blended points
        scalar travelLimit() const;

        //- Why the run must stop ("Mesh folding at displacement X m, limit
        //- Y m: ...") when the body, displaced by displacement from its
        //- initial position, has travelled more than maxTravelFraction of
        //- the limit; empty otherwise
        string travelFault(const vector& displacement) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
