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

Application
    overSedDyMFoam

Group
    grpMultiphaseSolvers grpMovingMeshSolvers

Description
    Two-phase Eulerian-Eulerian solver for sediment (phase a) in a fluid
    (phase b), laminar or with a RAS model of the fluid, with static,
    morphing or overset meshes, so that
    rigid bodies moved by the 6-DoF motion solver of the library
    sixDoFRigidBodyMotionSedFoam feel fluid and granular forces.

    Equations (see README.md for the map to the paper):
    - mass of both phases on the moving mesh (Eqs. 1-2), alpha in the
      relative-velocity form (Eqs. 27-31), alphaEqn.H;
    - momentum of both phases (Eqs. 3-4) with the fluid stress of Eqs. 5-7,
      the particle pressure of Eqs. 8-12 and the mu(I) stress of Eqs. 13-16,
      UEqns.H, closures.H;
    - excess pore pressure p_rbgh, PIMPLE, with partial elimination of the
      drag coupling, pEqn.H;
    - the turbulence of the fluid, the last stage of the loop (Fig. 1):
      sedFoam's twophasekEpsilon or twophasekOmega when
      constant/turbulenceProperties.b asks for RAS, correctTurbulence.H
      (library sedTurbulenceModels, fluidTurbulence);
    - time step from the Courant numbers of Eqs. 34-35 and, with the
      turbulent suspension force, its diffusion number.

    Without constant/dynamicMeshDict the mesh is static and the solver is a
    plain sedFoam.  Where alpha.a is zero everywhere (interior and
    boundaries) only the fluid phase is solved.  Without
    constant/turbulenceProperties.b (or with simulationType laminar in it)
    no turbulence model is constructed.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "dynamicFvMesh.H"
#include "pimpleControl.H"
#include "constrainHbyA.H"
#include "constrainPressure.H"

#include "dynamicOversetFvMesh.H"
#include "cellCellStencilObject.H"
#include "localMin.H"
#include "oversetAdjustPhi.H"

#include "sedimentPhase.H"
#include "sedimentChecks.H"
#include "linearSolverChecks.H"
#include "acceptedKeywords.H"
#include "movingSlipWallVelocityFvPatchVectorField.H"
#include "interfacialDrag.H"
#include "ppModel.H"
#include "granularRheology.H"
#include "forceProperties.H"
#include "fluxReconstructor.H"
#include "oversetFaceInterpolation.H"
#include "solutionGuard.H"
#include "schemeTerms.H"
#include "forcesSed.H"
#include "lastGoodState.H"
#include "timeWriteMark.H"
#include "logPrecision.H"
#include "phaseFluxes.H"
#include "sedimentFaceForce.H"
#include "sedimentPressureCorrection.H"
#include "fluidTurbulence.H"
#include "sixDoFRigidBodyMotionSedSolver.H"
#include "bodyCoupledPimpleControl.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Two-phase (sediment and fluid) Eulerian solver on static,"
        " morphing or overset meshes, for rigid bodies moved by fluid"
        " and granular forces."
    );

    #define CREATE_CONTROL createBodyControl.H
    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"

    // The log's digits apart from the files' (logPrecision)
    const logPrecision logDigits(runTime);

    // A start time left incomplete by an interrupted write is refused
    // before its files are read
    timeWriteMark::checkStart(runTime);

    // A number beyond the range of a double in the files of the start time
    // or of constant/ would trap in OpenFOAM's reader (SIGFPE)
    for
    (
        const fileName& dir
      : {runTime.timePath(), runTime.globalPath()/runTime.constant()}
    )
    {
        for (const fileName& file : readDir(dir, fileName::FILE))
        {
            sediment::checkNumberRange(dir/file);
        }
    }

    #include "createDynamicFvMesh.H"

    #include "createBodyControl.H"

    #include "createControls.H"
    #include "createFields.H"
    #include "createOversetFields.H"
    #include "createFaceVelocities.H"
    #include "checkLinearSolvers.H"
    #include "checkMovingWalls.H"

    #include "startClosures.H"

    #include "CourantNos.H"
    #include "setInitialDeltaT.H"

    // Written in place of the fields of a step that fails
    lastGoodState stepStart(mesh);

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readControls.H"
        #include "CourantNos.H"
        #include "setDeltaT.H"

        if (guard.writesLastGood())
        {
            stepStart.store();
        }

        ++runTime;
        logDigits.apply();

        Info<< "Time = " << runTime.timeName() << nl << endl;

        while (pimple.loop())
        {
            if (pimple.firstIter() || moveMeshOuterCorrectors)
            {
                #include "moveMesh.H"
            }

            if (sedimentPresent)
            {
                #include "alphaEqn.H"

                const bool solveShearPressure = true;
                const bool updateFriction =
                    !frictionOnFinalIterOnly || pimple.finalIter();
                #include "closures.H"
            }

            #include "UEqns.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            #include "correctTurbulence.H"
        }

        // A failing step stops the run after writing the last good time
        guard.check(Ub);
        guard.check(p_rbgh);
        if (sedimentPresent)
        {
            guard.check(alpha);
            guard.check(Ua);
        }
        guard.checkConvergence(runTime.timeName());
        #include "stopOnFault.H"

        p_hyd = rhob*gh;

        if (runTime.writeTime())
        {
            timeWriteMark mark(runTime);
            mark.complete(mark.write(runTime, false));
        }

        runTime.printExecutionTime(Info);

        #include "stopAtWall.H"
        if (bodyAtWall)
        {
            break;
        }

        // SIGTERM, SIGINT or SIGHUP: write the current time and stop
        if (const int sig = solutionGuard::signalReceived())
        {
            {
                timeWriteMark mark(runTime);
                mark.complete(mark.write(runTime, true));
            }
            Info<< nl << "Stopped by signal " << sig << " at time "
                << runTime.timeName() << " (written)" << nl << endl;

            // Not a return from main: argList's destructor would exit with 0
            Pstream::exit(128 + sig);
        }
    }

    // The end time is always kept, also when a restart from an odd time
    // puts it off the write interval
    if (runTime.timeIndex() > runTime.startTimeIndex() && !runTime.writeTime())
    {
        timeWriteMark mark(runTime);
        mark.complete(mark.write(runTime, true));
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
