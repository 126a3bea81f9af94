// Continuity error of the absolute mixture flux (sum of Eqs. 1-2)
{
    const volScalarField contErr(fvc::div(phi));

    const scalar sumLocalContErr =
        runTime.deltaTValue()*mag(contErr)().weightedAverage(mesh.V()).value();

    const scalar globalContErr =
        runTime.deltaTValue()*contErr.weightedAverage(mesh.V()).value();

    Info<< "time step continuity errors : sum local = " << sumLocalContErr
        << ", global = " << globalContErr << endl;
}
