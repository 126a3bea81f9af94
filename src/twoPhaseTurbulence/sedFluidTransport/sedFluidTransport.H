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
    Foam::sedFluidTransport

Description
    The fluid phase of the sediment-fluid mixture as the transport model of
    its turbulence model: the laminar viscosity nu_b of the fluid (what
    OpenFOAM's wall functions and the models' molecular diffusion use) and
    the sediment quantities that sedFoam's two-phase closures need (Hsu,
    Jenkins & Liu 2004, Proc. R. Soc. A 460, 2223-2250; Chauchat et al. 2017,
    Geosci. Model Dev. 10, 4367-4392, "SedFoam-2.0"):

        drag damping rate       ESD3 = -2 K alpha/rho_b                [1/s]
        particle response time  t_p  = rho_a/max(beta K, Tpsmall)      [s]
        density stratification  ESD4 = -(SUS/beta)(rho_a/rho_b - 1) g.grad(alpha)
                                      + KE1 ESD1                      [1/s^2]
        its unstable part       ESD5 = max(-(SUS/beta)(rho_a/rho_b - 1)
                                      g.grad(alpha), 0) + KE1 ESD1
        relative-velocity term  ESD1 = (K/rho_b) grad(alpha).(U_b - U_a)_h

    with (.)_h the part normal to gravity and K the drag coefficient of
    f_a = alpha beta K (U_b - U_a).  The coefficients are sedFoam's
    constant/twophaseRASProperties (optional file; sedFoam's dimensioned
    forms accepted).  SUS = 1/sigma_c is the inverse turbulent Schmidt
    number, which also sets the turbulent suspension force of the momentum
    equations, -SUS K beta nu_t grad(alpha) on the sediment per unit volume
    and its opposite on the fluid.

Usage
    constant/twophaseRASProperties:
    \verbatim
    SUS      SUS [0 0 0 0 0 0 0] 1;     // inverse Schmidt number 1/sigma_c
    KE1      KE1 [0 0 0 0 0 0 0] 0;     // relative-velocity stratification
    KE3      KE3 [0 0 0 0 0 0 0] 0;     // extra drag damping of k
    B        B   [0 0 0 0 0 0 0] 0.25;  // turbulence-particle correlation
    Tpsmall  Tpsmall [1 -3 -1 0 0 0 0] 1e-6;
    \endverbatim

    \table
        Property | Description                                    | Required | Default
        SUS      | Inverse turbulent Schmidt number, >= 0         | no       | 0
        KE1      | Weight of the relative-velocity term, >= 0     | no       | 0
        KE3      | Weight of the extra drag damping of k, >= 0    | no       | 0
        B        | Coefficient of t_mf = exp(-B t_p/t_l), >= 0    | no       | 0.25
        Tpsmall  | Floor of beta K [kg/m3/s], > 0                 | no       | 1e-6
    \endtable

    The defaults are sedFoam's; any other key is an error naming the
    nearest valid one.

SourceFiles
    sedFluidTransport.C

\*---------------------------------------------------------------------------*/

#ifndef sedFluidTransport_H
#define sedFluidTransport_H

#include "transportModel.H"
#include "volFields.H"
#include "uniformDimensionedFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class sedFluidTransport
:
    public transportModel
{
    // Private Data

        const volScalarField& alpha_;

        const volVectorField& Ua_;

        const volVectorField& Ub_;

        //- Drag coefficient K of f_a = alpha beta K (U_b - U_a)
        const volScalarField& K_;

        const dimensionedScalar rhoa_;

        const dimensionedScalar rhob_;

        const dimensionedScalar nub_;

        const uniformDimensionedVectorField& g_;

        //- Inverse turbulent Schmidt number 1/sigma_c
        scalar SUS_;

        scalar KE1_;

        scalar KE3_;

        scalar B_;

        dimensionedScalar Tpsmall_;


    // Private Member Functions

        //- -(SUS/beta)(rho_a/rho_b - 1) g.grad(alpha)
        tmp<volScalarField> buoyancyFrequencySqr() const;

        //- ESD1 = (K/rho_b) grad(alpha).(U_b - U_a)_h
        tmp<volScalarField> relativeVelocityTerm() const;

        //- Particle response time t_p = rho_a/max(beta K, Tpsmall)
        tmp<volScalarField> particleResponseTime() const;


public:

    //- Runtime type information
    TypeName("sedFluidTransport");


    // Constructors

        //- Construct from the phase fields and properties; reads
        //- constant/twophaseRASProperties when present
        sedFluidTransport
        (
            const volScalarField& alpha,
            const volVectorField& Ua,
            const volVectorField& Ub,
            const volScalarField& K,
            const dimensionedScalar& rhoa,
            const dimensionedScalar& rhob,
            const dimensionedScalar& nub,
            const uniformDimensionedVectorField& g
        );


    //- Destructor
    virtual ~sedFluidTransport() = default;


    // Member Functions

        //- Laminar viscosity of the fluid
        virtual tmp<volScalarField> nu() const;

        //- Laminar viscosity of the fluid on a patch
        virtual tmp<scalarField> nu(const label patchi) const;

        //- Nothing to correct: the fluid is Newtonian
        virtual void correct()
        {}

        //- The coefficients are read once
        virtual bool read()
        {
            return true;
        }

        //- Sediment fraction alpha
        const volScalarField& alpha() const
        {
            return alpha_;
        }

        //- Gravity
        const uniformDimensionedVectorField& g() const
        {
            return g_;
        }

        //- Inverse turbulent Schmidt number 1/sigma_c
        scalar SUS() const
        {
            return SUS_;
        }

        //- ESD3 = -2 K alpha/rho_b, the damping rate of the fluid's
        //- fluctuations by the drag of grains that do not follow them
        tmp<volScalarField> dragDampingRate() const;

        //- KE3 ESD3, sedFoam's extra drag damping of k (zero by default)
        tmp<volScalarField> extraDragDampingRate() const;

        //- ESD2 = (1 - t_mf) ESD3, the drag damping of the fluctuations
        //- that the grains do not follow, t_mf = exp(-B t_p/t_l) with the
        //- eddy time t_l = k/(6 epsilon), from epsilon/k of the model
        tmp<volScalarField::Internal> unfollowedDragDampingRate
        (
            const volScalarField::Internal& epsilonByK
        ) const;

        //- ESD4: the density stratification term of k per nu_t [1/s^2]
        tmp<volScalarField> stratification() const;

        //- ESD5: its unstable part, the source of epsilon
        tmp<volScalarField> unstableStratification() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
