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
    the first solve names neither the field nor the file.

\*---------------------------------------------------------------------------*/

// The linear solvers of the fields solved (with their Final variants):
// symmetric matrices for the pressure equations, asymmetric for the
// others; an entry for another field is not checked
{
    const wordList symmetricFields({p_rbgh.name(), "pcorr"});
    wordList asymmetricFields({Ub.name()});
    if (sedimentPresent)
    {
        asymmetricFields.append
        (
            wordList({Ua.name(), alpha.name(), pa.name()})
        );
    }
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
        if (matches(e.keyword(), symmetricFields))
        {
            sediment::checkLinearSolver(e.dict(), true);
        }
        if (matches(e.keyword(), asymmetricFields))
        {
            sediment::checkLinearSolver(e.dict(), false);
        }
    }
}
