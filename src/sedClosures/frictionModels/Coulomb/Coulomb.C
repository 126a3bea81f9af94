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

#include "Coulomb.H"
#include "sedimentChecks.H"
#include "FlatOutput.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace frictionModels
{
    defineTypeNameAndDebug(Coulomb, 0);
    addToRunTimeSelectionTable(frictionModel, Coulomb, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::frictionModels::Coulomb::Coulomb
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
:
    MuI(dict, phasea, phaseb, false)
{
    mus_ = readNonNegative(dict, "mus", dimless, 0.4);
    mu2_ = mus_;
    Dsmall_.value() = readPositive(dict, "Dsmall", inv(dimTime), 1e-6);

    Info<< "    Coulomb: mu(I) of MuI with mu2 = mus = " << mus_
        << " (constant friction coefficient), Dsmall: " << Dsmall_.value()
        << endl;
}


// ************************************************************************* //
