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
    Foam::sediment::frictionModels::MuIv

Description
    mu(I_v) rheology of the viscous regime, with the viscous number

        I_v = rho_b nu_b |S| / p^s

    (p^s floored at pSmall).  Defaults are the paper's viscous set
    mu_1 = 0.24, mu_2 = 0.39, I_0 = 0.01.

Usage
    In constant/granularRheologyProperties:
    \verbatim
    FrictionModel   MuIv;
    mus             0.24;
    mu2             0.39;
    I0              0.01;
    Dsmall          1e-6;
    \endverbatim

    \table
        Property | Description                               | Required | Default
        mus      | Static friction coefficient mu_1, >= 0    | no       | 0.24
        mu2      | Saturation friction coefficient mu_2, >= mus | no    | 0.39
        I0       | Reference number I_0, > 0                 | no       | 0.01
        Dsmall   | Regularisation lambda_r of Eq. 16 [1/s], > 0 | no    | 1e-6
    \endtable

SourceFiles
    MuIv.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_frictionModels_MuIv_H
#define sediment_frictionModels_MuIv_H

#include "frictionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace frictionModels
{

/*---------------------------------------------------------------------------*\
                             Class MuIv Declaration
\*---------------------------------------------------------------------------*/

class MuIv
:
    public frictionModel
{
public:

    //- Runtime type information
    TypeName("MuIv");


    // Constructors

        MuIv
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    //- Destructor
    virtual ~MuIv() = default;


    // Member Functions

        //- Viscous number I_v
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
