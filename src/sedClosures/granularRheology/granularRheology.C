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

#include "granularRheology.H"
#include "sedimentChecks.H"
#include "noneFriction.H"
#include "nonePPressure.H"
#include "noneFluidViscosity.H"
#include "acceptedKeywords.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::granularRheology::granularRheology
(
    const dictionary& dict,
    const phase& phasea,
    const phase& phaseb
)
:
    on_(readSwitch(dict, "granularRheology")),
    dilatancy_(on_ && dict.lookupOrDefault<bool>("granularDilatancy", false)),
    relaxPa_(dilatancy_ ? readPositive(dict, "relaxPa", dimless, 1) : 1)
{
    Info<< "Granular rheology (" << dict.name() << ")" << nl
        << "    granularRheology: " << (on_ ? "on" : "off") << endl;

    if (on_)
    {
        friction_ = frictionModel::New(dict, phasea, phaseb);
        pPressure_ = pPressureModel::New(dict, phasea, phaseb);
        fluidViscosity_ = fluidViscosityModel::New(dict, phasea, phaseb);

        Info<< "    granularDilatancy: " << (dilatancy_ ? "on" : "off");
        if (dilatancy_)
        {
            Info<< ", relaxPa (K2): " << relaxPa_;
        }
        Info<< endl;
    }
    else
    {
        friction_.reset(new frictionModels::none(dict, phasea, phaseb));
        pPressure_.reset(new pPressureModels::none(dict, phasea, phaseb));
        fluidViscosity_.reset
        (
            new fluidViscosityModels::none(dict, phasea, phaseb)
        );
    }

    wordList used({"granularRheology"});
    if (on_)
    {
        used.append
        (
            wordList
            ({
                "FrictionModel", "PPressureModel", "FluidViscosityModel",
                "granularDilatancy"
            })
        );
        if (dilatancy_)
        {
            used.append("relaxPa");
        }
        used.append(friction_->keywords());
        used.append(pPressure_->keywords());
        used.append(fluidViscosity_->keywords());
    }
    checkKeywords(dict, used, acceptedKeywords::granularRheologyProperties);
}


// ************************************************************************* //
