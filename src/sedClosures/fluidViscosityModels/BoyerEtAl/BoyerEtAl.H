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
    Foam::sediment::fluidViscosityModels::BoyerEtAl

Description
    Effective viscosity of paper Eq. 7 (after Boyer, Guazzelli and
    Pouliquen 2011):

        nu^eff = nu_b (1 + 2.5 alpha (1 - alpha/alphaMaxG)^-1)

    The factor 1 - alpha/alphaMaxG is floored at 1e-3.

Usage
    In constant/granularRheologyProperties:
    \verbatim
    FluidViscosityModel     BoyerEtAl;
    alphaMaxG               0.625;
    \endverbatim

    \table
        Property  | Description                        | Required | Default
        alphaMaxG | Maximum packing of Eq. 7, in (0, 1) | no      | 0.625
    \endtable

SourceFiles
    BoyerEtAl.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_fluidViscosityModels_BoyerEtAl_H
#define sediment_fluidViscosityModels_BoyerEtAl_H

#include "fluidViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace fluidViscosityModels
{

/*---------------------------------------------------------------------------*\
                          Class BoyerEtAl Declaration
\*---------------------------------------------------------------------------*/

class BoyerEtAl
:
    public fluidViscosityModel
{
    // Private Data

        //- Maximum packing alpha_max of Eq. 7
        scalar alphaMaxG_;

public:

    //- Runtime type information
    TypeName("BoyerEtAl");


    // Constructors

        BoyerEtAl
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    //- Destructor
    virtual ~BoyerEtAl() = default;


    // Member Functions

        virtual wordList keywords() const
        {
            return wordList({"alphaMaxG"});
        }

        virtual tmp<volScalarField> nuEff(const volScalarField& alpha) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fluidViscosityModels
} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
