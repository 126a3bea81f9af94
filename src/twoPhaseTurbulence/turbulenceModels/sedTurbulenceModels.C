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

Description
    The turbulence models of the fluid phase: OpenFOAM's phase-incompressible
    turbulence framework instantiated for sedFluidTransport (as DPMFoam does
    for its continuous phase), with sedFoam's two-phase RAS models.  The
    solver constructs no model for laminar flow.

\*---------------------------------------------------------------------------*/

#include "PhaseIncompressibleTurbulenceModel.H"
#include "sedFluidTransport.H"
#include "addToRunTimeSelectionTable.H"
#include "makeTurbulenceModel.H"

#include "laminarModel.H"
#include "RASModel.H"
#include "LESModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeTurbulenceModelTypes
(
    volScalarField,
    geometricOneField,
    incompressibleTurbulenceModel,
    PhaseIncompressibleTurbulenceModel,
    sedFluidTransport
);

makeBaseTurbulenceModel
(
    volScalarField,
    geometricOneField,
    incompressibleTurbulenceModel,
    PhaseIncompressibleTurbulenceModel,
    sedFluidTransport
);

#define makeLaminarModel(Type)                                                 \
    makeTemplatedTurbulenceModel                                               \
    (sedFluidTransportPhaseIncompressibleTurbulenceModel, laminar, Type)

#define makeRASModel(Type)                                                     \
    makeTemplatedTurbulenceModel                                               \
    (sedFluidTransportPhaseIncompressibleTurbulenceModel, RAS, Type)

// The laminar framework's default (unused by the solver, which constructs no
// model for laminar flow)
#include "Stokes.H"
makeLaminarModel(Stokes);

#include "twophasekEpsilon.H"
makeRASModel(twophasekEpsilon);

#include "twophasekOmega.H"
makeRASModel(twophasekOmega);

#include "twophaseMixingLength.H"
makeRASModel(twophaseMixingLength);

// ************************************************************************* //
