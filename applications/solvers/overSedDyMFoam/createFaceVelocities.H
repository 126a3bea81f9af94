// Face velocities of both phases on a moving mesh: after each mesh motion
// the absolute phase fluxes are rebuilt from them on the new face areas
// (as pimpleFoam does with Uf).  Written for restarts.

autoPtr<surfaceVectorField> Uaf;
autoPtr<surfaceVectorField> Ubf;

if (mesh.dynamic())
{
    Info<< "Reading/calculating face velocities Uf.a, Uf.b\n" << endl;

    Uaf.reset
    (
        new surfaceVectorField
        (
            IOobject
            (
                "Uf.a",
                runTime.timeName(),
                mesh,
                IOobject::READ_IF_PRESENT,
                IOobject::AUTO_WRITE
            ),
            fvc::interpolate(Ua)
        )
    );

    Ubf.reset
    (
        new surfaceVectorField
        (
            IOobject
            (
                "Uf.b",
                runTime.timeName(),
                mesh,
                IOobject::READ_IF_PRESENT,
                IOobject::AUTO_WRITE
            ),
            fvc::interpolate(Ub)
        )
    );
}
