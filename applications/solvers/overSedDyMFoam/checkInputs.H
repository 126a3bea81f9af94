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
      solutionGuard.H); writeInterval > 0 (an integer >= 1 with
      writeControl timeStep); endTime not before the start time; every
      function object has a type;
    - system/fvSolution PIMPLE: nOuterCorrectors and nCorrectors integers
      >= 1, nNonOrthogonalCorrectors an integer >= 0;
    - -parallel: the start time's fields and constant/polyMesh of the case
      are not newer than their decomposed copies (a warning names them);
    - (the turbulence dictionaries are checked by fluidTurbulence);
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

    // Writing and the end time: a zero or negative interval would never
    // write (or divide by zero), an end before the start runs nothing
    const word writeControl
    (
        controlDict.lookupOrDefault<word>("writeControl", "timeStep")
    );
    if (writeControl == "timeStep")
    {
        sediment::readCount(controlDict, "writeInterval", 1, 1);
    }
    else
    {
        sediment::readPositive(controlDict, "writeInterval", 1);
    }
    if (runTime.endTime().value() < runTime.startTime().value())
    {
        sediment::badValue
        (
            controlDict,
            "endTime",
            runTime.endTime().value(),
            "endTime >= the start time " + name(runTime.startTime().value())
        );
    }

    // PIMPLE: at least one outer corrector and one pressure corrector,
    // otherwise nothing (or no pressure) is solved
    sediment::readCount(pimple.dict(), "nOuterCorrectors", 1, 1);
    sediment::readCount(pimple.dict(), "nCorrectors", 1, 1);
    sediment::readCount(pimple.dict(), "nNonOrthogonalCorrectors", 0, 0);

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
        options.turbulenceModel =
            sediment::fluidTurbulence::requestedModel(mesh);

        // The body's forcesSed, or one of the function objects; each names
        // its type (OpenFOAM's own reader would not name a misspelt keyword)
        options.bodyForces = !bodyMotions.empty();
        for (const entry& e : controlDict.subOrEmptyDict("functions"))
        {
            if (!e.isDict())
            {
                continue;
            }
            sediment::requireEntry
            (
                e.dict(),
                "type",
                "the type of the function object, e.g. forcesSed"
            );
            if
            (
                e.dict().get<word>("type")
             == functionObjects::forcesSed::typeName
            )
            {
                options.bodyForces = true;
            }
        }

        schemeTerms(options).check(mesh);
    }

    // -parallel reads the decomposed copies: a case file edited after
    // decomposePar would be silently ignored
    if (Pstream::parRun() && Pstream::master())
    {
        const fileName caseDir(runTime.globalPath());
        const fileName processorDir(runTime.path());
        const auto modified = [](const fileName& name)
        {
            return isFile(name, false)
              ? lastModified(name) : lastModified(name + ".gz");
        };

        wordList newer;
        for
        (
            const fileName& dir
          : {fileName(runTime.timeName()), fileName("constant/polyMesh")}
        )
        {
            for (const fileName& file : readDir(caseDir/dir, fileName::FILE))
            {
                const fileName copy(processorDir/dir/file);
                if (isFile(copy) && modified(caseDir/dir/file) > modified(copy))
                {
                    newer.append(dir/file);
                }
            }
        }
        if (newer.size())
        {
            WarningInFunction
                << "Files of the case newer than their decomposed copies in "
                << processorDir.name() << " (the run reads the copies; run"
                << " decomposePar -force to use them): "
                << flatOutput(newer) << nl << endl;
        }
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
