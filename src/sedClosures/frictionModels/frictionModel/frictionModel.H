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
    Foam::sediment::frictionModel

Description
    Base class of the mu(I) frictional rheology of the particle phase,
    selected by the keyword FrictionModel of
    constant/granularRheologyProperties.

    A model defines the dimensionless number I (inertial or viscous); the
    base class turns it into the friction coefficient (Eq. 14)

        mu(I) = mus + (mu2 - mus) I/(I0 + I)

    (Eq. 14 rewritten without dividing by I) and the frictional viscosity
    (Eq. 16)

        nu_s = mu(I) p^s / (rho_a sqrt(|S|^2 + Dsmall^2))

    Here |S| = sqrt(2 S:S), with S the deviatoric strain rate of Eq. 6, so
    that |S| is the shear rate du/dy of a simple shear and the stress
    tau = 2 rho_a nu_s S of Eq. 15 has the Coulomb ratio tau_xy/p^s = mu(I).
    The solver caps nu_s at nuMax of transportProperties.

SourceFiles
    frictionModel.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_frictionModel_H
#define sediment_frictionModel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "sedimentPhase.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{

/*---------------------------------------------------------------------------*\
                        Class frictionModel Declaration
\*---------------------------------------------------------------------------*/

class frictionModel
{
protected:

    // Protected Data

        const phase& phasea_;

        const phase& phaseb_;

        //- Static friction coefficient mu_1
        scalar mus_;

        //- Saturation friction coefficient mu_2
        scalar mu2_;

        //- Reference number I_0
        scalar I0_;

        //- Regularisation lambda_r of Eq. 16 [1/s]
        dimensionedScalar Dsmall_;


    // Protected Member Functions

        //- Particle pressure floored at pSmall, for the division in I
        static tmp<volScalarField> pSPositive(const volScalarField& pS);


public:

    //- Runtime type information
    TypeName("frictionModel");

    //- Floor of the particle pressure in the definition of I [Pa]
    static const dimensionedScalar pSmall;


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            frictionModel,
            dictionary,
            (
                const dictionary& dict,
                const phase& phasea,
                const phase& phaseb
            ),
            (dict, phasea, phaseb)
        );


    // Constructors

        //- Construct, reading mus, mu2, I0, Dsmall with the given defaults;
        //- a model that is not active passes readParameters = false
        frictionModel
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb,
            const bool readParameters,
            const scalar musDefault = 0,
            const scalar mu2Default = 0,
            const scalar I0Default = 1
        );


    // Selectors

        //- Select by the keyword FrictionModel
        static autoPtr<frictionModel> New
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    //- Destructor
    virtual ~frictionModel() = default;


    // Member Functions

        //- The keywords of constant/granularRheologyProperties that the model reads
        virtual wordList keywords() const
        {
            return wordList({"mus", "mu2", "I0", "Dsmall"});
        }

        //- False when the frictional stress is switched off
        virtual bool active() const
        {
            return true;
        }

        //- Dimensionless number I (inertial) or I_v (viscous)
        virtual tmp<volScalarField> I
        (
            const volScalarField& pS,
            const volScalarField& magS
        ) const = 0;

        //- Friction coefficient mu(I), Eq. 14
        tmp<volScalarField> muI
        (
            const volScalarField& pS,
            const volScalarField& magS
        ) const;

        //- Frictional kinematic viscosity nu_s [m2/s], Eq. 16
        tmp<volScalarField> nuFra
        (
            const volScalarField& pS,
            const volScalarField& magS,
            const volScalarField& muI
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
