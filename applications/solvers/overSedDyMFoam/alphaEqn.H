// Sediment mass conservation in the relative-velocity form, Eq. 27:
//
//     d(alpha)/dt + div(phi alpha) + div(phir alpha beta) = 0
//
// with phi the mixture flux relative to the mesh (Eq. 30) and
// phir = phi.a - phi.b the relative flux of the phases (Eq. 31; the mesh
// flux cancels in the difference).  The contact-pressure part of the
// particle flux is made implicit: the laplacian of alphaPpDiffusivity is
// added implicitly and removed explicitly at the alpha of the last outer
// corrector, so that it vanishes at the outer loop's convergence (PIMPLE
// contactFluxCorrection lastCorrector, the default).  With
// contactFluxCorrection stepStart it is removed at the step-start alpha: it
// then damps the change of alpha over the step, an O(dt) term.
{
    const word alphaScheme(schemeTerms::alphaConvection());
    const word alpharScheme(schemeTerms::alphaRelativeConvection());
    const word alphaPpScheme(schemeTerms::alphaContactFlux());

    const surfaceScalarField phir("phir", phia - phib);

    tmp<volScalarField> tAlphaPpExplicit;
    if (contactPressure->active())
    {
        tAlphaPpExplicit =
            fvc::laplacian
            (
                alphaPpDiffusivity,
                contactFluxFromStepStart ? alpha.oldTime() : alpha,
                alphaPpScheme
            );
    }

    for (label acorr = 0; acorr < nAlphaCorr; ++acorr)
    {
        fvScalarMatrix alphaEqn
        (
            fvm::ddt(alpha)
          + fvm::div(phi, alpha, alphaScheme)
          + fvm::div(-fvc::flux(-phir, beta, alpharScheme), alpha, alpharScheme)
        );

        if (contactPressure->active())
        {
            alphaEqn -= fvm::laplacian(alphaPpDiffusivity, alpha, alphaPpScheme);
            alphaEqn += tAlphaPpExplicit();
        }

        if (alphaDiffusion.value() > 0)
        {
            alphaEqn -= fvm::laplacian(alphaDiffusion, alpha);
        }

        alphaEqn.relax();
        guard.solved(alphaEqn.solve());

        alpha.max(0);
        if (contactPressure->packingLimiter())
        {
            alpha.min(alphaMax*(1 - 1e-6));
        }
        if (overset)
        {
            alpha *= cellMask;
        }
        alpha.correctBoundaryConditions();

        beta = scalar(1) - alpha;
    }

    Info<< "Sediment volume fraction: mean = "
        << alpha.weightedAverage(mesh.Vsc()).value()
        << "  min = " << gMin(alpha.primitiveField())
        << "  max = " << gMax(alpha.primitiveField()) << endl;
}
