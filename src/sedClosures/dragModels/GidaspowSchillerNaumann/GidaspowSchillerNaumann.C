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

#include "GidaspowSchillerNaumann.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace dragModels
{
    defineTypeNameAndDebug(GidaspowSchillerNaumann, 0);
    addToRunTimeSelectionTable(dragModel, GidaspowSchillerNaumann, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::dragModels::GidaspowSchillerNaumann::GidaspowSchillerNaumann
(
    const dictionary& dict,
    const phase& dispersed,
    const phase& continuous
)
:
    dragModel(dict, dispersed, continuous)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::sediment::dragModels::GidaspowSchillerNaumann::K
(
    const volScalarField& alphaD,
    const volScalarField& magUr
) const
{
    const volScalarField alphaC(alphaContinuous(alphaD));
    const dimensionedScalar D(dragDiameter());
    const dimensionedScalar& nuC = continuous_.nu();

    const volScalarField Re(alphaC*magUr*D/nuC);

    // Cd*|U_r|, written without dividing by |U_r|
    const volScalarField CdMagUr
    (
        pos0(1000 - Re)*24*nuC/(alphaC*D)*(1 + 0.15*pow(Re, 0.687))
      + neg(1000 - Re)*0.44*magUr
    );

    return
        0.75*continuous_.rho()*CdMagUr
       *pow(alphaC, -dispersed_.hExp())/D;
}


// ************************************************************************* //
