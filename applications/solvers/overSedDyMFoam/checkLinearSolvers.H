/*---------------------------------------------------------------------------*\
  overSedDyMFoam: two-phase sediment transport with moving rigid bodies
  on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of overSedDyMFoam.

    overSedDyMFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.  See the file LICENSE.

Description
    Check of system/fvSolution's linear solvers before the first solve,
    included after the fields are created: the solver, preconditioner and
    smoother of every field solved must be known to OpenFOAM for its kind
    of matrix (sediment::checkLinearSolver), since OpenFOAM's own message at
    the first solve names neither the field nor the file; and the fields of
    the fluid's turbulence model, solved only at the end of the first time
    step, must have an entry (with their Final variants), all missing ones
    named at once.

\*---------------------------------------------------------------------------*/

// The linear solvers of the fields solved (with their Final variants):
// symmetric matrices for the pressure equations (p_rbgh's asymmetric on an
// overset mesh), asymmetric for the others; an entry for another field is
// not checked
{
    wordList asymmetricFields({Ub.name()});
    if (sedimentPresent)
    {
        asymmetricFields.append
        (
            wordList({Ua.name(), alpha.name(), pa.name()})
        );
    }
    asymmetricFields.append(turbulence.solvedFields());
    const auto matches = [](const keyType& key, const wordList& fields)
    {
        for (const word& field : fields)
        {
            if (key.match(field) || key.match(field + "Final"))
            {
                return true;
            }
        }
        return false;
    };

    for (const entry& e : mesh.solutionDict().subOrEmptyDict("solvers"))
    {
        if (!e.isDict())
        {
            continue;
        }
        // On an overset mesh the interpolation stencils make the pressure
        // matrix asymmetric too (not pcorr's: it leaves the fringe out)
        if (matches(e.keyword(), wordList({p_rbgh.name()})))
        {
            sediment::checkLinearSolver(e.dict(), !overset);
        }
        if (matches(e.keyword(), wordList({"pcorr"})))
        {
            sediment::checkLinearSolver(e.dict(), true);
        }
        if (matches(e.keyword(), asymmetricFields))
        {
            sediment::checkLinearSolver(e.dict(), false);
        }
    }

    wordList missing;
    for (const word& field : turbulence.solvedFields())
    {
        for (const word& name : {field, word(field + "Final")})
        {
            bool found = false;
            for (const entry& e : mesh.solutionDict().subOrEmptyDict("solvers"))
            {
                found = found || (e.isDict() && e.keyword().match(name));
            }
            if (!found)
            {
                missing.append(name);
            }
        }
    }
    if (!missing.empty())
    {
        FatalIOErrorInFunction(mesh.solutionDict())
            << "No linear solver for " << flatOutput(missing) << " of the"
            << " fluid's turbulence model in the solvers of "
            << mesh.solutionDict().name() << " (valid: an entry for each,"
            << " e.g. \"(k.b|epsilon.b|omega.b)(|Final)\" { solver PBiCGStab;"
            << " preconditioner DILU; tolerance 1e-8; relTol 0; })"
            << exit(FatalIOError);
    }
}
