// At the first step only reduce the time step to the Courant limits and the
// suspension number
if (adjustTimeStep && runTime.timeIndex() == 0)
{
    const scalar CoMax =
        max
        (
            max(CoNum/maxCo, alphaCoNum/maxAlphaCo),
            suspensionNum/maxSuspensionNumber
        );

    runTime.setDeltaT
    (
        min
        (
            CoMax > SMALL
          ? runTime.deltaTValue()/CoMax
          : runTime.deltaTValue(),
            min(runTime.deltaTValue(), maxDeltaT)
        )
    );
}
