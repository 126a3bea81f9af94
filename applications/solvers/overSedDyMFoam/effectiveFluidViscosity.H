// Effective viscosity of the fluid stress (Eqs. 5-7): the mixture viscosity
// of the fluidViscosityModel (nu_b without one) plus the eddy viscosity of
// the fluid's turbulence model, and muEff = rho_b nu^eff, which forcesSed
// integrates on the bodies.  Unchanged when neither acts.
if (fluidViscosity.active() || turbulence.active())
{
    if (fluidViscosity.active())
    {
        nuEffb = fluidViscosity.nuEff(alpha);
    }
    else
    {
        nuEffb = nub;
    }
    if (turbulence.active())
    {
        nuEffb += turbulence.nut();
    }
    muEff = rhob*nuEffb;
}
