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
    Foam::sediment::fluidViscosityModels::none

Description
    No viscosity correction: nu^eff = nu_b, the constant fluid viscosity.
    The solver then uses nu_b directly and evaluates nothing.

Usage
    In constant/granularRheologyProperties:
    \verbatim
    FluidViscosityModel     none;
    \endverbatim

SourceFiles
    noneFluidViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_fluidViscosityModels_none_H
#define sediment_fluidViscosityModels_none_H

#include "fluidViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace fluidViscosityModels
{

/*---------------------------------------------------------------------------*\
                             Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public fluidViscosityModel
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

        virtual tmp<volScalarField> nuEff(const volScalarField& alpha) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fluidViscosityModels
} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
