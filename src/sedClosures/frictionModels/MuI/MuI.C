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

#include "MuI.H"
#include "sedimentChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace frictionModels
{
    defineTypeNameAndDebug(MuI, 0);
    addToRunTimeSelectionTable(frictionModel, MuI, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::frictionModels::MuI::MuI
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
:
    MuI(dict, phasea, phaseb, true)
{}


Foam::sediment::frictionModels::MuI::MuI
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb,
    const bool readParameters
)
:
    frictionModel(dict, phasea, phaseb, readParameters, 0.4, 0.7, 0.3)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::sediment::frictionModels::MuI::I
(
    const volScalarField& pS,
    const volScalarField& magS
) const
{
    return phasea_.d()*magS*sqrt(phasea_.rho()/pSPositive(pS));
}


// ************************************************************************* //
