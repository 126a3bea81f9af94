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
    Foam::sedimentPressureCorrection

Description
    The sediment's part of one pressure correction (pEqn.H): the predicted
    sediment velocity and flux, and the partial elimination of the explicit
    drag coupling, face by face.  Each phase flux is

        phi_k = phiHbyA_k + c_k phi_other - D_k snGrad(p_rbgh)|Sf|,

    with c_a = rAU_a beta K/rho_a and c_b = rAU_b alpha K/rho_b, so that

        phi_a = (phiHbyA_a + c_a phiHbyA_b)/(1 - c_a c_b)
              - (rAU_a/rho_a + c_a rAU_b/rho_b)/(1 - c_a c_b) snGrad(p)|Sf|

    and likewise phi_b: a strong drag then needs no outer iterations to
    couple the phases.  On non-coupled boundaries each phase keeps its own
    flux (c = 0).  The mixture flux alphaf phi_a + betaf phi_b gives the
    pressure equation's phiHbyA and Dp.

    Built only when there is sediment; the fluid-only path of pEqn.H does
    without it.  No dictionary.

SourceFiles
    (header only, part of overSedDyMFoam)

\*---------------------------------------------------------------------------*/

#ifndef sedimentPressureCorrection_H
#define sedimentPressureCorrection_H

