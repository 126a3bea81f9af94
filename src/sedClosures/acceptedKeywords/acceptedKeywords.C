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

#include "acceptedKeywords.H"

// * * * * * * * * * * * * * * * Global Data * * * * * * * * * * * * * * * * //

const Foam::wordList Foam::sediment::acceptedKeywords::transportProperties
({
    "transportModel", "nu", "Dsmall", "nuMaxExp", "bidispersity",
    "alphaAlpha", "Cvm", "Cl"
});


const Foam::wordList Foam::sediment::acceptedKeywords::phase
({
    "d_l", "aE", "bE"
});


// The drag model of a phase that dragPhase does not use
const Foam::wordList Foam::sediment::acceptedKeywords::interfacialProperties
({
    "dragModela", "dragModelb"
});


// JohnsonJackson's keywords (for the model none) and older spellings
const Foam::wordList Foam::sediment::acceptedKeywords::ppProperties
({
    "alphaMinFriction", "Fr", "eta0", "eta1", "eta", "p", "eta0_", "eta1_"
});


// The keywords of every friction, shear-pressure and fluid-viscosity model
// (for the models not selected, or granularRheology off), and sedFoam's
const Foam::wordList
Foam::sediment::acceptedKeywords::granularRheologyProperties
({
    "FrictionModel", "PPressureModel", "FluidViscosityModel",
    "granularDilatancy", "relaxPa", "mus", "mu2", "I0", "Dsmall",
    "alphaMaxG", "Bphi", "n", "BulkFactor", "alpha_c", "K_dila", "PaMin",
    "tau_inv_min", "DilatancyModel", "granularCohesion"
});


// ************************************************************************* //
