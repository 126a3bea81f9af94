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
    Checks of the case set-up that the libraries cannot make themselves,
    included in createFields.H after checkAlpha.H, before the first time
    step:

    - system/controlDict: deltaT > 0, and with adjustTimeStep maxCo,
      maxAlphaCo, maxDeltaT > 0 (solutionChecks is checked by the guard,
      solutionGuard.H);
    - the boundary values of alpha.a lie in [0, alphaMax] (checkAlpha.H
      checks the internal field);
    - system/fvSchemes: the sections without a default scheme ('default
      none') give every term that the solver uses with the options of the
      case (schemeTerms.H), all missing terms reported at once.  Included
      before the first field operation, which would look up a term.

    (The fields the mesh itself needs, pointDisplacement and on an overset
    mesh zoneID, are checked by the motion solver
    sixDoFRigidBodyMotionSedSolver: the mesh is built before this file.)

    Each mistake is a FatalIOError that names the file, the keyword and
    what is valid.

\*---------------------------------------------------------------------------*/

{
    const dictionary& controlDict = runTime.controlDict();

    // Time step (readControls.H)
    sediment::readPositive(controlDict, "deltaT");
    if (controlDict.lookupOrDefault("adjustTimeStep", false))
    {
        sediment::readPositive(controlDict, "maxCo", 1);
        sediment::readPositive(controlDict, "maxAlphaCo", 1);
        sediment::readPositive(controlDict, "maxDeltaT", GREAT);
    }

    // The terms of system/fvSchemes for the options of the case
    {
        schemeTerms::caseOptions options;
        options.sediment = sedimentPresent;
        options.sedimentStress = sedimentPresent && sedimentStress;
        options.contactPressure = sedimentPresent && contactPressure->active();
        options.particlePressure =
            sedimentPresent
         && (contactPressure->active() || shearPressure.active());
        options.dilatancy =
            sedimentPresent && shearPressure.active() && rheology.dilatancy();
        options.alphaDiffusion =
            sedimentPresent && alphaDiffusion.value() > 0;
        // The PIMPLE switches with the defaults of readControls.H (whose
        // variables the -postProcess mode of createFields.H does not have)
        options.movingMesh = mesh.dynamic();
        options.correctPhi =
            mesh.dynamic()
         && pimple.dict().lookupOrDefault("correctPhi", mesh.dynamic());
        options.ddtCorr = pimple.dict().lookupOrDefault("ddtCorr", true);

        // The body's forcesSed, or one of the function objects
        options.bodyForces = !bodyMotions.empty();
        const dictionary& functions = controlDict.subOrEmptyDict("functions");
        for (const entry& e : functions)
        {
            if
            (
                e.isDict()
             && e.dict().lookupOrDefault<word>("type", "")
             == functionObjects::forcesSed::typeName
            )
            {
                options.bodyForces = true;
            }
        }

        schemeTerms(options).check(mesh);
    }

    // Boundary values of alpha.a (coupled patches hold neighbour cell
    // values, checked with the internal field)
    forAll(alpha.boundaryField(), patchi)
    {
        const fvPatchScalarField& alphap = alpha.boundaryField()[patchi];

        if (alphap.coupled() || alphap.empty())
        {
            continue;
        }

        const scalar alphaLow = min(alphap);
        const scalar alphaHigh = max(alphap);

        if (alphaLow < 0 || alphaHigh > alphaMax)
        {
            FatalIOError
            (
                FUNCTION_NAME, __FILE__, __LINE__, alpha.objectPath(), -1, -1
            )
                << "Value of " << alpha.name() << " on patch '"
                << alphap.patch().name() << "' (boundaryField "
                << alphap.patch().name() << ", type " << alphap.type()
                << ") outside [0, alphaMax = " << alphaMax
                << "] (alphaMax from " << ppProperties.name() << ")" << nl
                << "    min " << alphaLow << ", max " << alphaHigh << nl
                << exit(FatalIOError);
        }
    }
}
