// The last stage of the PIMPLE loop (paper Fig. 1): the turbulence model of
// the fluid, at the final outer corrector only with PIMPLE's
// turbOnFinalIterOnly (default yes), and the effective viscosity of the next
// momentum equations
if (turbulence.active() && pimple.turbCorr())
{
    turbulence.correct();
    #include "effectiveFluidViscosity.H"
}
