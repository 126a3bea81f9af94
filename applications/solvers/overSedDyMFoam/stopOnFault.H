// After a failed check: write the state at the start of the current time
// step (the last good one) into its time directory, marked by
// uniform/lastGood, and stop with a non-zero exit status.
if (guard.faulted())
{
    const scalar failedTime = runTime.value();

    alpha == alpha.oldTime();
    beta == scalar(1) - alpha;
    Ua == Ua.oldTime();
    Ub == Ub.oldTime();
    p_rbgh == p_rbgh.oldTime();
    if (rheology.dilatancy())
    {
        pa == pa.oldTime();
    }
    U == alpha*Ua + beta*Ub;

    if (mesh.moving())
    {
        mesh.movePoints(mesh.oldPoints());
    }
    if (bodyMotion)
    {
        bodyMotion->restoreStepStart();
    }

    // Fluxes consistent with the restored velocities (a restart reads them)
    phia = fvc::flux(Ua);
    phib = fvc::flux(Ub);
    if (mesh.dynamic())
    {
        Uaf() = fvc::interpolate(Ua);
        Ubf() = fvc::interpolate(Ub);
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

    runTime.writeNow();
    lastGood.regIOobject::write();

    FatalErrorInFunction
        << guard.fault().c_str() << nl
        << "    at time " << failedTime << "; the last good time "
        << runTime.timeName() << " is written (marked by "
        << runTime.timeName()/"uniform"/"lastGood" << ")" << nl
        << exit(FatalError);
}
