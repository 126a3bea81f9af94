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

#include "twophasekOmega.H"
#include "fvOptions.H"
#include "bound.H"
#include "coefficientRange.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class BasicTurbulenceModel>
void Foam::RASModels::twophasekOmega<BasicTurbulenceModel>::checkCoeffs() const
{
    if (nutMax_.value() == 0)
    {
        FatalIOErrorInFunction(this->coeffDict_)
            << "Keyword nutMax 0 of " << this->coeffDict_.name()
            << ": twophasekOmega needs the cap of nu_t, nutMax > 0 [m2/s], in "
            << this->type() << "Coeffs (sedFoam's default, 0, leaves no eddy"
            << " viscosity at all; its tutorials give 5e-3)"
            << exit(FatalIOError);
    }

    using sediment::coefficientRange;
    for
    (
        const auto* c
      : {&alphaOmega_, &betaOmega_, &alphaKOmega_, &alphaOmegaOmega_, &Cmu_,
         &nutMax_}
    )
    {
        sediment::checkCoefficient
        (
            this->coeffDict_, *c, coefficientRange::positive
        );
    }
    for (const auto* c : {&C3om_, &C4om_, &Clim_, &sigmad_, &KE2_, &KE4_})
    {
        sediment::checkCoefficient
        (
            this->coeffDict_, *c, coefficientRange::nonNegative
        );
    }
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class BasicTurbulenceModel>
void Foam::RASModels::twophasekOmega<BasicTurbulenceModel>::correctNut()
{
    // Wilcox's (2006) stress limiter when Clim > 0
    volScalarField omegaLimited(omega_);
    if (Clim_.value() > 0)
    {
        omegaLimited = max
        (
            omega_,
            Clim_*sqrt(2*magSqr(symm(fvc::grad(this->U_)))/Cmu_)
        );
    }
    this->nut_ = min(k_/omegaLimited, nutMax_);
    this->nut_.correctBoundaryConditions();
    fv::options::New(this->mesh_).correct(this->nut_);

    BasicTurbulenceModel::correctNut();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class BasicTurbulenceModel>
Foam::RASModels::twophasekOmega<BasicTurbulenceModel>::twophasekOmega
(
    const alphaField& alpha,
    const rhoField& rho,
    const volVectorField& U,
    const surfaceScalarField& alphaRhoPhi,
    const surfaceScalarField& phi,
    const transportModel& transport,
    const word& propertiesName,
    const word& type
)
:
    eddyViscosity<RASModel<BasicTurbulenceModel>>
    (
        type,
        alpha,
        rho,
        U,
        alphaRhoPhi,
        phi,
        transport,
        propertiesName
    ),
    alphaOmega_
    (
        dimensioned<scalar>::lookupOrAddToDict
        (
            "alphaOmega", this->coeffDict_, 0.52
        )
    ),
    betaOmega_
    (
        dimensioned<scalar>::lookupOrAddToDict
        (
            "betaOmega", this->coeffDict_, 0.072
        )
    ),
    C3om_(dimensioned<scalar>::lookupOrAddToDict("C3om", this->coeffDict_, 0.35)),
    C4om_(dimensioned<scalar>::lookupOrAddToDict("C4om", this->coeffDict_, 1)),
    alphaKOmega_
    (
        dimensioned<scalar>::lookupOrAddToDict
        (
            "alphaKOmega", this->coeffDict_, 0.5
        )
    ),
    alphaOmegaOmega_
    (
        dimensioned<scalar>::lookupOrAddToDict
        (
            "alphaOmegaOmega", this->coeffDict_, 0.5
        )
    ),
    Clim_(dimensioned<scalar>::lookupOrAddToDict("Clim", this->coeffDict_, 0)),
    sigmad_
    (
        dimensioned<scalar>::lookupOrAddToDict("sigmad", this->coeffDict_, 0)
    ),
    Cmu_(dimensioned<scalar>::lookupOrAddToDict("Cmu", this->coeffDict_, 0.09)),
    KE2_(dimensioned<scalar>::lookupOrAddToDict("KE2", this->coeffDict_, 1)),
    KE4_(dimensioned<scalar>::lookupOrAddToDict("KE4", this->coeffDict_, 1)),
    nutMax_
    (
        dimensioned<scalar>::lookupOrAddToDict
        (
            "nutMax",
            this->coeffDict_,
            dimViscosity,
            0
        )
    ),
    popeCorrection_
    (
        Switch::lookupOrAddToDict("popeCorrection", this->coeffDict_, true)
    ),
    k_
    (
        IOobject
        (
            IOobject::groupName("k", alphaRhoPhi.group()),
            this->runTime_.timeName(),
            this->mesh_,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        this->mesh_
    ),
    omega_
    (
        IOobject
        (
            IOobject::groupName("omega", alphaRhoPhi.group()),
            this->runTime_.timeName(),
            this->mesh_,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        this->mesh_
    )
{
    checkCoeffs();

    bound(k_, this->kMin_);
    bound(omega_, this->omegaMin_);

    if (type == typeName)
    {
        this->printCoeffs(type);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class BasicTurbulenceModel>
bool Foam::RASModels::twophasekOmega<BasicTurbulenceModel>::read()
{
    if (eddyViscosity<RASModel<BasicTurbulenceModel>>::read())
    {
        for
        (
            auto* c
          : {&alphaOmega_, &betaOmega_, &C3om_, &C4om_, &alphaKOmega_,
             &alphaOmegaOmega_, &Clim_, &sigmad_, &Cmu_, &KE2_, &KE4_,
             &nutMax_}
        )
        {
            c->readIfPresent(this->coeffDict());
        }
        popeCorrection_.readIfPresent("popeCorrection", this->coeffDict());
        checkCoeffs();

        return true;
    }

    return false;
}


template<class BasicTurbulenceModel>
void Foam::RASModels::twophasekOmega<BasicTurbulenceModel>::correct()
{
    if (!this->turbulence_)
    {
        return;
    }

    const transportModel& mixture = this->transport_;
    const volVectorField& U = this->U_;
    const surfaceScalarField& phi = this->phi_;
    const volScalarField& nut = this->nut_;
    fv::options& fvOptions(fv::options::New(this->mesh_));

    eddyViscosity<RASModel<BasicTurbulenceModel>>::correct();

    const volScalarField divU(fvc::div(fvc::absolute(phi, U)));

    tmp<volTensorField> tgradU = fvc::grad(U);
    volScalarField::Internal G
    (
        this->GName(),
        nut.v()*(dev(twoSymm(tgradU().v())) && tgradU().v())
    );

    // Destruction of omega, with Pope's correction f_beta
    volScalarField::Internal betaEff(betaOmega_*omega_.v());
    if (popeCorrection_)
    {
        const volSymmTensorField::Internal S(symm(tgradU().v()));
        const volTensorField::Internal Omega(skew(tgradU().v()));
        const volScalarField::Internal chi
        (
            mag((Omega & Omega) && S)/pow3(Cmu_*omega_.v())
        );
        betaEff *= (1 + 85*chi)/(1 + 100*chi);
    }
    tgradU.clear();

    // Drag damping rate (1 - t_mf) ESD3, epsilon/k = Cmu omega, and sedFoam's
    // extra damping KE3 ESD3
    const volScalarField::Internal dragDamping
    (
        mixture.unfollowedDragDampingRate(Cmu_*omega_.v())
    );
    const volScalarField::Internal extraDamping
    (
        mixture.extraDragDampingRate()().v()
    );
    const volScalarField::Internal stratification
    (
        KE4_*mixture.stratification()().v()*nut.v()/k_.v()
    );
    const volScalarField::Internal unstableStratification
    (
        C4om_*KE4_*mixture.unstableStratification()().v()*nut.v()/k_.v()
    );

    // Wilcox's (2006) cross-diffusion, outside the bed (alpha < 0.15)
    volScalarField::Internal crossDiffusion
    (
        IOobject
        (
            IOobject::groupName("crossDiffusion", this->alphaRhoPhi_.group()),
            this->runTime_.timeName(),
            this->mesh_
        ),
        this->mesh_,
        dimensionedScalar(omega_.dimensions()/dimTime, Zero)
    );
    if (sigmad_.value() > 0)
    {
        const volScalarField::Internal gradKGradOmega
        (
            (fvc::grad(k_)().v() & fvc::grad(omega_)().v())
        );
        crossDiffusion =
            sigmad_*pos(0.15 - mixture.alpha().v())
           *max(gradKGradOmega, dimensionedScalar(gradKGradOmega.dimensions(), Zero))
           /omega_.v();
    }

    // Wall functions set omega and G in the wall cells
    omega_.boundaryFieldRef().updateCoeffs();

    tmp<fvScalarMatrix> omegaEqn
    (
        fvm::ddt(omega_)
      + fvm::div(phi, omega_)
      - fvm::Sp(divU, omega_)
      - fvm::laplacian(DomegaEff(), omega_)
     ==
        alphaOmega_*G*omega_()/k_()
      - fvm::Sp(betaEff, omega_)
      + crossDiffusion
      + fvm::SuSp(C3om_*KE2_*dragDamping - extraDamping, omega_)
      + fvm::SuSp(unstableStratification, omega_)
      + fvOptions(omega_)
    );

    omegaEqn.ref().relax();
    fvOptions.constrain(omegaEqn.ref());
    omegaEqn.ref().boundaryManipulate(omega_.boundaryFieldRef());
    solve(omegaEqn);
    fvOptions.correct(omega_);
    bound(omega_, this->omegaMin_);

    tmp<fvScalarMatrix> kEqn
    (
        fvm::ddt(k_)
      + fvm::div(phi, k_)
      - fvm::Sp(divU, k_)
      - fvm::laplacian(DkEff(), k_)
     ==
        G
      - fvm::Sp(Cmu_*omega_(), k_)
      + fvm::Sp(KE2_*dragDamping + extraDamping, k_)
      + fvm::SuSp(stratification, k_)
      + fvOptions(k_)
    );

    kEqn.ref().relax();
    fvOptions.constrain(kEqn.ref());
    solve(kEqn);
    fvOptions.correct(k_);
    bound(k_, this->kMin_);

    correctNut();
}


// ************************************************************************* //
