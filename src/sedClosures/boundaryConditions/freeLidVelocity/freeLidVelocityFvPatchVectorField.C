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

#include "freeLidVelocityFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::freeLidVelocityFvPatchVectorField::freeLidVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(p, iF),
    nuName_("nuFra")
{}


Foam::freeLidVelocityFvPatchVectorField::freeLidVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    fixedValueFvPatchVectorField(p, iF, dict),
    nuName_(dict.lookupOrDefault<word>("nu", "nuFra"))
{}


Foam::freeLidVelocityFvPatchVectorField::freeLidVelocityFvPatchVectorField
(
    const freeLidVelocityFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fixedValueFvPatchVectorField(ptf, p, iF, mapper),
    nuName_(ptf.nuName_)
{}


Foam::freeLidVelocityFvPatchVectorField::freeLidVelocityFvPatchVectorField
(
    const freeLidVelocityFvPatchVectorField& ptf
)
:
    fixedValueFvPatchVectorField(ptf),
    nuName_(ptf.nuName_)
{}


Foam::freeLidVelocityFvPatchVectorField::freeLidVelocityFvPatchVectorField
(
    const freeLidVelocityFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(ptf, iF),
    nuName_(ptf.nuName_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::freeLidVelocityFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    if (db().foundObject<volScalarField>(nuName_))
    {
        const fvPatch& p = patch();
        const volScalarField& nu = db().lookupObject<volScalarField>(nuName_);

        // Zero net tangential wall force: weights of the wall tractions
        const scalarField w
        (
            nu.boundaryField()[p.index()]*p.deltaCoeffs()*p.magSf()
        );
        const scalar sumW = gSum(w);

        if (sumW > VSMALL)
        {
            const vector Ulid = gSum(w*patchInternalField())/sumW;
            const vectorField n(p.nf());

            operator==(Ulid - n*(n & Ulid));
        }
    }

    fixedValueFvPatchVectorField::updateCoeffs();
}


void Foam::freeLidVelocityFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    os.writeEntryIfDifferent<word>("nu", "nuFra", nuName_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        freeLidVelocityFvPatchVectorField
    );
}

// ************************************************************************* //
