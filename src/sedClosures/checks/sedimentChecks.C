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

#include "sedimentChecks.H"
#include "error.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::sediment::badValue
(
    const dictionary& dict,
    const word& key,
    scalar value,
    const string& validRange
)
{
    FatalIOErrorInFunction(dict)
        << "Invalid value " << value << " for keyword '" << key
        << "' in " << dict.name() << nl
        << "    valid: " << validRange.c_str() << nl
        << exit(FatalIOError);
}


Foam::scalar Foam::sediment::readPositive
(
    const dictionary& dict,
    const word& key
)
{
    const scalar value = dict.get<scalar>(key);
    if (!(value > 0))
    {
        badValue(dict, key, value, key + " > 0");
    }
    return value;
}


Foam::scalar Foam::sediment::readPositive
(
    const dictionary& dict,
    const word& key,
    scalar deflt
)
{
    return dict.found(key) ? readPositive(dict, key) : deflt;
}


Foam::scalar Foam::sediment::readNonNegative
(
    const dictionary& dict,
    const word& key
)
{
    const scalar value = dict.get<scalar>(key);
    if (!(value >= 0))
    {
        badValue(dict, key, value, key + " >= 0");
    }
    return value;
}


Foam::scalar Foam::sediment::readNonNegative
(
    const dictionary& dict,
    const word& key,
    scalar deflt
)
{
    return dict.found(key) ? readNonNegative(dict, key) : deflt;
}


Foam::scalar Foam::sediment::readInOpenRange
(
    const dictionary& dict,
    const word& key,
    scalar lower,
    scalar upper
)
{
    const scalar value = dict.get<scalar>(key);
    if (!(value > lower && value < upper))
    {
        badValue
        (
            dict,
            key,
            value,
            Foam::name(lower) + " < " + key + " < " + Foam::name(upper)
        );
    }
    return value;
}


Foam::scalar Foam::sediment::readInOpenRange
(
    const dictionary& dict,
    const word& key,
    scalar lower,
    scalar upper,
    scalar deflt
)
{
    return dict.found(key) ? readInOpenRange(dict, key, lower, upper) : deflt;
}


// ************************************************************************* //
