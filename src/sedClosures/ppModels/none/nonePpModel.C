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

#include "nonePpModel.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace ppModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(ppModel, none, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::ppModels::none::none(const dictionary& dict)
:
    ppModel(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::sediment::ppModels::none::pff(const volScalarField& alpha) const
{
    return volScalarField::New
    (
        "pff",
        alpha.mesh(),
        dimensionedScalar(dimPressure, Zero)
    );
}


Foam::tmp<Foam::volScalarField>
Foam::sediment::ppModels::none::pffPrime(const volScalarField& alpha) const
{
    return volScalarField::New
    (
        "pffPrime",
        alpha.mesh(),
        dimensionedScalar(dimPressure, Zero)
    );
}


// ************************************************************************* //
