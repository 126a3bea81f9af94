// Courant numbers of the mixture flux (Eq. 34) and of the relative flux
// phi.a - phi.b (Eq. 35)
scalar CoNum = 0;
scalar alphaCoNum = 0;
{
    const scalarField& V = mesh.V().field();

    CoNum =
        0.5*gMax(fvc::surfaceSum(mag(phi))().primitiveField()/V)
       *runTime.deltaTValue();

    if (sedimentPresent)
    {
        alphaCoNum =
            0.5*gMax(fvc::surfaceSum(mag(phia - phib))().primitiveField()/V)
           *runTime.deltaTValue();
    }

    Info<< "Courant Number max: " << CoNum
        << "  relative-velocity Courant Number max: " << alphaCoNum << endl;
}

// Diffusion number of the explicit turbulent suspension force
// (fluidTurbulence), stable for <= 1
scalar suspensionNum = 0;
if (sedimentPresent && turbulence.suspension())
{
    suspensionNum = turbulence.suspensionNumber(runTime.deltaTValue());
    Info<< "Turbulent suspension number max: " << suspensionNum << endl;
    if (!adjustTimeStep && suspensionNum > 1 && !suspensionStepReported)
    {
        WarningInFunction
            << "The turbulent suspension number " << suspensionNum
            << " is above 1 at the fixed deltaT " << runTime.deltaTValue()
            << ": the explicit suspension force makes alpha oscillate from"
            << " cell to cell.  Lower deltaT to "
            << runTime.deltaTValue()/suspensionNum << " or less, or set"
            << " adjustTimeStep yes (maxSuspensionNumber, default 0.5)"
            << nl << endl;
        suspensionStepReported = true;
    }
}
