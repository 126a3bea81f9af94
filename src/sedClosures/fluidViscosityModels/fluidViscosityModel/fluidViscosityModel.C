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

\*---------------------------------------------------------------------------*/

#include "fluidViscosityModel.H"
#include "sedimentSelect.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
    defineTypeNameAndDebug(fluidViscosityModel, 0);
    defineRunTimeSelectionTable(fluidViscosityModel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::fluidViscosityModel::fluidViscosityModel
(
    const dictionary&,
    const phase&,
    const phase& phaseb
)
:
    phaseb_(phaseb)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sediment::fluidViscosityModel>
Foam::sediment::fluidViscosityModel::New
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
{
    return selectConstructor
    (
        dict,
        "FluidViscosityModel",
        *dictionaryConstructorTablePtr_,
        HashTable<word>({{"KriegerDougherty", "BoyerEtAl"}})
    )(dict, phasea, phaseb);
}


// ************************************************************************* //
