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

#include "sedFluidTransport.H"
#include "sedimentChecks.H"
#include "IOdictionary.H"
#include "fvcGrad.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sedFluidTransport, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// sedFoam's keys of variants this solver does not have: accepted at the
// value that switches them off, an error otherwise
void requireDefault
(
    const dictionary& dict,
    const word& key,
    const scalar offValue,
    const char* variant
)
{
    const scalar value =
        sediment::readNonNegative(dict, key, dimless, offValue);
    if (mag(value - offValue) > SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword " << key << " " << value << " of " << dict.name()
            << ": " << variant << " is not implemented in overSedDyMFoam"
            << " (valid: " << key << " " << offValue << ", or remove it)"
            << exit(FatalIOError);
    }
}

// A switch of such a variant: accepted when off
void requireOff(const dictionary& dict, const word& key, const char* variant)
{
    if (sediment::readSwitch(dict, key, false))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword " << key << " of " << dict.name() << ": " << variant
            << " is not implemented in overSedDyMFoam (valid: " << key
            << " false, or remove it)"
            << exit(FatalIOError);
    }
}

}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sedFluidTransport::sedFluidTransport
(
    const volScalarField& alpha,
    const volVectorField& Ua,
    const volVectorField& Ub,
    const volScalarField& K,
    const dimensionedScalar& rhoa,
    const dimensionedScalar& rhob,
    const dimensionedScalar& nub,
    const uniformDimensionedVectorField& g
)
:
    transportModel(),
    alpha_(alpha),
    Ua_(Ua),
    Ub_(Ub),
    K_(K),
    rhoa_(rhoa),
    rhob_(rhob),
    nub_(nub),
    g_(g),
    SUS_(0),
    KE1_(0),
    KE3_(0),
    B_(0.25),
    Tpsmall_("Tpsmall", dimDensity/dimTime, 1e-6)
{
    IOobject dictIO
    (
        "twophaseRASProperties",
        alpha.time().constant(),
        alpha.db(),
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!dictIO.typeHeaderOk<IOdictionary>(true))
    {
        return;
    }

    const IOdictionary dict(dictIO);

    SUS_ = sediment::readNonNegative(dict, "SUS", dimless, SUS_);
    KE1_ = sediment::readNonNegative(dict, "KE1", dimless, KE1_);
    KE3_ = sediment::readNonNegative(dict, "KE3", dimless, KE3_);
    B_ = sediment::readNonNegative(dict, "B", dimless, B_);
    Tpsmall_.value() = sediment::readPositive
    (
        dict, "Tpsmall", Tpsmall_.dimensions(), Tpsmall_.value()
    );

    requireDefault(dict, "SUS_I", 1, "the anisotropic suspension (SUS_I)");
    requireDefault(dict, "SUS_A", 0, "the anisotropic suspension (SUS_A)");
    requireOff(dict, "SUSaniso", "the anisotropic suspension");
    requireOff(dict, "SUSlocal", "the local Schmidt number");

    sediment::checkKnownKeys
    (
        dict,
        {"SUS", "KE1", "KE3", "B", "Tpsmall",
         "SUS_I", "SUS_A", "SUSaniso", "SUSlocal"}
    );

    Info<< "Two-phase turbulence coefficients (" << dict.name() << "): SUS "
        << SUS_ << ", KE1 " << KE1_ << ", KE3 " << KE3_ << ", B " << B_
        << ", Tpsmall " << Tpsmall_.value() << nl << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::sedFluidTransport::buoyancyFrequencySqr() const
{
    const volScalarField beta(1 - alpha_);
    return
        -(SUS_/max(beta, SMALL))*(rhoa_/rhob_ - 1)
       *(g_ & fvc::grad(alpha_));
}


Foam::tmp<Foam::volScalarField>
Foam::sedFluidTransport::relativeVelocityTerm() const
{
    const volVectorField Ur(Ub_ - Ua_);
    const dimensionedScalar magSqrG(magSqr(g_));
    volVectorField Urh(Ur);
    if (magSqrG.value() > 0)
    {
        Urh -= ((Ur & g_)/magSqrG)*g_;
    }
    return (K_/rhob_)*(fvc::grad(alpha_) & Urh);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::sedFluidTransport::nu() const
{
    return tmp<volScalarField>::New
    (
        IOobject
        (
            "nu.b",
            alpha_.time().timeName(),
            alpha_.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        alpha_.mesh(),
        nub_
    );
}


Foam::tmp<Foam::scalarField>
Foam::sedFluidTransport::nu(const label patchi) const
{
    return tmp<scalarField>::New
    (
        alpha_.mesh().boundary()[patchi].size(),
        nub_.value()
    );
}


Foam::tmp<Foam::volScalarField>
Foam::sedFluidTransport::dragDampingRate() const
{
    return -2*K_*alpha_/rhob_;
}


Foam::tmp<Foam::volScalarField>
Foam::sedFluidTransport::extraDragDampingRate() const
{
    return KE3_*dragDampingRate();
}


Foam::tmp<Foam::volScalarField>
Foam::sedFluidTransport::particleResponseTime() const
{
    return rhoa_/max((1 - alpha_)*K_, Tpsmall_);
}


Foam::tmp<Foam::volScalarField::Internal>
Foam::sedFluidTransport::unfollowedDragDampingRate
(
    const volScalarField::Internal& epsilonByK
) const
{
    const volScalarField::Internal tmf
    (
        exp(-6*B_*particleResponseTime()().v()*epsilonByK)
    );
    return (1 - tmf)*dragDampingRate()().v();
}


Foam::tmp<Foam::volScalarField>
Foam::sedFluidTransport::stratification() const
{
    tmp<volScalarField> tN2(buoyancyFrequencySqr());
    if (KE1_ > 0)
    {
        tN2.ref() += KE1_*relativeVelocityTerm();
    }
    return tN2;
}


Foam::tmp<Foam::volScalarField>
Foam::sedFluidTransport::unstableStratification() const
{
    tmp<volScalarField> tN2
    (
        max(buoyancyFrequencySqr(), dimensionedScalar("zero", dimless/sqr(dimTime), 0))
    );
    if (KE1_ > 0)
    {
        tN2.ref() += KE1_*relativeVelocityTerm();
    }
    return tN2;
}


// ************************************************************************* //
