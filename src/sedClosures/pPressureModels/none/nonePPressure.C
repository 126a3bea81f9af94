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

#include "nonePPressure.H"
#include "sedimentChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace pPressureModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(pPressureModel, none, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::pPressureModels::none::none
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
:
    pPressureModel(dict, phasea, phaseb)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::sediment::pPressureModels::none::pInf
(
    const volScalarField& alpha,
    const volScalarField&
) const
{
    return volScalarField::New
    (
        "pInf",
        alpha.mesh(),
        dimensionedScalar(dimPressure, Zero)
    );
}


// ************************************************************************* //
