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

#include "noneFriction.H"
#include "sedimentChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace frictionModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(frictionModel, none, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::frictionModels::none::none
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
:
    frictionModel(dict, phasea, phaseb, false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::sediment::frictionModels::none::I
(
    const volScalarField& pS,
    const volScalarField&
) const
{
    return volScalarField::New
    (
        "I",
        pS.mesh(),
        dimensionedScalar(dimless, Zero)
    );
}


// ************************************************************************* //
