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
#include "sedimentChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
    defineTypeNameAndDebug(ppModel, 0);
    defineRunTimeSelectionTable(ppModel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::ppModel::ppModel(const dictionary& dict)
:
    alphaMax_(readInOpenRange(dict, "alphaMax", dimless, 0, 1)),
    packingLimiter_(dict.lookupOrDefault<bool>("packingLimiter", true))
{}


// ************************************************************************* //
