// Time step (controlDict): Courant limits of Eqs. 34-35
adjustTimeStep = runTime.controlDict().lookupOrDefault("adjustTimeStep", false);
maxCo = runTime.controlDict().lookupOrDefault<scalar>("maxCo", 1);
maxAlphaCo = runTime.controlDict().lookupOrDefault<scalar>("maxAlphaCo", maxCo);
// and the diffusion number of the turbulent suspension force
maxSuspensionNumber =
    sediment::readPositive(runTime.controlDict(), "maxSuspensionNumber", 0.5);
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

    // The explicit part of the implicit contact-pressure flux of alphaEqn.H:
    // at the alpha of the last outer corrector (the term vanishes at the
    // outer loop's convergence) or at the step start (it then damps the
    // change of alpha over the step, O(dt))
    const word contactFlux
    (
        pimpleDict.lookupOrDefault<word>("contactFluxCorrection", "lastCorrector")
    );
    if (contactFlux != "lastCorrector" && contactFlux != "stepStart")
    {
        sediment::badValue
        (
            pimpleDict,
            "contactFluxCorrection",
            contactFlux,
            "lastCorrector or stepStart"
        );
    }
    contactFluxFromStepStart = (contactFlux == "stepStart");

    // The mu(I) friction (nu_s = mu(I) p/|S|, capped) evaluated once per
    // time step, at the final outer corrector, as OpenFOAM's
    // turbOnFinalIterOnly does for a turbulence model: between outer
    // correctors the plastic viscosity is a Picard iteration that does not
    // converge where it is far below its cap (closures.H)
    frictionOnFinalIterOnly =
        sediment::readSwitch(pimpleDict, "frictionOnFinalIterOnly", false);

    // theta of the implicit laplacian theta (alpha nu_a + nu_s) added to
    // the sediment stress and removed explicitly (UEqns.H), >= 0
    deviatoricStressStabilisation =
        sediment::readNonNegative
        (
            pimpleDict,
            "deviatoricStressStabilisation",
            0
        );
}