#include "fvCFD.H"
#include "constrainHbyA.H"
#include "fluxReconstructor.H"
#include "oversetFaceInterpolation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class sedimentPressureCorrection
{
    // Private Data

        //- 1/A of the sediment momentum matrix, on cells and faces
        volScalarField rAUa_;
        surfaceScalarField rAUaf_;

        //- H/A of the sediment momentum matrix
        volVectorField HbyAa_;

        //- Face forces of the sediment times rAUaf (sedimentFaceForce)
        surfaceScalarField phiForcea_;

        //- Explicit drag couplings c_a, c_b on the cells
        volScalarField couplea_;
        volScalarField coupleb_;

        //- The eliminated predicted fluxes and pressure diffusivities
        surfaceScalarField phiHbyA0a_;
        surfaceScalarField phiHbyA0b_;
        surfaceScalarField Dpa_;
        surfaceScalarField Dpb_;


    // Private Member Functions

        //- 1/A of the matrix, interpolated on an overset mesh
        static tmp<volScalarField> rAU
        (
            const fvVectorMatrix& UEqn,
            const bool overset
        )
        {
            tmp<volScalarField> trAU(new volScalarField("rAU.a", 1/UEqn.A()));
            if (overset)
            {
                UEqn.psi().mesh().interpolate(trAU.ref());
            }
            return trAU;
        }


public:

    // Constructors

        //- From the sediment momentum matrix and the fluid's 1/A (rAUb on
        //- the cells); faceForce the sediment face forces
        //- (sedimentFaceForce); on an overset mesh rAU is interpolated and,
        //- given fringeInterpolation (massFluxInterpolation), HbyA on the
        //- fringe faces
        sedimentPressureCorrection
        (
            const fvVectorMatrix& UaEqn,
            const volVectorField& Ua,
            const volScalarField& p,
            const volScalarField& alpha,
            const volScalarField& beta,
            const volScalarField& K,
            const dimensionedScalar& rhoa,
            const dimensionedScalar& rhob,
            const volScalarField& rAUb,
            const surfaceScalarField& faceForce,
            const bool overset,
            oversetFaceInterpolation* fringeInterpolation
        )
        :
            rAUa_(rAU(UaEqn, overset)),
            rAUaf_("rAUf.a", fvc::interpolate(rAUa_)),
            HbyAa_("HbyA.a", Ua),
            phiForcea_("phiForce.a", rAUaf_*faceForce),
            couplea_("couple.a", rAUa_*beta*K/rhoa),
            coupleb_("couple.b", rAUb*alpha*K/rhob),
            phiHbyA0a_("phiHbyA0.a", phiForcea_),
            phiHbyA0b_("phiHbyA0.b", phiForcea_),
            Dpa_("Dp.a", rAUaf_/rhoa),
            Dpb_("Dp.b", rAUaf_/rhoa)
        {
            HbyAa_ = constrainHbyA(rAUa_*UaEqn.H(), Ua, p);
            if (fringeInterpolation)
            {
                fringeInterpolation->correct(HbyAa_);
            }
        }


    // Member Functions

        //- Eliminate the coupling: phiHbyAa the sediment's predicted flux
        //- (fvc::flux(HbyA.a) + phiForce.a + its ddtCorr)
        void eliminate
        (
            const surfaceScalarField& phiHbyAa,
            const surfaceScalarField& phiHbyAb,
            const surfaceScalarField& rAUbf,
            const dimensionedScalar& rhoa,
            const dimensionedScalar& rhob
        )
        {
            surfaceScalarField ca(fvc::interpolate(couplea_));
            surfaceScalarField cb(fvc::interpolate(coupleb_));
            const fvMesh& mesh = ca.mesh();
            forAll(mesh.boundary(), patchi)
            {
                if (!mesh.boundary()[patchi].coupled())
                {
                    ca.boundaryFieldRef()[patchi] = Zero;
                    cb.boundaryFieldRef()[patchi] = Zero;
                }
            }

            const surfaceScalarField rDenomf("rDenomf", 1/(1 - ca*cb));

            phiHbyA0a_ = rDenomf*(phiHbyAa + ca*phiHbyAb);
            phiHbyA0b_ = rDenomf*(phiHbyAb + cb*phiHbyAa);
            Dpa_ = rDenomf*(rAUaf_/rhoa + ca*rAUbf/rhob);
            Dpb_ = rDenomf*(rAUbf/rhob + cb*rAUaf_/rhoa);
        }

        const volScalarField& rAUa() const
        {
            return rAUa_;
        }

        const surfaceScalarField& rAUaf() const
        {
            return rAUaf_;
        }

        const volVectorField& HbyAa() const
        {
            return HbyAa_;
        }

        const surfaceScalarField& phiForcea() const
        {
            return phiForcea_;
        }

        //- Mixture of the eliminated predicted fluxes
        tmp<surfaceScalarField> phiHbyA
        (
            const surfaceScalarField& alphaf,
            const surfaceScalarField& betaf
        ) const
        {
            return alphaf*phiHbyA0a_ + betaf*phiHbyA0b_;
        }

        //- Mixture of the pressure diffusivities
        tmp<surfaceScalarField> Dp
        (
            const surfaceScalarField& alphaf,
            const surfaceScalarField& betaf
        ) const
        {
            return alphaf*Dpa_ + betaf*Dpb_;
        }

        //- Add the adjustment of the mixture flux (boundary balance,
        //- overset fringe) to both phases, so that the mixture keeps it
        void adjust(const surfaceScalarField& dPhiHbyA)
        {
            phiHbyA0a_ += dPhiHbyA;
            phiHbyA0b_ += dPhiHbyA;
        }

        //- The phase fluxes of the corrected pressure
        void correctFluxes
        (
            const surfaceScalarField& snGradpMagSf,
            surfaceScalarField& phia,
            surfaceScalarField& phib
        ) const
        {
            phia = phiHbyA0a_ - Dpa_*snGradpMagSf;
            phib = phiHbyA0b_ - Dpb_*snGradpMagSf;
        }

        //- The phase velocities of the corrected pressure: the sediment
        //- face forces reconstructed to the cells, the cell pressure
        //- gradient, and the same elimination on the cells
        void correctVelocities
        (
            const volVectorField& gradp,
            const volVectorField& HbyAb,
            const volScalarField& rAUb,
            const dimensionedScalar& rhoa,
            const dimensionedScalar& rhob,
            fluxReconstructor& reconstructFlux,
            volVectorField& Ua,
            volVectorField& Ub
        ) const
        {
            const volVectorField Uastar
            (
                HbyAa_
              + rAUa_*(reconstructFlux(phiForcea_/rAUaf_) - gradp/rhoa)
            );
            const volVectorField Ubstar(HbyAb - rAUb*gradp/rhob);

            const volScalarField rDenom(1/(1 - couplea_*coupleb_));

            Ua = rDenom*(Uastar + couplea_*Ubstar);
            Ub = rDenom*(Ubstar + coupleb_*Uastar);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
