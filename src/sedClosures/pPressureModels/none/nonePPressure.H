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
    Foam::sediment::pPressureModels::none

Description
    No shear-induced particle pressure: p_s^s = 0 and the solver skips
    Eqs. 10-12.

Usage
    In constant/granularRheologyProperties:
    \verbatim
    PPressureModel  none;
    \endverbatim

SourceFiles
    nonePPressure.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_pPressureModels_none_H
#define sediment_pPressureModels_none_H

#include "pPressureModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace pPressureModels
{

/*---------------------------------------------------------------------------*\
                             Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public pPressureModel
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

        virtual bool active() const
        {
            return false;
        }

        //- Zero (not used by the solver)
        virtual tmp<volScalarField> pInf
        (
            const volScalarField& alpha,
            const volScalarField& magS
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace pPressureModels
} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
