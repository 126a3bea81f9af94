// Pressure correction for the excess pore pressure p_rbgh (p = p_rbgh +
// rho_b g.h).  Each phase flux is
//
//     phi_k = phiHbyA_k + c_k phi_other - D_k snGrad(p_rbgh)|Sf|
//
// where c_k is the explicit drag coupling.  The two are solved for phi_a,
// phi_b face by face (partial elimination), so that a strong drag does not
// need outer iterations to couple the phases.  The absolute mixture flux
// alphaf phi_a + betaf phi_b is divergence free (sum of Eqs. 1-2).
{
    const surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));

    // rAUf*ddtCorr(U, phi, Uf), zero on faces of old overset hole cells
    const auto ddtCorrFlux =
        [&]
        (
            const surfaceScalarField& rAUf,
            const volVectorField& Uk,
            const surfaceScalarField& phik,
            const autoPtr<surfaceVectorField>& Ufk
        )
        {
            tmp<surfaceScalarField> tcorr(rAUf*fvc::ddtCorr(Uk, phik, Ufk));
            if (overset)
            {
                tcorr.ref() *=
                    localMin<scalar>(mesh).interpolate(cellMask.oldTime());
            }
            return tcorr;
        };
    const surfaceScalarField betaf("betaf", scalar(1) - alphaf);

    // Fluid phase
    volScalarField rAUb("rAU.b", 1/UbEqn.A());
    if (overset)
    {
        mesh.interpolate(rAUb);
    }
    const surfaceScalarField rAUbf("rAUf.b", fvc::interpolate(rAUb));

    volVectorField HbyAb("HbyA.b", Ub);
    HbyAb = constrainHbyA(rAUb*UbEqn.H(), Ub, p_rbgh);
    if (overset && massFluxInterpolation)
    {
        fringeInterpolation.correct(HbyAb);
    }

    surfaceScalarField phiHbyAb("phiHbyA.b", fvc::flux(HbyAb));
    if (ddtCorr)
    {
        phiHbyAb += ddtCorrFlux(rAUbf, Ub, phib, Ubf);
    }

    // Turbulent suspension force on the fluid, on the faces and, for the
    // cell velocities, reconstructed from them
    if (sedimentPresent && turbulence.suspension())
    {
        const surfaceScalarField suspensionFlux
        (
            turbulence.fluidSuspensionFlux()
        );
        phiHbyAb += rAUbf*suspensionFlux;
        HbyAb += rAUb*reconstructFlux(suspensionFlux);
    }

    surfaceScalarField phiHbyA("phiHbyA", phiHbyAb);
    surfaceScalarField Dp("Dp", rAUbf/rhob);

    // Sediment phase: its predicted flux and the partial elimination
    autoPtr<sedimentPressureCorrection> sediment;
    if (sedimentPresent)
    {
        sediment.reset
        (
            new sedimentPressureCorrection
            (
                tUaEqn(), Ua, p_rbgh, alpha, beta, K, rhoa, rhob, rAUb,
                sedimentForceFlux(), overset,
                overset && massFluxInterpolation ? &fringeInterpolation : nullptr
            )
        );

        surfaceScalarField phiHbyAa
        (
            "phiHbyA.a",
            fvc::flux(sediment->HbyAa()) + sediment->phiForcea()
        );
        if (ddtCorr)
        {
            phiHbyAa += ddtCorrFlux(sediment->rAUaf(), Ua, phia, Uaf);
        }

        sediment->eliminate(phiHbyAa, phiHbyAb, rAUbf, rhoa, rhob);

        phiHbyA = sediment->phiHbyA(alphaf, betaf);
        Dp = sediment->Dp(alphaf, betaf);
    }

    // Adjustments of the mixture flux, relative to the mesh motion:
    // - fluid only, closed domain: the boundary fluxes balance, as in
    //   pimpleFoam and overPimpleDyMFoam (with sediment, the boundary fluxes
    //   of phiHbyA carry the gravity of the grains and fixedFluxPressure
    //   balances them);
    // - overset: the fringe fluxes of each zone balance (oversetAdjustPhi).
    // The same change goes to both phase fluxes (so that
    // alphaf phi_a + betaf phi_b keeps it).
    const bool balanceBoundary = !sedimentPresent && p_rbgh.needReference();
    const bool balanceFringe = overset && adjustFringe;
    if (balanceBoundary || balanceFringe)
    {
        const surfaceScalarField phiHbyAUnadjusted(phiHbyA);

        fvc::makeRelative(phiHbyA, U);
        if (balanceBoundary)
        {
            adjustPhi(phiHbyA, U, p_rbgh);
        }
        if (balanceFringe)
        {
            oversetAdjustPhi(phiHbyA, U);
        }
        fvc::makeAbsolute(phiHbyA, U);

        const surfaceScalarField dPhiHbyA(phiHbyA - phiHbyAUnadjusted);
        phiHbyAb += dPhiHbyA;
        if (sediment)
        {
            sediment->adjust(dPhiHbyA);
        }
    }

    // fixedFluxPressure: the mixture flux equals the wall velocity flux
    constrainPressure(p_rbgh, U, phiHbyA, Dp);

    // snGrad(p_rbgh)|Sf|, with the non-orthogonal correction of pEqn
    surfaceScalarField snGradpMagSf
    (
        IOobject("snGradpMagSf", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(p_rbgh.dimensions()*dimArea/dimLength, Zero)
    );

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(Dp, p_rbgh) == fvc::div(phiHbyA)
        );

        pEqn.setReference(pRefCell, getRefCellValue(p_rbgh, pRefCell));

        guard.solved
        (
            pEqn.solve(mesh.solver(p_rbgh.select(pimple.finalInnerIter())))
        );

        if (pimple.finalNonOrthogonalIter())
        {
            const surfaceScalarField pFlux(pEqn.flux());
            snGradpMagSf = pFlux/Dp;
            phi = phiHbyA - pFlux;
        }
    }

    #include "continuityErrsSed.H"

    // Explicit relaxation for the next outer iteration; the fluxes below use
    // the unrelaxed, conservative pressure gradient, the cell velocities the
    // gradient of the relaxed pressure (as pimpleFoam)
    p_rbgh.relax();

    // Phase fluxes and velocities
    if (sediment)
    {
        sediment->correctFluxes(snGradpMagSf, phia, phib);
        sediment->correctVelocities
        (
            fvc::grad(p_rbgh), HbyAb, rAUb, rhoa, rhob, reconstructFlux, Ua, Ub
        );
        forcing.clipDiluteSediment(alpha, alphaf, Ua, Ub, phia, phib);

        #include "setWallFluxes.H"
        fluxes.setMixture(alphaf);

        // In the packed bed (where the contact pressure acts) the mixture
        // part of the cell velocities follows the conservative mixture flux
        // (the face-momentum treatment of dense beds).  Drag does not damp
        // the mixture mode, and where gravity and the particle-pressure
        // gradient almost cancel, a checkerboard otherwise grows in the cell
        // velocities.  Not elsewhere: the flux reconstruction is not exact on
        // skewed cells, and around a moving body in a dilute suspension it
        // changed the body's velocity by 8 %.
        if (contactPressure->active())
        {
            const volScalarField packed(pos(pffPrime));
            const volVectorField dUmix
            (
                packed*(reconstructFlux(phi) - (alpha*Ua + beta*Ub))
            );
            Ua += dUmix;
            Ub += dUmix;
        }

        if (overset)
        {
            Ua *= cellMask;
            Ub *= cellMask;
        }
        Ua.correctBoundaryConditions();
        Ub.correctBoundaryConditions();

        // Diffusivity of the implicit contact-pressure flux of the next
        // alpha equation: the sediment flux driven by -grad(p_c) when the
        // fluid must flow back through the grains (closed 1-D column),
        //     alpha u_a = beta f/(K + (beta rho_a + alpha rho_b)/dt),
        // with f = -p_c' grad(alpha).  It is exact in the drag-dominated
        // limit (Darcy consolidation) and gives the implicit wave equation
        // of the inertial limit.
        if (contactPressure->active())
        {
            const dimensionedScalar rDeltaT(1/runTime.deltaT());

            alphaPpDiffusivity = fvc::interpolate
            (
                beta*pffPrime
               /(K + (beta*rhoa + alpha*rhob)*rDeltaT),
                schemeTerms::alphaPpDiffusivityFace()
            );
        }
    }
    else
    {
        // Fluid only: the PIMPLE update of pimpleFoam
        phib = phiHbyAb - rAUbf/rhob*snGradpMagSf;
        Ub = HbyAb - rAUb*fvc::grad(p_rbgh)/rhob;

        #include "setWallFluxes.H"
        fluxes.setMixture(alphaf);

        if (overset)
        {
            Ub *= cellMask;
        }
        Ub.correctBoundaryConditions();
        fluxes.followFluid();
    }

    U = alpha*Ua + beta*Ub;

    // Face velocities for the next mesh motion, from the absolute fluxes
    if (mesh.dynamic())
    {
        const surfaceVectorField n(mesh.Sf()/mesh.magSf());

        Ubf() = fvc::interpolate(Ub);
        Ubf() += n*(phib/mesh.magSf() - (n & Ubf()));

        if (sedimentPresent)
        {
            Uaf() = fvc::interpolate(Ua);
            Uaf() += n*(phia/mesh.magSf() - (n & Uaf()));
        }
    }

    // Fluxes relative to the mesh motion for the next transport step
    fluxes.makeRelative();
    fvc::makeRelative(phi, U);

    if (overset)
    {
        const surfaceScalarField faceMask
        (
            localMin<scalar>(mesh).interpolate(cellMask)
        );
        phi *= faceMask;
        phia *= faceMask;
        phib *= faceMask;
    }
}
