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
    Foam::sediment::ppModels::none

Description
    No contact pressure: the solver skips the term (it is not evaluated as
    zero).  Only the common keys of ppModel (alphaMax, packingLimiter) are
    read.

Usage
    \verbatim
    ppModel     none;
    alphaMax    0.625;
    \endverbatim

SourceFiles
    nonePpModel.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_ppModels_none_H
#define sediment_ppModels_none_H

#include "ppModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace ppModels
{

/*---------------------------------------------------------------------------*\
                            Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public ppModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        explicit none(const dictionary& dict);


    //- Destructor
    virtual ~none() = default;


    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        //- Zero (not used by the solver)
        virtual tmp<volScalarField> pff(const volScalarField& alpha) const;

        //- Zero (not used by the solver)
        virtual tmp<volScalarField> pffPrime(const volScalarField& alpha) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace ppModels
} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
