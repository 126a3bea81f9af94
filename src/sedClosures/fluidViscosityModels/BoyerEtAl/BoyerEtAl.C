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

#include "BoyerEtAl.H"
#include "sedimentChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace fluidViscosityModels
{
    defineTypeNameAndDebug(BoyerEtAl, 0);
    addToRunTimeSelectionTable(fluidViscosityModel, BoyerEtAl, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::fluidViscosityModels::BoyerEtAl::BoyerEtAl
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
:
    fluidViscosityModel(dict, phasea, phaseb),
    alphaMaxG_(readInOpenRange(dict, "alphaMaxG", dimless, 0, 1, 0.625))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::sediment::fluidViscosityModels::BoyerEtAl::nuEff
(
    const volScalarField& alpha
) const
{
    // Eq. 7
    return
        phaseb_.nu()
       *(1 + 2.5*alpha/max(1 - alpha/alphaMaxG_, scalar(1e-3)));
}


// ************************************************************************* //
