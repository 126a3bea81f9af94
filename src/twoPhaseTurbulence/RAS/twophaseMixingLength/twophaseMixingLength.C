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

#include "twophaseMixingLength.H"
#include "coefficientRange.H"
#include "zeroGradientFvPatchFields.H"
#include "SortableList.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class BasicTurbulenceModel>
void Foam::RASModels::twophaseMixingLength<BasicTurbulenceModel>::checkCoeffs()
const
{
    for (const auto* c : {&kappaLM_, &alphaMaxLM_, &expoLM_, &Cmu_})
    {
        sediment::checkCoefficient
        (
            this->coeffDict_, *c, sediment::coefficientRange::positive
        );
    }
}


template<class BasicTurbulenceModel>
void Foam::RASModels::twophaseMixingLength<BasicTurbulenceModel>::setColumn()
{
    const fvMesh& mesh = this->mesh_;
    const vector g(this->transport_.g().value());
    if (mag(g) < VSMALL)
    {
        FatalErrorInFunction
            << type() << " measures the mixing length along gravity, which is"
            << " zero in constant/g"
            << exit(FatalError);
    }
    if (Pstream::parRun())
    {
        FatalErrorInFunction
            << type() << " integrates the mixing length along a 1-D column"
            << " and runs in serial only"
            << exit(FatalError);
    }

    // Height z along -g of the cell centres and of the faces of each cell
    const vector up(-g/mag(g));
    const scalarField zCell(mesh.C().primitiveField() & up);
    const scalarField zFace(mesh.faceCentres() & up);

    cellHeight_.setSize(mesh.nCells());
    forAll(cellHeight_, celli)
    {
        scalar zMin = GREAT;
        scalar zMax = -GREAT;
        for (const label facei : mesh.cells()[celli])
        {
            zMin = min(zMin, zFace[facei]);
            zMax = max(zMax, zFace[facei]);
        }
        cellHeight_[celli] = zMax - zMin;
    }

    SortableList<scalar> sortedZ(zCell);
    columnOrder_ = sortedZ.indices();

    // One cell per height: the centres of neighbours in the column are
    // apart by about a cell height
    for (label n = 1; n < columnOrder_.size(); ++n)
    {
        const label below = columnOrder_[n - 1];
        const label above = columnOrder_[n];
        if
        (
            sortedZ[n] - sortedZ[n - 1]
          < 0.25*min(cellHeight_[below], cellHeight_[above])
        )
        {
            FatalErrorInFunction
                << type() << " is for a 1-D column of cells along gravity"
                << " (sedFoam's): cells " << below << " and " << above
                << " lie at the same height " << sortedZ[n]
                << " m of the " << mesh.nCells() << " cells of the mesh"
                << exit(FatalError);
        }
    }
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class BasicTurbulenceModel>
void Foam::RASModels::twophaseMixingLength<BasicTurbulenceModel>::correctNut()
{
    const volScalarField& alpha = this->transport_.alpha();
    const volScalarField magS
    (
        sqrt(2.0)*mag(symm(fvc::grad(this->U_)))
    );
    volScalarField& nut = this->nut_;

    const scalar kappa = kappaLM_.value();
    const scalar alphaMax = alphaMaxLM_.value();
    const scalar expo = expoLM_.value();
    const scalar Cmu = Cmu_.value();

    // Integral of the growth of l_m from the bottom to the cell's lower face
    scalar belowCell = 0;
    for (const label celli : columnOrder_)
    {
        const scalar growth =
            max(1 - pow(min(alpha[celli]/alphaMax, scalar(1)), expo), 0.0);
        const scalar lm =
            kappa*(belowCell + 0.5*growth*cellHeight_[celli]);
        belowCell += growth*cellHeight_[celli];

        nut[celli] = sqr(lm)*magS[celli];
        k_[celli] = nut[celli]*magS[celli]/sqrt(Cmu);
        epsilon_[celli] = pow(Cmu, 0.75)*pow(k_[celli], 1.5)/max(lm, VSMALL);
    }

    nut.correctBoundaryConditions();
    k_.correctBoundaryConditions();
    epsilon_.correctBoundaryConditions();

    BasicTurbulenceModel::correctNut();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class BasicTurbulenceModel>
Foam::RASModels::twophaseMixingLength<BasicTurbulenceModel>::twophaseMixingLength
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
    kappaLM_
    (
        dimensioned<scalar>::lookupOrAddToDict("kappaLM", this->coeffDict_, 0.225)
    ),
    alphaMaxLM_
    (
        dimensioned<scalar>::lookupOrAddToDict
        (
            "alphaMaxLM", this->coeffDict_, 0.55
        )
    ),
    expoLM_
    (
        dimensioned<scalar>::lookupOrAddToDict("expoLM", this->coeffDict_, 1)
    ),
    Cmu_(dimensioned<scalar>::lookupOrAddToDict("Cmu", this->coeffDict_, 0.09)),
    k_
    (
        IOobject
        (
            IOobject::groupName("k", alphaRhoPhi.group()),
            this->runTime_.timeName(),
            this->mesh_,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        this->mesh_,
        dimensionedScalar(sqr(dimVelocity), Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    epsilon_
    (
        IOobject
        (
            IOobject::groupName("epsilon", alphaRhoPhi.group()),
            this->runTime_.timeName(),
            this->mesh_,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        this->mesh_,
        dimensionedScalar(sqr(dimVelocity)/dimTime, Zero),
        zeroGradientFvPatchScalarField::typeName
    )
{
    checkCoeffs();
    setColumn();

    if (type == typeName)
    {
        this->printCoeffs(type);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class BasicTurbulenceModel>
bool Foam::RASModels::twophaseMixingLength<BasicTurbulenceModel>::read()
{
    if (eddyViscosity<RASModel<BasicTurbulenceModel>>::read())
    {
        for (auto* c : {&kappaLM_, &alphaMaxLM_, &expoLM_, &Cmu_})
        {
            c->readIfPresent(this->coeffDict());
        }
        checkCoeffs();

        return true;
    }

    return false;
}


template<class BasicTurbulenceModel>
void Foam::RASModels::twophaseMixingLength<BasicTurbulenceModel>::correct()
{
    if (!this->turbulence_)
    {
        return;
    }

    eddyViscosity<RASModel<BasicTurbulenceModel>>::correct();

    correctNut();
}


// ************************************************************************* //
