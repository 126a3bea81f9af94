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

#include "ppModel.H"
#include "sedimentSelect.H"
#include "sedimentChecks.H"
#include "acceptedKeywords.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sediment::ppModel>
Foam::sediment::ppModel::New(const dictionary& dict)
{
    Info<< "Contact pressure (" << dict.name() << ")" << endl;

    const HashTable<word> sedFoamModels
    ({
        {"Chauchat", "JohnsonJackson"},
        {"Hsu", "JohnsonJackson"},
        {"MerckelbachKranenburg", "JohnsonJackson"}
    });

    autoPtr<ppModel> model
    (
        selectConstructor
        (
            dict,
            "ppModel",
            *dictionaryConstructorTablePtr_,
            sedFoamModels
        )(dict)
    );

    wordList used({"ppModel"});
    used.append(model->keywords());
    checkKeywords(dict, used, acceptedKeywords::ppProperties);

    return model;
}


// ************************************************************************* //
