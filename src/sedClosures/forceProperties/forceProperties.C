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

#include "forceProperties.H"
#include "sedimentChecks.H"
#include "IOdictionary.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

const dimensionSet dimForcePerVolume(dimPressure/dimLength);

// A vector key of a model this solver does not have: (0 0 0) or an error
void requireZeroVector
(
    const dictionary& dict,
    const word& key,
    const string& model
)
{
    const vector value =
        sediment::readVector(dict, key, dimForcePerVolume, Zero);
    if (mag(value) > 0)
    {
        OStringStream os;
        os  << value;
        sediment::badValue
        (
            dict,
            key,
            os.str(),
            "(0 0 0): " + model + " is not implemented in overSedDyMFoam"
        );
    }
}


// A scalar key of a model this solver does not have: 0 or an error
void requireZero
(
    const dictionary& dict,
    const word& key,
    const string& model
)
{
    const scalar value = sediment::readValue(dict, key, dimless, 0);
    if (value != 0)
    {
        sediment::badValue
        (
            dict,
            key,
            value,
            "0: " + model + " is not implemented in overSedDyMFoam"
        );
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::forceProperties::forceProperties
(
    const objectRegistry& db,
    const phase& sediment,
    const phase& fluid,
    const scalar alphaSmall
)
:
    clipUa_(false),
    alphaSmall_(alphaSmall),
    sedimentAcceleration_("sedimentAcceleration", dimAcceleration, Zero),
    fluidAcceleration_("fluidAcceleration", dimAcceleration, Zero)
{
    IOobject io
    (
        "forceProperties",
        db.time().constant(),
        db,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return;
    }
    const IOdictionary dict(io);

    const dimensionedVector gradPMEAN
    (
        "gradPMEAN",
        dimForcePerVolume,
        readVector(dict, "gradPMEAN", dimForcePerVolume, Zero)
    );

    const scalar tilt = readValue(dict, "tilt", dimless, 0);
    if (tilt < 0 || tilt > 1)
    {
        badValue(dict, "tilt", tilt, "0 <= tilt <= 1");
    }

    const scalar clip = readValue(dict, "ClipUa", dimless, 0);
    if (clip != 0 && clip != 1)
    {
        badValue(dict, "ClipUa", clip, "0 or 1");
    }
    clipUa_ = (clip == 1);

    for (const word key : {"gradPAMP1", "gradPAMP2", "gradPAMP3", "gradPAMP4",
                           "gradPAMP5"})
    {
        requireZeroVector(dict, key, "an oscillating pressure gradient");
    }
    requireZeroVector
    (
        dict,
        "gradConvAcc",
        "the convective acceleration of a non-uniform 1-D flow"
    );
    requireZero(dict, "Cvm", "the added mass between the phases");
    requireZero(dict, "Cl", "the lift force");
    requireZero
    (
        dict,
        "Ct",
        "the turbulent suspension (no turbulence model yet)"
    );
    requireZero(dict, "InitFreeze", "the frozen bed of the start");
    if (readSwitch(dict, "spongeLayer", false))
    {
        badValue
        (
            dict,
            "spongeLayer",
            "on",
            "off: the sponge layer is not implemented in overSedDyMFoam"
        );
    }
    for (const word key : {"debugInfo", "writeTau", "writeMomentumBudget"})
    {
        readSwitch(dict, key, false);
    }

    checkKeywords
    (
        dict,
        {"gradPMEAN", "tilt", "ClipUa"},
        {
            "gradPAMP1", "gradPAMP2", "gradPAMP3", "gradPAMP4", "gradPAMP5",
            "gradConvAcc", "gradPOSC", "oscpT", "initTheta1", "initTheta2",
            "initTheta3", "initTheta4", "initTheta5", "Cvm", "Cl", "Ct",
            "InitFreeze", "fixbeddepth", "spongeLayer", "xSmin", "xSmax",
            "debugInfo", "writeTau", "writeMomentumBudget"
        }
    );

    const dimensionedScalar& rhoa = sediment.rho();
    const dimensionedScalar& rhob = fluid.rho();
    fluidAcceleration_ = gradPMEAN/rhob;
    sedimentAcceleration_ = gradPMEAN/(tilt*rhob + (1 - tilt)*rhoa);

    if (driven())
    {
        Info<< "Driving force gradPMEAN " << gradPMEAN.value()
            << " Pa/m (" << io.objectPath() << "): acceleration of the fluid "
            << fluidAcceleration_.value() << ", of the sediment "
            << sedimentAcceleration_.value() << " m/s2 (tilt " << tilt
            << ")" << endl;
    }
    if (clipUa_)
    {
        Info<< "ClipUa 1 (" << io.objectPath() << "): U.a = U.b where alpha < "
            << alphaSmall_ << " (alphaSmall)" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sediment::forceProperties::clipDiluteSediment
(
    const volScalarField& alpha,
    const surfaceScalarField& alphaf,
    volVectorField& Ua,
    const volVectorField& Ub,
    surfaceScalarField& phia,
    const surfaceScalarField& phib
) const
{
    if (!clipUa_)
    {
        return;
    }

    vectorField& UaCells = Ua.primitiveFieldRef();
    forAll(alpha, celli)
    {
        if (alpha[celli] < alphaSmall_)
        {
            UaCells[celli] = Ub[celli];
        }
    }

    scalarField& phiaFaces = phia.primitiveFieldRef();
    forAll(alphaf, facei)
    {
        if (alphaf[facei] < alphaSmall_)
        {
            phiaFaces[facei] = phib[facei];
        }
    }

    // Processor faces: both sides hold the same face values
    surfaceScalarField::Boundary& phiaPatches = phia.boundaryFieldRef();
    forAll(phiaPatches, patchi)
    {
        if (phiaPatches[patchi].coupled())
        {
            const scalarField& alphafp = alphaf.boundaryField()[patchi];
            const scalarField& phibp = phib.boundaryField()[patchi];
            forAll(alphafp, facei)
            {
                if (alphafp[facei] < alphaSmall_)
                {
                    phiaPatches[patchi][facei] = phibp[facei];
                }
            }
        }
    }
}


// ************************************************************************* //
