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
    Foam::sediment::frictionModels::none

Description
    No frictional stress: the solver skips Eqs. 13-16.

Usage
    In constant/granularRheologyProperties:
    \verbatim
    FrictionModel   none;
    \endverbatim

SourceFiles
    noneFriction.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_frictionModels_none_H
#define sediment_frictionModels_none_H

#include "frictionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace frictionModels
{

/*---------------------------------------------------------------------------*\
                             Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public frictionModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        none
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    //- Destructor
    virtual ~none() = default;


    // Member Functions

        virtual wordList keywords() const
        {
            return wordList();
        }

        virtual bool active() const
        {
            return false;
        }

        //- Zero (not used by the solver)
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
