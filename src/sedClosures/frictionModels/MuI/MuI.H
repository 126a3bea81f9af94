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
    Foam::sediment::frictionModels::MuI

Description
    mu(I) rheology of the grain-inertia regime, with the inertial number

        I = d |S| / sqrt(p^s/rho_a)

    (p^s floored at pSmall).  Defaults are the paper's inertial set
    mu_1 = 0.4, mu_2 = 0.7, I_0 = 0.3.

Usage
    In constant/granularRheologyProperties:
    \verbatim
    FrictionModel   MuI;
    mus             0.4;
    mu2             0.7;
    I0              0.3;
    Dsmall          1e-6;
    \endverbatim

    \table
        Property | Description                               | Required | Default
        mus      | Static friction coefficient mu_1, >= 0    | no       | 0.4
        mu2      | Saturation friction coefficient mu_2, >= mus | no    | 0.7
        I0       | Reference number I_0, > 0                 | no       | 0.3
        Dsmall   | Regularisation lambda_r of Eq. 16 [1/s], > 0 | no    | 1e-6
    \endtable

SourceFiles
    MuI.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_frictionModels_MuI_H
#define sediment_frictionModels_MuI_H

#include "frictionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace frictionModels
{

/*---------------------------------------------------------------------------*\
                             Class MuI Declaration
\*---------------------------------------------------------------------------*/

class MuI
:
    public frictionModel
{
protected:

    // Protected Constructors

        //- Construct, reading the parameters only if readParameters
        MuI
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb,
            const bool readParameters
        );


public:

    //- Runtime type information
    TypeName("MuI");


    // Constructors

        MuI
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    //- Destructor
    virtual ~MuI() = default;


    // Member Functions

        //- Inertial number I
        virtual tmp<volScalarField> I
        (
            const volScalarField& pS,
            const volScalarField& magS
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frictionModels
} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
