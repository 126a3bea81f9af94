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
    Foam::sediment::forceProperties

Description
    sedFoam's constant/forceProperties, optional here (absent: no driving
    force, no clip): the mean pressure gradient that drives the flow and
    the clip of the sediment velocity in nearly empty cells.

    The driving force per unit volume gradPMEAN (sedFoam's sign: it points
    along the flow it drives, gradPMEAN = -grad(p) of that flow) enters the
    momentum of each phase per unit mass as

        fluid:     gradPMEAN/rho_b,
        sediment:  gradPMEAN/(tilt rho_b + (1 - tilt) rho_a),

    so that tilt 0 is a pressure gradient (the same force per unit volume
    on both phases) and tilt 1 a tilted gravity (the same acceleration on
    both, as the slope of a channel).  It is a uniform explicit source of
    the momentum equations (as OpenFOAM's meanVelocityForce in pimpleFoam),
    so it reaches the face fluxes through H(U) of the pressure equation.

    ClipUa 1 sets, after each pressure correction, the sediment velocity to
    the fluid's in the cells where alpha < alphaSmall, and the sediment flux
    to the fluid's on the faces where the face fraction is below alphaSmall
    (sedFoam's UaUbLimiter).  The sediment of a nearly empty cell (alpha of
    1e-8 next to a bed surface, accelerated by the particle-pressure
    gradient of its dense neighbour) then does not set the time step
    through the relative-velocity Courant number; the mass it moves is
    below alphaSmall per cell.

    sedFoam's keys of models this solver does not have are accepted at
    their defaults (zero, off) and a FatalIOError otherwise, naming the
    file, the key and what is missing; keys that have no effect here are
    listed once in the log as ignored; any other key is an error with the
    nearest valid one.

Usage
    \verbatim
    gradPMEAN   gradPMEAN [1 -2 -2 0 0 0 0] (25 0 0);  // or (25 0 0)
    tilt        tilt [0 0 0 0 0] 0;
    ClipUa      ClipUa [0 0 0 0 0] 1;
    Cvm         Cvm [0 0 0 0 0] 0;      // not implemented: must be 0
    debugInfo   true;                   // ignored
    \endverbatim

    \table
        Property  | Description                                  | Required | Default
        gradPMEAN | Driving force per unit volume [Pa/m], a vector | no     | (0 0 0)
        tilt      | 0 pressure gradient, 1 tilted gravity, in [0, 1] | no   | 0
        ClipUa    | 1: clip the sediment velocity where alpha < alphaSmall, 0 or 1 | no | 0
        gradPAMP1..gradPAMP5 gradConvAcc | oscillating and convective driving: not implemented, (0 0 0) | no | (0 0 0)
        Cvm Cl Ct | added mass, lift, turbulent suspension: not implemented, 0 | no | 0
        InitFreeze | frozen bed at the start: not implemented, 0 | no   | 0
        spongeLayer | sponge layer: not implemented, off         | no       | off
        gradPOSC oscpT initTheta1..initTheta5 fixbeddepth xSmin xSmax | used only by the models above: ignored | no |
        debugInfo writeTau writeMomentumBudget | sedFoam's extra output: ignored | no |
    \endtable

SourceFiles
    forceProperties.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_forceProperties_H
#define sediment_forceProperties_H

#include "sedimentPhase.H"
#include "dimensionedVector.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{

/*---------------------------------------------------------------------------*\
                       Class forceProperties Declaration
\*---------------------------------------------------------------------------*/

class forceProperties
{
    // Private Data

        //- Clip the sediment velocity where alpha < alphaSmall
        bool clipUa_;

        //- Floor of alpha below which the clip acts
        scalar alphaSmall_;

        //- Accelerations per unit mass of each phase [m/s2]
        dimensionedVector sedimentAcceleration_;
        dimensionedVector fluidAcceleration_;


public:

    // Constructors

        //- Read constant/forceProperties of db when the file exists
        forceProperties
        (
            const objectRegistry& db,
            const phase& sediment,
            const phase& fluid,
            const scalar alphaSmall
        );


    // Member Functions

        //- Whether a driving force acts (gradPMEAN not zero)
        bool driven() const
        {
            return mag(fluidAcceleration_.value()) > 0;
        }

        //- Driving acceleration of the sediment [m/s2]
        const dimensionedVector& sedimentAcceleration() const
        {
            return sedimentAcceleration_;
        }

        //- Driving acceleration of the fluid [m/s2]
        const dimensionedVector& fluidAcceleration() const
        {
            return fluidAcceleration_;
        }

        //- Whether the sediment velocity is clipped (ClipUa 1)
        bool clipsDiluteSediment() const
        {
            return clipUa_;
        }

        //- ClipUa: U.a = U.b where alpha < alphaSmall, phi.a = phi.b on
        //- the internal faces where alphaf < alphaSmall
        void clipDiluteSediment
        (
            const volScalarField& alpha,
            const surfaceScalarField& alphaf,
            volVectorField& Ua,
            const volVectorField& Ub,
            surfaceScalarField& phia,
            const surfaceScalarField& phib
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
