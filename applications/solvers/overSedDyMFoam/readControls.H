// Time step (controlDict): Courant limits of Eqs. 34-35
adjustTimeStep = runTime.controlDict().lookupOrDefault("adjustTimeStep", false);
maxCo = runTime.controlDict().lookupOrDefault<scalar>("maxCo", 1);
maxAlphaCo = runTime.controlDict().lookupOrDefault<scalar>("maxAlphaCo", maxCo);
maxDeltaT = runTime.controlDict().lookupOrDefault<scalar>("maxDeltaT", GREAT);

// PIMPLE dictionary (fvSolution)
{
    const dictionary& pimpleDict = pimple.dict();

    correctPhi = pimpleDict.lookupOrDefault("correctPhi", mesh.dynamic());
    ddtCorr = pimpleDict.lookupOrDefault("ddtCorr", true);
    moveMeshOuterCorrectors =
        pimpleDict.lookupOrDefault("moveMeshOuterCorrectors", false);
    massFluxInterpolation =
        pimpleDict.lookupOrDefault("massFluxInterpolation", false);
    checkMeshCourantNo =
        pimpleDict.lookupOrDefault("checkMeshCourantNo", false);
    adjustFringe = pimpleDict.lookupOrDefault("oversetAdjustPhi", false);
    nAlphaCorr = pimpleDict.lookupOrDefault<label>("nAlphaCorr", 1);
}
