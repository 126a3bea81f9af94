// Closures of the current alpha and velocities.  Terms switched off
// ('none') are neither evaluated nor stored.  The includer sets
// solveShearPressure: the transport of pa with dilatancy (Eq. 12) is a step
// in time, solved in the outer correctors only (not at start-up); and
// updateFriction: with PIMPLE frictionOnFinalIterOnly the mu(I) friction is
// evaluated at the final outer corrector only, and the other correctors of
// the next step keep it.
{
    // Contact pressure, Eq. 9
    if (contactPressure->active())
    {
        pff = contactPressure->pff(alpha);
        pffPrime = contactPressure->pffPrime(alpha);
    }

    // Shear rate |S| = sqrt(2 S:S) of the particle phase, S of Eq. 6
    if ((friction.active() && updateFriction) || shearPressure.active())
    {
        magSa = Foam::sqrt(2.0)*mag(dev(symm(fvc::grad(Ua))));
    }

    // Shear-induced pressure, Eqs. 10-11, relaxed by Eq. 12 with dilatancy
    if (shearPressure.active())
    {
        if (!rheology.dilatancy())
        {
            pa = shearPressure.pInf(alpha, magSa);
        }
        else if (solveShearPressure)
        {
            const volScalarField relaxRate(rheology.relaxPa()*magSa);

            fvScalarMatrix paEqn
            (
                fvm::ddt(pa)
              + fvm::div(phia, pa, schemeTerms::paConvection())
              - fvm::Sp(fvc::div(fvc::absolute(phia, Ua)), pa)
             ==
              - fvm::Sp(relaxRate, pa)
              + relaxRate*shearPressure.pInf(alpha, magSa)
            );
            paEqn.relax();
            guard.solved(paEqn.solve());
            pa.max(0);
        }
    }

    // Total particle pressure, Eq. 8
    if (contactPressure->active() || shearPressure.active())
    {
        pS = pff + pa;
    }

    // mu(I) friction, Eqs. 14 and 16, capped at nuMax
    if (friction.active() && updateFriction)
    {
        muI = friction.muI(pS, magSa);
        nuFra = min(friction.nuFra(pS, magSa, muI), nuMax);
        muFra = rhoa*nuFra;
    }

    // Effective fluid viscosity, Eq. 7, with the eddy viscosity
    #include "effectiveFluidViscosity.H"

    // Drag coefficient of Eqs. 3-4
    K = drag.K(alpha, mag(Ua - Ub));
}
