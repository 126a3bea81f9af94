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

#include "pPressureModel.H"
#include "sedimentSelect.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
    defineTypeNameAndDebug(pPressureModel, 0);
    defineRunTimeSelectionTable(pPressureModel, dictionary);
}
}

const Foam::scalar Foam::sediment::pPressureModel::alphaGapMin = 1e-4;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::pPressureModel::pPressureModel
(
    const dictionary&,
    const phase& phasea,
    const phase& phaseb
)
:
    phasea_(phasea),
    phaseb_(phaseb)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sediment::pPressureModel>
Foam::sediment::pPressureModel::New
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
{
    return selectConstructor
    (
        dict,
        "PPressureModel",
        *dictionaryConstructorTablePtr_
    )(dict, phasea, phaseb);
}


// ************************************************************************* //
