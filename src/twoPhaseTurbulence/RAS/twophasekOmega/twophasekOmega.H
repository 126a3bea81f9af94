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
    Foam::RASModels::twophasekOmega

Group
    grpRASTurbulence

Description
    sedFoam's two-phase k-omega model of the fluid phase (Wilcox 1988,
    AIAA J. 26, 1299-1310, optionally with the stress limiter, the
    cross-diffusion and the vortex-stretching correction of Wilcox 2006,
    "Turbulence Modeling for CFD", 3rd ed.; the two-phase terms of Amoudry
    2008 and Chauchat et al. 2017, Geosci. Model Dev. 10, 4367-4392,
    "SedFoam-2.0"), per unit mass of the fluid, in the convective form:

        Dk/Dt = div((nu + alphaKOmega nu_t) grad k) + G - Cmu k omega
              + (KE2 (1 - t_mf) + KE3) ESD3 k + KE4 ESD4 nu_t

        Domega/Dt = div((nu + alphaOmegaOmega nu_t) grad omega)
              + alphaOmega G omega/k - betaOmega f_beta omega^2 + CD_komega
              + (C3om KE2 (1 - t_mf) - KE3) ESD3 omega
              + C4om KE4 ESD5 nu_t omega/k

        nu_t = min(k/max(omega, Clim sqrt(2 S:S/Cmu)), nutMax)

    with G = nu_t grad(U):dev(2 S), t_mf = exp(-6 B t_p Cmu omega) (the
    eddy time k/(6 epsilon), epsilon = Cmu k omega), ESD3, ESD4, ESD5 of
    sedFluidTransport, the cross-diffusion CD_komega = sigmad
    max(grad k . grad omega, 0)/omega where alpha < 0.15 (none in the bed),
    and with popeCorrection f_beta = (1 + 85 chi)/(1 + 100 chi),
    chi = |Omega.Omega.S|/(Cmu omega)^3 (Pope's correction for round jets;
    zero in a 2-D flow).  With popeCorrection off, Clim = sigmad = 0 and
    without sediment it is OpenFOAM's kOmega (Wilcox 1998 coefficients:
    betaStar = Cmu, beta = betaOmega, gamma = alphaOmega, alphaK =
    alphaKOmega, alphaOmega = alphaOmegaOmega).  Wall functions:
    OpenFOAM's omegaWallFunction.

Usage
    constant/turbulenceProperties.b:
    \verbatim
    simulationType  RAS;
    RAS
    {
        RASModel        twophasekOmega;
        turbulence      on;
        printCoeffs     on;
        twophasekOmegaCoeffs
        {
            alphaOmega       0.52;
            betaOmega        0.072;
            C3om             0.35;
            C4om             1.0;
            alphaKOmega      0.5;
            alphaOmegaOmega  0.5;
            Clim             0;
            sigmad           0;
            Cmu              0.09;
            KE2              1;
            KE4              1;
            nutMax           5e-3;
            popeCorrection   false;
        }
    }
    \endverbatim

    \table
        Property        | Description                               | Required | Default
        alphaOmega      | Production coefficient of omega, > 0      | no       | 0.52
        betaOmega       | Destruction coefficient of omega, > 0     | no       | 0.072
        C3om            | Drag-damping coefficient of omega, >= 0   | no       | 0.35
        C4om            | Stratification coefficient of omega, >= 0 | no       | 1
        alphaKOmega     | Diffusion coefficient of k, > 0           | no       | 0.5
        alphaOmegaOmega | Diffusion coefficient of omega, > 0       | no       | 0.5
        Clim            | Stress limiter, >= 0 (0: none)            | no       | 0
        sigmad          | Cross-diffusion coefficient, >= 0         | no       | 0
        Cmu             | beta* of k's destruction, > 0             | no       | 0.09
        KE2             | Weight of the drag damping, >= 0          | no       | 1
        KE4             | Weight of the density stratification, >= 0 | no      | 1
        nutMax          | Cap of nu_t [m2/s], > 0                   | yes      |
        popeCorrection  | Pope's vortex-stretching correction       | no       | true
    \endtable

    The defaults are sedFoam's, except that nutMax, whose default there is
    0 (no eddy viscosity at all), must be given.  Fields k.b, omega.b and
    nut.b must be present.

SourceFiles
    twophasekOmega.C

\*---------------------------------------------------------------------------*/

#ifndef twophasekOmega_H
#define twophasekOmega_H

#include "RASModel.H"
#include "eddyViscosity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace RASModels
{

template<class BasicTurbulenceModel>
class twophasekOmega
:
    public eddyViscosity<RASModel<BasicTurbulenceModel>>
{
    // Private Member Functions

        //- No copy construct
        twophasekOmega(const twophasekOmega&) = delete;

        //- No copy assignment
        void operator=(const twophasekOmega&) = delete;

        //- FatalIOError unless every coefficient lies in its range
        void checkCoeffs() const;


protected:

    // Protected Data

        // Model coefficients

            dimensionedScalar alphaOmega_;
            dimensionedScalar betaOmega_;
            dimensionedScalar C3om_;
            dimensionedScalar C4om_;
            dimensionedScalar alphaKOmega_;
            dimensionedScalar alphaOmegaOmega_;
            dimensionedScalar Clim_;
            dimensionedScalar sigmad_;
            dimensionedScalar Cmu_;
            dimensionedScalar KE2_;
            dimensionedScalar KE4_;
            dimensionedScalar nutMax_;
            Switch popeCorrection_;

        // Fields

            volScalarField k_;
            volScalarField omega_;


    // Protected Member Functions

        virtual void correctNut();


public:

    typedef typename BasicTurbulenceModel::alphaField alphaField;
    typedef typename BasicTurbulenceModel::rhoField rhoField;
    typedef typename BasicTurbulenceModel::transportModel transportModel;


    //- Runtime type information
    TypeName("twophasekOmega");


    // Constructors

        //- Construct from components
        twophasekOmega
        (
            const alphaField& alpha,
            const rhoField& rho,
            const volVectorField& U,
            const surfaceScalarField& alphaRhoPhi,
            const surfaceScalarField& phi,
            const transportModel& transport,
            const word& propertiesName = turbulenceModel::propertiesName,
            const word& type = typeName
        );


    //- Destructor
    virtual ~twophasekOmega() = default;


    // Member Functions

        //- Re-read the coefficients
        virtual bool read();

        //- Effective diffusivity of k
        tmp<volScalarField> DkEff() const
        {
            return tmp<volScalarField>::New
            (
                "DkEff",
                alphaKOmega_*this->nut_ + this->nu()
            );
        }

        //- Effective diffusivity of omega
        tmp<volScalarField> DomegaEff() const
        {
            return tmp<volScalarField>::New
            (
                "DomegaEff",
                alphaOmegaOmega_*this->nut_ + this->nu()
            );
        }

        //- Turbulent kinetic energy
        virtual tmp<volScalarField> k() const
        {
            return k_;
        }

        //- Its dissipation rate, Cmu k omega
        virtual tmp<volScalarField> epsilon() const
        {
            return tmp<volScalarField>::New
            (
                IOobject
                (
                    IOobject::groupName("epsilon", this->alphaRhoPhi_.group()),
                    this->mesh_.time().timeName(),
                    this->mesh_
                ),
                Cmu_*k_*omega_,
                omega_.boundaryField().types()
            );
        }

        //- Specific dissipation rate
        virtual tmp<volScalarField> omega() const
        {
            return omega_;
        }

        //- Solve the equations of k and omega and correct nu_t
        virtual void correct();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace RASModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "twophasekOmega.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
