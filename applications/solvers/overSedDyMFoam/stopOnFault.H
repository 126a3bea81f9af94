// After a failed check: write the state at the start of the current time
// step (the last good one) into its time directory, marked by
// uniform/lastGood, and stop with a non-zero exit status (without writing
// when solutionChecks has writeLastGood no).
if (guard.faulted())
{
    const scalar failedTime = runTime.value();

    if (!guard.writesLastGood())
    {
        FatalErrorInFunction
            << guard.fault().c_str() << nl
            << "    at time " << failedTime << "; no last good time kept"
            << " (solutionChecks writeLastGood no): restart from the last"
            << " written time" << nl
            << exit(FatalError);
    }

    if (mesh.moving())
    {
        mesh.movePoints(mesh.oldPoints());
    }
    forAll(bodyMotions, bodyi)
    {
        bodyMotions[bodyi].restoreStepStart();
    }

    runTime.setTime(runTime.value() - runTime.deltaTValue(), runTime.timeIndex() - 1);

    IOdictionary lastGood
    (
        IOobject
        (
            "lastGood",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    lastGood.add("fault", guard.fault());
    lastGood.add("failedAtTime", failedTime);

    // The start time holds the user's initial conditions: only mark it
    const bool startTime = (runTime.timeIndex() == runTime.startTimeIndex());
    if (!startTime)
    {
        // Mesh, body state and function objects, then the fields as they
        // were at the start of the step over those of the failed one
        timeWriteMark mark(runTime);
        const bool written = mark.write(runTime, true);
        stepStart.write();
        mark.complete(written);
    }
    lastGood.regIOobject::write();

    FatalErrorInFunction
        << guard.fault().c_str() << nl
        << "    at time " << failedTime << "; the last good time "
        << runTime.timeName()
        << (startTime ? " is the start time, left as it was" : " is written")
        << " (marked by "
        << runTime.timeName()/"uniform"/"lastGood" << ")" << nl
        << exit(FatalError);
}
