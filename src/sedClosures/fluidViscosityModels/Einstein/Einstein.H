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
    Foam::sediment::fluidViscosityModels::Einstein

Description
    Einstein's dilute-suspension viscosity:

        nu^eff = nu_b (1 + 2.5 alpha)

Usage
    In constant/granularRheologyProperties:
    \verbatim
    FluidViscosityModel     Einstein;
    \endverbatim
    No keys of its own.

SourceFiles
    Einstein.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_fluidViscosityModels_Einstein_H
#define sediment_fluidViscosityModels_Einstein_H

#include "fluidViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace fluidViscosityModels
{

/*---------------------------------------------------------------------------*\
                           Class Einstein Declaration
\*---------------------------------------------------------------------------*/

class Einstein
:
    public fluidViscosityModel
{
public:

    //- Runtime type information
    TypeName("Einstein");


    // Constructors

        Einstein
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    //- Destructor
    virtual ~Einstein() = default;


    // Member Functions

        virtual tmp<volScalarField> nuEff(const volScalarField& alpha) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fluidViscosityModels
} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
