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

#include "Ergun.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace dragModels
{
    defineTypeNameAndDebug(Ergun, 0);
    addToRunTimeSelectionTable(dragModel, Ergun, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::dragModels::Ergun::Ergun
(
    const dictionary& dict,
    const phase& dispersed,
    const phase& continuous
)
:
    dragModel(dict, dispersed, continuous)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::sediment::dragModels::Ergun::K
(
    const volScalarField& alphaD,
    const volScalarField& magUr
) const
{
    const volScalarField alphaC(alphaContinuous(alphaD));
    const dimensionedScalar D(dragDiameter());
    const dimensionedScalar& rhoC = continuous_.rho();

    return
        150*alphaD*rhoC*continuous_.nu()/(sqr(alphaC)*sqr(D))
      + 1.75*rhoC*magUr/(alphaC*D);
}


// ************************************************************************* //
