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

#include "MuIPPressure.H"
#include "sedimentChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace pPressureModels
{
    defineTypeNameAndDebug(MuIPPressure, 0);
    addToRunTimeSelectionTable(pPressureModel, MuIPPressure, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::pPressureModels::MuIPPressure::MuIPPressure
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
:
    pPressureModel(dict, phasea, phaseb),
    alphaMaxG_(readInOpenRange(dict, "alphaMaxG", dimless, 0, 1, 0.625)),
    Bphi_(readPositive(dict, "Bphi", dimless, 0.31))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::sediment::pPressureModels::MuIPPressure::pInf
(
    const volScalarField& alpha,
    const volScalarField& magS
) const
{
    // Eq. 10
    return
        phasea_.rho()
       *sqr(Bphi_*phasea_.d()*magS*alpha/max(alphaMaxG_ - alpha, alphaGapMin));
}


// ************************************************************************* //
