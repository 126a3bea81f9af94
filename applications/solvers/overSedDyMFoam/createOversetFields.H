// Overset (dynamicOversetFvMesh): cellMask is 0 in hole cells and 1
// elsewhere, interpolatedCells 0 in interpolated cells (Fig. 2).  On other
// meshes both stay 1 and are not used.

const bool overset = isA<dynamicOversetFvMesh>(mesh);

volScalarField cellMask
(
    IOobject
    (
        "cellMask",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar("one", dimless, 1),
    zeroGradientFvPatchScalarField::typeName
);

volScalarField interpolatedCells
(
    IOobject
    (
        "interpolatedCells",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar("one", dimless, 1),
    zeroGradientFvPatchScalarField::typeName
);

if (overset)
{
    Info<< "Overset mesh: masking hole cells\n" << endl;

    // Fields that the overset mesh must not interpolate when it moves
    wordHashSet& nonInterpolated =
        const_cast<wordHashSet&>(Stencil::New(mesh).nonInterpolatedFields());

    for
    (
        const char* fieldName
      : {
            "HbyA.a", "HbyA.b", "grad(p_rbgh)",
            "surfaceIntegrate(phi)", "surfaceIntegrate(phiHbyA)",
            "cellMask", "cellDisplacement", "interpolatedCells",
            "cellInterpolationWeight"
        }
    )
    {
        nonInterpolated.insert(fieldName);
    }

    #include "setCellMask.H"
    #include "setInterpolatedCells.H"
}

// Fringe-face interpolation of HbyA (massFluxInterpolation)
oversetFaceInterpolation fringeInterpolation(mesh);
