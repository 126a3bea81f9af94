// Adjust the time step to both Courant limits and the suspension number,
// growing by at most 20 % a step
if (adjustTimeStep)
{
    const scalar maxDeltaTFact =
        min
        (
            maxCo/(CoNum + SMALL),
            min
            (
                maxAlphaCo/(alphaCoNum + SMALL),
                maxSuspensionNumber/(suspensionNum + SMALL)
            )
        );

    const scalar deltaTFact =
        min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);

    runTime.setDeltaT(min(deltaTFact*runTime.deltaTValue(), maxDeltaT));

    Info<< "deltaT = " << runTime.deltaTValue() << endl;
}
