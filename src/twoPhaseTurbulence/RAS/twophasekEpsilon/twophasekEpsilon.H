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
    Foam::RASModels::twophasekEpsilon

Group
    grpRASTurbulence

Description
    sedFoam's two-phase k-epsilon model of the fluid phase (Hsu, Jenkins &
    Liu 2004, Proc. R. Soc. A 460, 2223-2250; Yu, Hsu & Hanes 2010, J.
    Geophys. Res. 115, C02013; as SedFoam-2.0 states it, Chauchat et al.
    2017, Geosci. Model Dev. 10, 4367-4392), per unit mass of the fluid and
    in the convective form, the standard model of Launder & Spalding (1974)
    with the turbulence-particle interaction terms:

        Dk/Dt   = div((nu + nu_t/alphak) grad k) + G - epsilon
                + KE2 (1 - t_mf) ESD3 k + KE3 ESD3 k + KE4 ESD4 nu_t

        Depsilon/Dt = div((nu + nu_t/alphaEps) grad epsilon)
                + C1 G epsilon/k - C2 epsilon^2/k
                + C3ep (KE2 (1 - t_mf) + KE3) ESD3 epsilon
                + C4ep KE4 ESD5 nu_t epsilon/k

        nu_t = min(Cmu k^2/epsilon, nutMax),   G = nu_t grad(U):dev(2 S)

    ESD3 = -2 K alpha/rho_b damps the fluctuations by the drag of grains
    that do not follow them, reduced by the degree t_mf = exp(-B t_p/t_l)
    to which they do (t_p the particle response time, t_l = k/(6 epsilon)
    the eddy time); ESD4 = -(SUS/beta)(rho_a/rho_b - 1) g.grad(alpha) is
    the density stratification (a sink of k for a stable suspension), ESD5
    its unstable part (sedFluidTransport).  Without sediment (alpha = 0)
    the model is OpenFOAM's kEpsilon of an incompressible flow, with
    sigmak = alphak and sigmaEps = alphaEps, and the nu_t cap.  Wall
    functions are OpenFOAM's (nutkWallFunction, kqRWallFunction,
    epsilonWallFunction).  The phase fraction beta of the turbulence
    framework does not weight the equations (per unit mass of the fluid,
    as sedFoam's).

Usage
    constant/turbulenceProperties.b:
    \verbatim
    simulationType  RAS;
    RAS
    {
        RASModel        twophasekEpsilon;
        turbulence      on;
        printCoeffs     on;
        twophasekEpsilonCoeffs
        {
            Cmu       0.09;
            C1        1.44;
            C2        1.92;
            C3ep      1.2;
            C4ep      1;
            alphak    1;
            alphaEps  1.3;
            KE2       1;
            KE4       1;
            nutMax    5e-3;
        }
    }
    \endverbatim

    \table
        Property | Description                                   | Required | Default
        Cmu      | Eddy-viscosity coefficient, > 0               | no       | 0.09
        C1       | Production coefficient of epsilon, > 0        | no       | 1.44
        C2       | Destruction coefficient of epsilon, > 0       | no       | 1.92
        C3ep     | Drag-damping coefficient of epsilon, >= 0     | no       | 1.2
        C4ep     | Stratification coefficient of epsilon, >= 0   | no       | 1
        alphak   | Turbulent Prandtl number of k, > 0            | no       | 1
        alphaEps | Turbulent Prandtl number of epsilon, > 0      | no       | 1.3
        KE2      | Weight of the drag damping, >= 0              | no       | 1
        KE4      | Weight of the density stratification, >= 0    | no       | 1
        nutMax   | Cap of nu_t [m2/s], > 0                       | no       | 0.1
    \endtable

    The defaults are sedFoam's.  Fields k.b, epsilon.b and nut.b must be
    present (OpenFOAM's missing-file error names them).

SourceFiles
    twophasekEpsilon.C

\*---------------------------------------------------------------------------*/

#ifndef twophasekEpsilon_H
#define twophasekEpsilon_H

#include "RASModel.H"
#include "eddyViscosity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace RASModels
{

template<class BasicTurbulenceModel>
class twophasekEpsilon
:
    public eddyViscosity<RASModel<BasicTurbulenceModel>>
{
    // Private Member Functions

        //- No copy construct
        twophasekEpsilon(const twophasekEpsilon&) = delete;

        //- No copy assignment
        void operator=(const twophasekEpsilon&) = delete;

        //- FatalIOError unless every coefficient lies in its range
        void checkCoeffs() const;


protected:

    // Protected Data

        // Model coefficients

            dimensionedScalar Cmu_;
            dimensionedScalar C1_;
            dimensionedScalar C2_;
            dimensionedScalar C3ep_;
            dimensionedScalar C4ep_;
            dimensionedScalar alphak_;
            dimensionedScalar alphaEps_;
            dimensionedScalar KE2_;
            dimensionedScalar KE4_;
            dimensionedScalar nutMax_;

        // Fields

            volScalarField k_;
            volScalarField epsilon_;


    // Protected Member Functions

        virtual void correctNut();


public:

    typedef typename BasicTurbulenceModel::alphaField alphaField;
    typedef typename BasicTurbulenceModel::rhoField rhoField;
    typedef typename BasicTurbulenceModel::transportModel transportModel;


    //- Runtime type information
    TypeName("twophasekEpsilon");


    // Constructors

        //- Construct from components
        twophasekEpsilon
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
    virtual ~twophasekEpsilon() = default;


    // Member Functions

        //- Re-read the coefficients
        virtual bool read();

        //- Effective diffusivity of k
        tmp<volScalarField> DkEff() const
        {
            return tmp<volScalarField>::New
            (
                "DkEff",
                this->nut_/alphak_ + this->nu()
            );
        }

        //- Effective diffusivity of epsilon
        tmp<volScalarField> DepsilonEff() const
        {
            return tmp<volScalarField>::New
            (
                "DepsilonEff",
                this->nut_/alphaEps_ + this->nu()
            );
        }

        //- Turbulent kinetic energy
        virtual tmp<volScalarField> k() const
        {
            return k_;
        }

        //- Its dissipation rate
        virtual tmp<volScalarField> epsilon() const
        {
            return epsilon_;
        }

        //- Solve the equations of k and epsilon and correct nu_t
        virtual void correct();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace RASModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "twophasekEpsilon.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
