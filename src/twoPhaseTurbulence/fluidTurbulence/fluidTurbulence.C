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

#include "fluidTurbulence.H"
#include "IOdictionary.H"
#include "fvcSnGrad.H"
#include "surfaceInterpolate.H"
#include "fvcSurfaceIntegrate.H"

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::word Foam::sediment::fluidTurbulence::requestedModel
(
    const fvMesh& mesh
)
{
    const auto readSimulationType =
        [&mesh](const word& name, autoPtr<IOdictionary>& dict)
        {
            IOobject io
            (
                name,
                mesh.time().constant(),
                mesh,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            );
            if (!io.typeHeaderOk<IOdictionary>(true))
            {
                return word::null;
            }
            dict.reset(new IOdictionary(io));
            return dict->get<word>("simulationType");
        };

    autoPtr<IOdictionary> fluidDict;
    const word fluidType
    (
        readSimulationType("turbulenceProperties.b", fluidDict)
    );

    if (fluidType.empty())
    {
        // sedFoam reads the fluid's model from turbulenceProperties.b; a
        // model asked for in turbulenceProperties alone would be ignored
        autoPtr<IOdictionary> plainDict;
        const word plainType
        (
            readSimulationType("turbulenceProperties", plainDict)
        );
        if (!plainType.empty() && plainType != "laminar")
        {
            FatalIOErrorInFunction(plainDict())
                << "simulationType " << plainType << " of "
                << plainDict->name() << ": overSedDyMFoam reads the fluid"
                << " phase's turbulence model from"
                << " constant/turbulenceProperties.b (sedFoam's name);"
                << " copy the file there, or set simulationType laminar"
                << exit(FatalIOError);
        }
        return word::null;
    }

    if (fluidType == "laminar")
    {
        return word::null;
    }
    if (fluidType != "RAS")
    {
        FatalIOErrorInFunction(fluidDict())
            << "simulationType " << fluidType << " of " << fluidDict->name()
            << ": not implemented in overSedDyMFoam (valid: laminar, RAS;"
            << " sedFoam's LES models and kinetic theory are not available)"
            << exit(FatalIOError);
    }
    return fluidDict->subDict("RAS").get<word>("RASModel");
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sediment::fluidTurbulence::fluidTurbulence
(
    const volScalarField& alpha,
    const volScalarField& beta,
    const volVectorField& Ua,
    const volVectorField& Ub,
    const surfaceScalarField& phib,
    const volScalarField& K,
    const dimensionedScalar& rhoa,
    const dimensionedScalar& rhob,
    const dimensionedScalar& nub,
    const uniformDimensionedVectorField& g
)
:
    alpha_(alpha),
    K_(K),
    rhoa_(rhoa),
    rhob_(rhob)
{
    if (requestedModel(alpha.mesh()).empty())
    {
        return;
    }

    Info<< "Creating the turbulence model of the fluid phase" << nl << endl;

    transport_.reset
    (
        new sedFluidTransport(alpha, Ua, Ub, K, rhoa, rhob, nub, g)
    );
    model_ = modelType::New(beta, Ub, phib, phib, transport_());
    model_->validate();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::sediment::fluidTurbulence::nut() const
{
    return model_->nut();
}


Foam::wordList Foam::sediment::fluidTurbulence::solvedFields() const
{
    if (!active() || model_->type() == "twophaseMixingLength")
    {
        return wordList();
    }
    const word group(model_->U().group());
    const word second
    (
        model_->type() == "twophasekOmega" ? "omega" : "epsilon"
    );
    wordList fields(2);
    fields[0] = IOobject::groupName("k", group);
    fields[1] = IOobject::groupName(second, group);
    return fields;
}


void Foam::sediment::fluidTurbulence::correct()
{
    model_->correct();
}


Foam::tmp<Foam::surfaceScalarField>
Foam::sediment::fluidTurbulence::sedimentSuspensionFlux
(
    const scalar alphaSmall
) const
{
    const volScalarField diffusivity
    (
        "suspensionDiffusivity.a",
        K_*model_->nut()*(1 - alpha_)
    );
    return
       -transport_->SUS()
       *fvc::interpolate(diffusivity)
       /(rhoa_*max(fvc::interpolate(alpha_), alphaSmall))
       *fvc::snGrad(alpha_)*alpha_.mesh().magSf();
}


Foam::tmp<Foam::surfaceScalarField>
Foam::sediment::fluidTurbulence::fluidSuspensionFlux() const
{
    const volScalarField diffusivity("suspensionDiffusivity.b", K_*model_->nut());
    return
        transport_->SUS()*fvc::interpolate(diffusivity)/rhob_
       *fvc::snGrad(alpha_)*alpha_.mesh().magSf();
}


Foam::scalar Foam::sediment::fluidTurbulence::suspensionNumber
(
    const scalar deltaT
) const
{
    const fvMesh& mesh = alpha_.mesh();
    surfaceScalarField conductance
    (
        transport_->SUS()*fvc::interpolate(model_->nut())
       *mesh.magSf()*mesh.deltaCoeffs()
    );

    // No suspension flux through walls, inlets and outlets (alpha has no
    // normal gradient there in a suspension); coupled patches count
    forAll(conductance.boundaryField(), patchi)
    {
        if (!conductance.boundaryField()[patchi].coupled())
        {
            conductance.boundaryFieldRef()[patchi] = Zero;
        }
    }
    return
        gMax(fvc::surfaceSum(conductance)().primitiveField()/mesh.V().field())
       *deltaT;
}


// ************************************************************************* //
