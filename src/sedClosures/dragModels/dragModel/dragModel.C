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

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
    defineTypeNameAndDebug(dragModel, 0);
    defineRunTimeSelectionTable(dragModel, dictionary);
}
}

const Foam::scalar Foam::sediment::dragModel::residualAlpha = 1e-6;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::dragModel::dragModel
(
    const dictionary&,
    const phase& dispersed,
    const phase& continuous
)
:
    dispersed_(dispersed),
    continuous_(continuous)
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::sediment::dragModel::alphaContinuous(const volScalarField& alphaD)
{
    return max(scalar(1) - alphaD, residualAlpha);
}


Foam::dimensionedScalar Foam::sediment::dragModel::dragDiameter() const
{
    return dispersed_.sF()*dispersed_.d();
}


// ************************************************************************* //
