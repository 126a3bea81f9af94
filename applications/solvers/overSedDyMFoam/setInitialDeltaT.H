// At the first step only reduce the time step to the Courant limits
if (adjustTimeStep && runTime.timeIndex() == 0)
{
    const scalar CoMax = max(CoNum/maxCo, alphaCoNum/maxAlphaCo);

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
