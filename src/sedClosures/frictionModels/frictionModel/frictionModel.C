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

#include "frictionModel.H"
#include "sedimentChecks.H"
#include "sedimentSelect.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
    defineTypeNameAndDebug(frictionModel, 0);
    defineRunTimeSelectionTable(frictionModel, dictionary);
}
}

const Foam::dimensionedScalar Foam::sediment::frictionModel::pSmall
(
    "pSmall",
    dimPressure,
    1e-10
);


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::frictionModel::frictionModel
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb,
    const bool readParameters,
    const scalar musDefault,
    const scalar mu2Default,
    const scalar I0Default
)
:
    phasea_(phasea),
    phaseb_(phaseb),
    mus_(musDefault),
    mu2_(mu2Default),
    I0_(I0Default),
    Dsmall_("Dsmall", inv(dimTime), 1e-6)
{
    if (!readParameters)
    {
        return;
    }

    mus_ = readNonNegative(dict, "mus", dimless, musDefault);
    mu2_ = readNonNegative(dict, "mu2", dimless, mu2Default);
    I0_ = readPositive(dict, "I0", dimless, I0Default);
    Dsmall_.value() = readPositive(dict, "Dsmall", inv(dimTime), 1e-6);

    if (mu2_ < mus_)
    {
        badValue(dict, "mu2", mu2_, "mu2 >= mus = " + Foam::name(mus_));
    }

    Info<< "    mus: " << mus_ << ", mu2: " << mu2_ << ", I0: " << I0_
        << ", Dsmall: " << Dsmall_.value() << endl;
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sediment::frictionModel>
Foam::sediment::frictionModel::New
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
{
    return selectConstructor
    (
        dict,
        "FrictionModel",
        *dictionaryConstructorTablePtr_,
        HashTable<word>({{"MuIdimLess", "MuI"}, {"MuIvdimLess", "MuIv"}})
    )(dict, phasea, phaseb);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::sediment::frictionModel::pSPositive(const volScalarField& pS)
{
    return max(pS, pSmall);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::sediment::frictionModel::muI
(
    const volScalarField& pS,
    const volScalarField& magS
) const
{
    const volScalarField In(I(pS, magS));

    // Eq. 14 with (I0/I + 1)^-1 = I/(I0 + I)
    return mus_ + (mu2_ - mus_)*In/(I0_ + In);
}


Foam::tmp<Foam::volScalarField> Foam::sediment::frictionModel::nuFra
(
    const volScalarField& pS,
    const volScalarField& magS,
    const volScalarField& muI
) const
{
    // Eq. 16
    return muI*max(pS, dimensionedScalar(dimPressure, Zero))
       /(phasea_.rho()*sqrt(sqr(magS) + sqr(Dsmall_)));
}


// ************************************************************************* //
