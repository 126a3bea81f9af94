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

#include "dragModel.H"
#include "sedimentSelect.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sediment::dragModel> Foam::sediment::dragModel::New
(
    const dictionary& dict,
    const word& modelKey,
    const phase& dispersed,
    const phase& continuous
)
{
    // sedFoam's drag models: the nearest of this solver
    const HashTable<word> sedFoamModels
    ({
        {"Beetstra", "GidaspowSchillerNaumann"},
        {"DallaValle", "GidaspowSchillerNaumann"},
        {"Engelund", "GidaspowSchillerNaumann"},
        {"Gibilaro", "GidaspowSchillerNaumann"},
        {"GidaspowErgunWenYu", "Ergun"},
        {"SchillerNaumann", "GidaspowSchillerNaumann"},
        {"SyamlalOBrien", "GidaspowSchillerNaumann"},
        {"WenYu", "GidaspowSchillerNaumann"}
    });

    return selectConstructor
    (
        dict,
        modelKey,
        *dictionaryConstructorTablePtr_,
        sedFoamModels
    )
    (
        dict,
        dispersed,
        continuous
    );
}


// ************************************************************************* //
