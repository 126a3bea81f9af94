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

#include "MuIvPPressure.H"
#include "sedimentChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace pPressureModels
{
    defineTypeNameAndDebug(MuIvPPressure, 0);
    addToRunTimeSelectionTable(pPressureModel, MuIvPPressure, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::pPressureModels::MuIvPPressure::MuIvPPressure
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
:
    pPressureModel(dict, phasea, phaseb),
    alphaMaxG_(readInOpenRange(dict, "alphaMaxG", dimless, 0, 1, 0.625))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::sediment::pPressureModels::MuIvPPressure::pInf
(
    const volScalarField& alpha,
    const volScalarField& magS
) const
{
    // Eq. 11
    return
        phaseb_.rho()*phaseb_.nu()*magS
       *sqr(alpha/max(alphaMaxG_ - alpha, alphaGapMin));
}


// ************************************************************************* //
