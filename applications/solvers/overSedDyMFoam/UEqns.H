// Momentum of both phases (Eqs. 3-4), per unit mass of each phase, in the
// non-conservative form on the moving mesh:
//
//     ddt(U) + div(phi_rel, U) - U div(phi_abs) = dU/dt + (U - U_g).grad(U)
//
// The implicit part of the drag stays in the matrix; gravity, the pressure
// gradients and the explicit drag coupling are face fluxes of pEqn.H.

tmp<fvVectorMatrix> tUaEqn;
tmp<fvVectorMatrix> tUbEqn;

// U div(phi_abs) of a phase, in the cells whose continuity is solved (not
// in overset interpolated or hole cells, where div(phi) is not zero by
// construction and would act as a spurious source)
const auto continuitySource =
    [&](const surfaceScalarField& phik, const volVectorField& Uk)
    {
        return fvm::Sp
        (
            interpolatedCells*cellMask*fvc::div(fvc::absolute(phik, Uk)),
            Uk
        );
    };

// Fluid: tau^f = 2 rho_b nu^eff S^f (Eqs. 4-5, not weighted by beta)
{
    const volScalarField rBeta(1/max(beta, alphaSmall));

    tUbEqn =
    (
        fvm::ddt(Ub)
      + fvm::div(phib, Ub, schemeTerms::UbConvection())
      - rBeta
       *(
            fvm::laplacian(fvc::interpolate(nuEffb), Ub)
          + fvc::div(nuEffb*dev2(T(fvc::grad(Ub))))
        )
    );

    // Fluid only: div(phi) = 0, the conservative form of pimpleFoam
    if (sedimentPresent)
    {
        tUbEqn.ref() -= continuitySource(phib, Ub);
        tUbEqn.ref() += fvm::Sp(alpha*K/rhob, Ub);
    }

    // Driving force of forceProperties (a uniform explicit source)
    if (forcing.driven())
    {
        tUbEqn.ref() -= forcing.fluidAcceleration();
    }

    tUbEqn.ref().relax();
}

// Sediment: tau^s = 2 rho_a (alpha nu_a + nu_s) S^s (Eqs. 13-16)
if (sedimentPresent)
{
    tUaEqn =
    (
        fvm::ddt(Ua)
      + fvm::div(phia, Ua, schemeTerms::UaConvection())
      - continuitySource(phia, Ua)
      + fvm::Sp(beta*K/rhoa, Ua)
    );

    if (sedimentStress)
    {
        const volScalarField nuaTotal(alpha*nua + nuFra);
        const surfaceScalarField nuaTotalf(fvc::interpolate(nuaTotal));
        const word stressScheme(schemeTerms::UaStressLaplacian());

        tUaEqn.ref() -=
            1/max(alpha, alphaSmall)
           *(
                fvm::laplacian(nuaTotalf, Ua, stressScheme)
              + fvc::div(nuaTotal*dev2(T(fvc::grad(Ua))))
            );

        // Stabilisation of the explicit part (PIMPLE
        // deviatoricStressStabilisation theta): theta (alpha nu_a + nu_s)
        // laplacian(U.a) implicit minus the same at the last outer
        // corrector's U.a, zero once the outer loop has converged.  The
        // explicit div(nu dev2(T(grad U.a))) is of the size of the implicit
        // laplacian for compressive motion and, lagged by one corrector,
        // alternates from one to the next where nu_s is large (a slip wall
        // moving into the packing); the larger implicit operator damps it,
        // as the implicit (2 mu + lambda) laplacian of a segregated
        // solid-stress solver (Jasak & Weller 2000, Int. J. Numer. Meth.
        // Engng 48, 267-287; OpenFOAM's solidDisplacementFoam).
        if (deviatoricStressStabilisation > 0)
        {
            const surfaceScalarField nuStabilisation
            (
                "nuStabilisation",
                deviatoricStressStabilisation*nuaTotalf
            );
            tUaEqn.ref() -=
                1/max(alpha, alphaSmall)
               *(
                    fvm::laplacian(nuStabilisation, Ua, stressScheme)
                  - fvc::laplacian(nuStabilisation, Ua, stressScheme)
                );
        }
    }

    if (forcing.driven())
    {
        tUaEqn.ref() -= forcing.sedimentAcceleration();
    }

    tUaEqn.ref().relax();
}

fvVectorMatrix& UbEqn = tUbEqn.ref();

// Momentum predictor: the implicit stresses are inverted here (without it,
// a stiff frictional viscosity would make each pressure corrector a single
// Jacobi sweep).  Forces at the current pressure; the drag from the other
// phase is explicit.
if (pimple.momentumPredictor())
{
    if (sedimentPresent)
    {
        const volVectorField gradp(cellMask*fvc::grad(p_rbgh));

        guard.solved
        (
            solve
            (
                tUaEqn.ref()
             ==
                reconstructFlux(sedimentForceFlux()) - gradp/rhoa
              + beta*K/rhoa*Ub
            )
        );
        guard.solved
        (
            solve
            (
                UbEqn
             ==
              - gradp/rhob
              + alpha*K/rhob*Ua
            )
        );
    }
    else
    {
        guard.solved(solve(UbEqn == -cellMask*fvc::grad(p_rbgh)/rhob));
    }
}
