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

#include "noneFluidViscosity.H"
#include "sedimentChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace fluidViscosityModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(fluidViscosityModel, none, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::fluidViscosityModels::none::none
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
:
    fluidViscosityModel(dict, phasea, phaseb)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::sediment::fluidViscosityModels::none::nuEff
(
    const volScalarField& alpha
) const
{
    return volScalarField::New
    (
        "nuEff",
        alpha.mesh(),
        phaseb_.nu()
    );
}


// ************************************************************************* //
