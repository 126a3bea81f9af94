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

#include "twophasekEpsilon.H"
#include "fvOptions.H"
#include "bound.H"
#include "coefficientRange.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class BasicTurbulenceModel>
void Foam::RASModels::twophasekEpsilon<BasicTurbulenceModel>::checkCoeffs()
const
{
    using sediment::coefficientRange;
    for (const auto* c : {&Cmu_, &C1_, &C2_, &alphak_, &alphaEps_, &nutMax_})
    {
        sediment::checkCoefficient
        (
            this->coeffDict_, *c, coefficientRange::positive
        );
    }
    for (const auto* c : {&C3ep_, &C4ep_, &KE2_, &KE4_})
    {
        sediment::checkCoefficient
        (
            this->coeffDict_, *c, coefficientRange::nonNegative
        );
    }
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class BasicTurbulenceModel>
void Foam::RASModels::twophasekEpsilon<BasicTurbulenceModel>::correctNut()
{
    this->nut_ = min(Cmu_*sqr(k_)/epsilon_, nutMax_);
    this->nut_.correctBoundaryConditions();
    fv::options::New(this->mesh_).correct(this->nut_);

    BasicTurbulenceModel::correctNut();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class BasicTurbulenceModel>
Foam::RASModels::twophasekEpsilon<BasicTurbulenceModel>::twophasekEpsilon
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
    Cmu_(dimensioned<scalar>::lookupOrAddToDict("Cmu", this->coeffDict_, 0.09)),
    C1_(dimensioned<scalar>::lookupOrAddToDict("C1", this->coeffDict_, 1.44)),
    C2_(dimensioned<scalar>::lookupOrAddToDict("C2", this->coeffDict_, 1.92)),
    C3ep_(dimensioned<scalar>::lookupOrAddToDict("C3ep", this->coeffDict_, 1.2)),
    C4ep_(dimensioned<scalar>::lookupOrAddToDict("C4ep", this->coeffDict_, 1)),
    alphak_
    (
        dimensioned<scalar>::lookupOrAddToDict("alphak", this->coeffDict_, 1)
    ),
    alphaEps_
    (
        dimensioned<scalar>::lookupOrAddToDict("alphaEps", this->coeffDict_, 1.3)
    ),
    KE2_(dimensioned<scalar>::lookupOrAddToDict("KE2", this->coeffDict_, 1)),
    KE4_(dimensioned<scalar>::lookupOrAddToDict("KE4", this->coeffDict_, 1)),
    nutMax_
    (
        dimensioned<scalar>::lookupOrAddToDict
        (
            "nutMax",
            this->coeffDict_,
            dimViscosity,
            0.1
        )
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
    epsilon_
    (
        IOobject
        (
            IOobject::groupName("epsilon", alphaRhoPhi.group()),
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
    bound(epsilon_, this->epsilonMin_);

    if (type == typeName)
    {
        this->printCoeffs(type);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class BasicTurbulenceModel>
bool Foam::RASModels::twophasekEpsilon<BasicTurbulenceModel>::read()
{
    if (eddyViscosity<RASModel<BasicTurbulenceModel>>::read())
    {
        Cmu_.readIfPresent(this->coeffDict());
        C1_.readIfPresent(this->coeffDict());
        C2_.readIfPresent(this->coeffDict());
        C3ep_.readIfPresent(this->coeffDict());
        C4ep_.readIfPresent(this->coeffDict());
        alphak_.readIfPresent(this->coeffDict());
        alphaEps_.readIfPresent(this->coeffDict());
        KE2_.readIfPresent(this->coeffDict());
        KE4_.readIfPresent(this->coeffDict());
        nutMax_.readIfPresent(this->coeffDict());
        checkCoeffs();

        return true;
    }

    return false;
}


template<class BasicTurbulenceModel>
void Foam::RASModels::twophasekEpsilon<BasicTurbulenceModel>::correct()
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

    // u.grad(k) = div(phi k) - k div(u), with the absolute flux on a moving
    // mesh (phi is relative to the mesh motion)
    const volScalarField divU(fvc::div(fvc::absolute(phi, U)));

    tmp<volTensorField> tgradU = fvc::grad(U);
    volScalarField::Internal G
    (
        this->GName(),
        nut.v()*(dev(twoSymm(tgradU().v())) && tgradU().v())
    );
    tgradU.clear();

    // Drag damping rate KE2 (1 - t_mf) ESD3 + KE3 ESD3
    const volScalarField::Internal dragDamping
    (
        KE2_*mixture.unfollowedDragDampingRate(epsilon_.v()/k_.v())
      + mixture.extraDragDampingRate()().v()
    );

    // Density stratification per unit k: KE4 ESD4 nu_t/k (k) and its
    // unstable part C4ep KE4 ESD5 nu_t/k (epsilon)
    const volScalarField::Internal stratification
    (
        KE4_*mixture.stratification()().v()*nut.v()/k_.v()
    );
    const volScalarField::Internal unstableStratification
    (
        C4ep_*KE4_*mixture.unstableStratification()().v()*nut.v()/k_.v()
    );

    // Wall functions set epsilon and G in the wall cells
    epsilon_.boundaryFieldRef().updateCoeffs();

    tmp<fvScalarMatrix> epsEqn
    (
        fvm::ddt(epsilon_)
      + fvm::div(phi, epsilon_)
      - fvm::Sp(divU, epsilon_)
      - fvm::laplacian(DepsilonEff(), epsilon_)
     ==
        C1_*G*epsilon_()/k_()
      - fvm::Sp(C2_*epsilon_()/k_(), epsilon_)
      + fvm::Sp(C3ep_*dragDamping, epsilon_)
      + fvm::SuSp(unstableStratification, epsilon_)
      + fvOptions(epsilon_)
    );

    epsEqn.ref().relax();
    fvOptions.constrain(epsEqn.ref());
    epsEqn.ref().boundaryManipulate(epsilon_.boundaryFieldRef());
    solve(epsEqn);
    fvOptions.correct(epsilon_);
    bound(epsilon_, this->epsilonMin_);

    tmp<fvScalarMatrix> kEqn
    (
        fvm::ddt(k_)
      + fvm::div(phi, k_)
      - fvm::Sp(divU, k_)
      - fvm::laplacian(DkEff(), k_)
     ==
        G
      - fvm::Sp(epsilon_()/k_(), k_)
      + fvm::Sp(dragDamping, k_)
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
