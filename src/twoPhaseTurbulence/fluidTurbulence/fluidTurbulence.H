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
    Foam::sediment::fluidTurbulence

Description
    The turbulence of the fluid phase, the last stage of the PIMPLE loop
    (paper Fig. 1): the RAS model selected in sedFoam's way, in
    constant/turbulenceProperties.b, or none.

    Without that file, or with simulationType laminar in it, no model is
    constructed and nothing changes (the laminar solver, bit for bit).
    With simulationType RAS the model is selected from the RAS dictionary
    (OpenFOAM's framework: RASModel, turbulence, printCoeffs, <model>Coeffs;
    an unknown model name lists the valid ones) and the solver adds

    - the eddy viscosity to the fluid stress of Eqs. 5-7:
      nu^eff = nu_mix + nu_t, which forcesSed integrates on the bodies
      through muEff = rho_b nu^eff (with the wall functions' nu_t on walls);
    - sedFoam's turbulent suspension force (SUS of twophaseRASProperties,
      sedFluidTransport): per unit mass,
          sediment: -SUS (K/rho_a) nu_t (beta/alpha) grad(alpha),
          fluid:    +SUS (K/rho_b) nu_t grad(alpha),
      face fluxes of the pressure correction like gravity.  The force is
      explicit: it diffuses alpha with SUS nu_t (the sediment flux is
      -SUS nu_t grad(alpha) once the drag has relaxed), stable for a
      suspension number deltaT sum_f(SUS nu_t |Sf| deltaCoeffs)/V <= 1
      (suspensionNumber; controlDict maxSuspensionNumber limits the
      adjustable time step, and a fixed step above 1 is reported).

    simulationType LES, or a RAS model in constant/turbulenceProperties
    without constant/turbulenceProperties.b, stops with a FatalIOError that
    says what is implemented.  The particle phase has no turbulent stress
    of its own here (sedFoam's Ct nu_t of the sediment is not
    implemented).

Usage
    constant/turbulenceProperties.b:
    \verbatim
    simulationType  RAS;        // or laminar
    RAS
    {
        RASModel        twophasekEpsilon;
        turbulence      on;
        printCoeffs     on;
    }
    \endverbatim

    \table
        Property       | Description                     | Required | Default
        simulationType | laminar or RAS                  | yes      |
        RAS            | OpenFOAM's RAS dictionary       | with RAS |
    \endtable

    RAS models: twophasekEpsilon, twophasekOmega, twophaseMixingLength
    (1-D columns).  PIMPLE's turbOnFinalIterOnly (OpenFOAM's,
    default yes) solves the model at the final outer corrector only.

SourceFiles
    fluidTurbulence.C

\*---------------------------------------------------------------------------*/

#ifndef fluidTurbulence_H
#define fluidTurbulence_H

#include "fvMatrix.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "sedFluidTransport.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{

class fluidTurbulence
{
public:

    typedef PhaseIncompressibleTurbulenceModel<sedFluidTransport> modelType;


private:

    // Private Data

        const volScalarField& alpha_;

        const volScalarField& K_;

        const dimensionedScalar rhoa_;

        const dimensionedScalar rhob_;

        autoPtr<sedFluidTransport> transport_;

        autoPtr<modelType> model_;


public:

    // Static Member Functions

        //- The RAS model the case asks for the fluid (RAS.RASModel of
        //- turbulenceProperties.b), word::null for laminar flow;
        //- FatalIOError for what is not implemented
        static word requestedModel(const fvMesh& mesh);


    // Constructors

        //- Construct the model the case asks for, or none
        fluidTurbulence
        (
            const volScalarField& alpha,
            const volScalarField& beta,
            const volVectorField& Ua,
            const volVectorField& Ub,
            const surfaceScalarField& phib,
            const volScalarField& K,
            const dimensionedScalar& rhoa,
            const dimensionedScalar& rhob,
            const dimensionedScalar& nub,
            const uniformDimensionedVectorField& g
        );


    // Member Functions

        //- Whether a turbulence model acts
        bool active() const
        {
            return model_.valid();
        }

        //- Whether the turbulent suspension force acts (a model and SUS > 0)
        bool suspension() const
        {
            return active() && transport_->SUS() > 0;
        }

        //- Eddy viscosity nu_t of the fluid (only when active)
        tmp<volScalarField> nut() const;

        //- Names of the fields the model solves (k.b and epsilon.b or
        //- omega.b), empty when not active or for the mixing length
        wordList solvedFields() const;

        //- Solve the model's equations
        void correct();

        //- The sediment's suspension force per unit mass as a face flux,
        //- -SUS K nu_t beta/(rho_a max(alpha, alphaSmall)) snGrad(alpha)|Sf|
        tmp<surfaceScalarField> sedimentSuspensionFlux
        (
            const scalar alphaSmall
        ) const;

        //- The fluid's, +SUS K nu_t/rho_b snGrad(alpha)|Sf|
        tmp<surfaceScalarField> fluidSuspensionFlux() const;

        //- Largest diffusion number of the suspension over the cells,
        //- deltaT sum_f(SUS nu_t |Sf| deltaCoeffs)/V over the internal and
        //- coupled faces: the explicit
        //- suspension force diffuses alpha with SUS nu_t, stable for <= 1
        //- (2 SUS nu_t deltaT/dy^2 on a uniform 1-D mesh)
        scalar suspensionNumber(const scalar deltaT) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
