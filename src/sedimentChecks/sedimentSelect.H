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

Description
    Run-time selection helper shared by the closure families: reads the
    model name under a keyword and returns the constructor from the table,
    or a FatalIOError naming the file, the keyword and the valid models
    (also when the keyword is missing).  A name of the optional table
    sedFoamModels (sedFoam's models that this solver does not have) is
    reported as such, with the nearest model of this solver.

\*---------------------------------------------------------------------------*/

#ifndef sedimentSelect_H
#define sedimentSelect_H

#include "dictionary.H"
#include "error.H"
#include "OStringStream.H"
#include "FlatOutput.H"
#include "HashTable.H"
#include "sedimentChecks.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{

template<class ConstructorTable>
typename ConstructorTable::mapped_type selectConstructor
(
    const dictionary& dict,
    const word& key,
    const ConstructorTable& table,
    const HashTable<word>& sedFoamModels = HashTable<word>()
)
{
    if (!dict.found(key))
    {
        OStringStream valid;
        valid << "one of " << flatOutput(table.sortedToc());
        requireEntry(dict, key, valid.str());
    }

    const word modelType(dict.get<word>(key));

    Info<< "    " << key << ": " << modelType << endl;

    auto cstrIter = table.cfind(modelType);

    if (!cstrIter.found() && sedFoamModels.found(modelType))
    {
        FatalIOErrorInFunction(dict)
            << key << " " << modelType << " in " << dict.name()
            << " is a sedFoam model that overSedDyMFoam does not have" << nl
            << "    nearest valid model: " << sedFoamModels[modelType] << nl
            << "    valid models: " << flatOutput(table.sortedToc()) << nl
            << exit(FatalIOError);
    }

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup(dict, key, modelType, table)
            << exit(FatalIOError);
    }

    return *cstrIter;
}

} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
