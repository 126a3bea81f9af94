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

#include "JohnsonJackson.H"
#include "sedimentChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace ppModels
{
    defineTypeNameAndDebug(JohnsonJackson, 0);
    addToRunTimeSelectionTable(ppModel, JohnsonJackson, dictionary);
}
}
}

const Foam::scalar Foam::sediment::ppModels::JohnsonJackson::alphaGapMin =
    1e-4;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::ppModels::JohnsonJackson::JohnsonJackson
(
    const dictionary& dict
)
:
    ppModel(dict),
    alphaMinFriction_
    (
        readInOpenRange(dict, "alphaMinFriction", dimless, 0, alphaMax_)
    ),
    Fr_("Fr", dimPressure, readNonNegative(dict, "Fr", dimPressure)),
    eta0_(readPositive(dict, "eta0", dimless, 3)),
    eta1_(readNonNegative(dict, "eta1", dimless, 5))
{
    Info<< "    alphaMax: " << alphaMax_
        << ", alphaMinFriction: " << alphaMinFriction_
        << ", Fr: " << Fr_.value()
        << ", eta0: " << eta0_ << ", eta1: " << eta1_ << endl;
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::sediment::ppModels::JohnsonJackson::excess
(
    const volScalarField& alpha
) const
{
    return max(alpha - alphaMinFriction_, scalar(0));
}


Foam::tmp<Foam::volScalarField>
Foam::sediment::ppModels::JohnsonJackson::gap
(
    const volScalarField& alpha
) const
{
    return max(alphaMax_ - alpha, alphaGapMin);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::sediment::ppModels::JohnsonJackson::pff
(
    const volScalarField& alpha
) const
{
    // Eq. 9
    return Fr_*pow(excess(alpha), eta0_)/pow(gap(alpha), eta1_);
}


Foam::tmp<Foam::volScalarField>
Foam::sediment::ppModels::JohnsonJackson::pffPrime
(
    const volScalarField& alpha
) const
{
    const volScalarField x(excess(alpha));
    const volScalarField y(gap(alpha));

    // d/dalpha of Eq. 9; the floored gap is held constant.  x is floored
    // inside pow so that eta0 < 1 gives 0 (not 0*inf) below alpha_rlp
    return
        Fr_*pos(x)
       *(
            eta0_*pow(max(x, ROOTVSMALL), eta0_ - 1)/pow(y, eta1_)
          + pos(alphaMax_ - alpha - alphaGapMin)
           *eta1_*pow(x, eta0_)/pow(y, eta1_ + 1)
        );
}


// ************************************************************************* //
