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

#include "Einstein.H"
#include "sedimentChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace fluidViscosityModels
{
    defineTypeNameAndDebug(Einstein, 0);
    addToRunTimeSelectionTable(fluidViscosityModel, Einstein, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::fluidViscosityModels::Einstein::Einstein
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
Foam::sediment::fluidViscosityModels::Einstein::nuEff
(
    const volScalarField& alpha
) const
{
    return phaseb_.nu()*(1 + 2.5*alpha);
}


// ************************************************************************* //
