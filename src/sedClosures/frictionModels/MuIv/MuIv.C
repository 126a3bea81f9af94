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

#include "MuIv.H"
#include "sedimentChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace frictionModels
{
    defineTypeNameAndDebug(MuIv, 0);
    addToRunTimeSelectionTable(frictionModel, MuIv, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::frictionModels::MuIv::MuIv
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
:
    frictionModel(dict, phasea, phaseb, true, 0.24, 0.39, 0.01)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::sediment::frictionModels::MuIv::I
(
    const volScalarField& pS,
    const volScalarField& magS
) const
{
    return phaseb_.rho()*phaseb_.nu()*magS/pSPositive(pS);
}


// ************************************************************************* //
