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

#include "sedimentPhase.H"
#include "sedimentChecks.H"
#include "acceptedKeywords.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::phase::phase
(
    const dictionary& transportProperties,
    const word& name,
    const bool allowZeroViscosity
)
:
    name_(name),
    rho_("rho", dimDensity, Zero),
    nu_("nu", dimViscosity, Zero),
    d_("d", dimLength, Zero),
    sF_(1),
    hExp_(2.65)
{
    requireEntry
    (
        transportProperties,
        "phase" + name,
        "a sub-dictionary { rho ...; nu ...; d ...; }"
    );
    if (!transportProperties.isDict("phase" + name))
    {
        badValue
        (
            transportProperties,
            "phase" + name,
            "(not a dictionary)",
            "a sub-dictionary { rho ...; nu ...; d ...; }"
        );
    }
    const dictionary& dict = transportProperties.subDict("phase" + name);

    rho_.value() = readPositive(dict, "rho", dimDensity);
    nu_.value() =
        allowZeroViscosity
      ? readNonNegative(dict, "nu", dimViscosity)
      : readPositive(dict, "nu", dimViscosity);
    d_.value() = readPositive(dict, "d", dimLength);
    sF_ = readPositive(dict, "sF", dimless, 1.0);
    hExp_ = readNonNegative(dict, "hExp", dimless, 2.65);

    checkKeywords
    (
        dict,
        {"rho", "nu", "d", "sF", "hExp"},
        acceptedKeywords::phase
    );
}


// ************************************************************************* //
