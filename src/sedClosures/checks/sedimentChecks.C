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
#include "Switch.H"
#include "OStringStream.H"
#include "FlatOutput.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The entry of key (which must exist) as it is written in the file
Foam::string entryText(const Foam::entry& e)
{
    using namespace Foam;

    if (!e.isStream())
    {
        return "(a dictionary)";
    }

    OStringStream os;
    const ITstream& is = e.stream();
    forAll(is, i)
    {
        os  << (i ? " " : "") << is[i];
    }
    return os.str();
}


// Mandatory single number; anything else is reported with validRange
Foam::scalar readNumber
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::string& validRange
)
{
    using namespace Foam;

    sediment::requireEntry(dict, key, validRange);

    const entry& e = *dict.findEntry(key, keyType::REGEX);
    if (e.isStream())
    {
        const ITstream& is = e.stream();
        if (is.size() == 1 && is[0].isNumber())
        {
            return is[0].number();
        }
    }

    sediment::badValue(dict, key, entryText(e), validRange + " (a number)");
    return 0;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::sediment::requireEntry
(
    const dictionary& dict,
    const word& key,
    const string& valid
)
{
    if (!dict.found(key))
    {
        FatalIOErrorInFunction(dict)
            << "Missing keyword '" << key << "' in " << dict.name() << nl
            << "    valid: " << valid.c_str() << nl
            << "    keywords found: " << flatOutput(dict.toc()) << nl
            << exit(FatalIOError);
    }
}


bool Foam::sediment::readSwitch(const dictionary& dict, const word& key)
{
    const string valid("on/off (yes/no, true/false)");

    requireEntry(dict, key, valid);

    const entry& e = *dict.findEntry(key, keyType::REGEX);
    if (e.isStream())
    {
        const ITstream& is = e.stream();
        if (is.size() == 1 && is[0].isWord())
        {
            const Switch sw(is[0].wordToken(), true);
            if (sw.valid())
            {
                return bool(sw);
            }
        }
    }

    badValue(dict, key, entryText(e), valid);
    return false;
}


void Foam::sediment::badValue
(
    const dictionary& dict,
    const word& key,
    const string& value,
    const string& validRange
)
{
    FatalIOErrorInFunction(dict)
        << "Invalid value '" << value.c_str() << "' for keyword '" << key
        << "' in " << dict.name() << nl
        << "    valid: " << validRange.c_str() << nl
        << exit(FatalIOError);
}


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
    const scalar value = readNumber(dict, key, key + " > 0");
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
    const scalar value = readNumber(dict, key, key + " >= 0");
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
    const string validRange
    (
        Foam::name(lower) + " < " + key + " < " + Foam::name(upper)
    );
    const scalar value = readNumber(dict, key, validRange);
    if (!(value > lower && value < upper))
    {
        badValue(dict, key, value, validRange);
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
