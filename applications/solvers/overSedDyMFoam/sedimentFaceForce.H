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
    Foam::sedimentFaceForce

Description
    Face forces per unit mass of the sediment, as fluxes (times |Sf|):
    the buoyancy-reduced gravity (Eq. 3 with the hydrostatic part of the
    pore pressure removed) and, when a particle pressure acts, its gradient
    per unit alpha,

        f_a . Sf = (1 - rho_b/rho_a) g . Sf
                 - snGrad(p^s) |Sf| / (rho_a max(alphaf, alphaSmall))
                 [- SUS K nu_t beta snGrad(alpha)|Sf| / (rho_a alphaf)],

    the last term sedFoam's turbulent suspension, when the fluid's
    turbulence model acts with SUS > 0 (fluidTurbulence).

    The pore-pressure gradient is added by the callers.  Where the sediment
    velocity is fixed (walls) the wall takes these forces: zero there, so
    that they do not enter the wall flux of phiHbyA and make
    fixedFluxPressure put a spurious pore-pressure gradient at a wall under
    a bed at rest.  Their cell values are reconstructed from these faces
    (fluxReconstructor), as interFoam does, so that forces balanced on the
    faces stay balanced in the cells.  The pore-pressure gradient of the
    cell velocities is the cell (Gauss) gradient, as in pimpleFoam: the
    reconstruction of snGrad(p) from the faces is biased on non-orthogonal
    cells with a limited correction (the overset cube O-grid: a suspension
    with alpha -> 0 fell 6 % faster there than the pure fluid of the
    fluid-only path).  No dictionary.

SourceFiles
    (header only, part of overSedDyMFoam)

\*---------------------------------------------------------------------------*/

#ifndef sedimentFaceForce_H
#define sedimentFaceForce_H

#include "volFields.H"
#include "surfaceFields.H"
#include "uniformDimensionedFields.H"
#include "fvcSnGrad.H"
#include "surfaceInterpolate.H"
#include "fluidTurbulence.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class sedimentFaceForce
{
    // Private Data

        const volScalarField& alpha_;

        //- Particle pressure p^s
        const volScalarField& pS_;

        //- Sediment velocity (its fixed-value patches take the forces)
        const volVectorField& Ua_;

        const dimensionedScalar& rhoa_;

        const dimensionedScalar& rhob_;

        const uniformDimensionedVectorField& g_;

        //- False when neither contact nor shear-induced pressure acts
        const bool particlePressure_;

        //- Floor of alphaf in the division by alpha
        const scalar alphaSmall_;

        //- The fluid's turbulence (its suspension force)
        const sediment::fluidTurbulence& turbulence_;


public:

    // Constructors

        sedimentFaceForce
        (
            const volScalarField& alpha,
            const volScalarField& pS,
            const volVectorField& Ua,
            const dimensionedScalar& rhoa,
            const dimensionedScalar& rhob,
            const uniformDimensionedVectorField& g,
            const bool particlePressure,
            const scalar alphaSmall,
            const sediment::fluidTurbulence& turbulence
        )
        :
            alpha_(alpha),
            pS_(pS),
            Ua_(Ua),
            rhoa_(rhoa),
            rhob_(rhob),
            g_(g),
            particlePressure_(particlePressure),
            alphaSmall_(alphaSmall),
            turbulence_(turbulence)
        {}


    // Member Operators

        //- The face forces f_a . Sf, zero on the fixed-value patches of U.a
        tmp<surfaceScalarField> operator()() const
        {
            const fvMesh& mesh = alpha_.mesh();

            tmp<surfaceScalarField> tflux((1 - rhob_/rhoa_)*(g_ & mesh.Sf()));
            if (particlePressure_)
            {
                tflux.ref() -=
                    fvc::snGrad(pS_)*mesh.magSf()
                   /(rhoa_*max(fvc::interpolate(alpha_), alphaSmall_));
            }
            if (turbulence_.suspension())
            {
                tflux.ref() += turbulence_.sedimentSuspensionFlux(alphaSmall_);
            }
            forAll(Ua_.boundaryField(), patchi)
            {
                if (Ua_.boundaryField()[patchi].fixesValue())
                {
                    tflux.ref().boundaryFieldRef()[patchi] = Zero;
                }
            }
            return tflux;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
