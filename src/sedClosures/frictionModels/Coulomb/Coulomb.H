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
    Foam::sediment::frictionModels::Coulomb

Description
    sedFoam's Coulomb friction: the mu(I) rheology of MuI with mu2 = mus,
    i.e. the constant friction coefficient mu(I) = mus, and the frictional
    viscosity (Eq. 16)

        nu_s = mus p^s / (rho_a sqrt(|S|^2 + Dsmall^2))

    The results are those of FrictionModel MuI with mu2 equal to mus.
    Entries mu2 and I0 (sedFoam's cases give them) are not used; the log
    says so.

Usage
    In constant/granularRheologyProperties:
    \verbatim
    FrictionModel   Coulomb;
    mus             0.38;
    Dsmall          1e-6;
    \endverbatim

    \table
        Property | Description                               | Required | Default
        mus      | Friction coefficient mu_1 (= mu_2), >= 0  | no       | 0.4
        Dsmall   | Regularisation lambda_r of Eq. 16 [1/s], > 0 | no    | 1e-6
        mu2      | Not used (mu2 = mus)                      | no       |
        I0       | Not used                                  | no       |
    \endtable

SourceFiles
    Coulomb.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_frictionModels_Coulomb_H
#define sediment_frictionModels_Coulomb_H

#include "MuI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace frictionModels
{

/*---------------------------------------------------------------------------*\
                           Class Coulomb Declaration
\*---------------------------------------------------------------------------*/

class Coulomb
:
    public MuI
{
public:

    //- Runtime type information
    TypeName("Coulomb");


    // Constructors

        Coulomb
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    //- Destructor
    virtual ~Coulomb() = default;


    // Member Functions

        virtual wordList keywords() const
        {
            return wordList({"mus", "Dsmall"});
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frictionModels
} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
