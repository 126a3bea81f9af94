// The closures of the start fields, where the start time has none written
// (a fresh run, or initial fields taken from another run's time): the
// first body update of the first step takes its force from them, which
// would otherwise have no particle pressure or frictional stress.  A
// restart reads them back instead (createFields.H).  The shear-induced
// pressure with dilatancy keeps its start field (its Eq. 12 is a step in
// time).
if
(
    sedimentPresent
 && !IOobject
    (
        "pS",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ
    ).typeHeaderOk<volScalarField>(true)
)
{
    Info<< "Closures evaluated from the start fields (no pS at time "
        << runTime.timeName() << ")" << nl << endl;

    const bool solveShearPressure = false;
    const bool updateFriction = true;
    #include "closures.H"
}
