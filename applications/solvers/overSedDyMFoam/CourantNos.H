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
