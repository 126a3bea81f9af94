// On patches where a phase velocity is fixed (walls, inlets) its flux is the
// boundary velocity flux: each phase, not only the mixture, respects the
// wall, so no sediment crosses it.
{
    const surfaceVectorField::Boundary& SfBf = mesh.Sf().boundaryField();

    forAll(mesh.boundary(), patchi)
    {
        if (Ub.boundaryField()[patchi].fixesValue())
        {
            phib.boundaryFieldRef()[patchi] =
                Ub.boundaryField()[patchi] & SfBf[patchi];
        }
        if (sedimentPresent && Ua.boundaryField()[patchi].fixesValue())
        {
            phia.boundaryFieldRef()[patchi] =
                Ua.boundaryField()[patchi] & SfBf[patchi];
        }
    }
}
