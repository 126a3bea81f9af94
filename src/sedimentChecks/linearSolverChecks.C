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

\*---------------------------------------------------------------------------*/

#include "linearSolverChecks.H"
#include "sedimentChecks.H"
#include "lduMatrix.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// FatalIOError unless name is one of valid
void checkName
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::word& name,
    const Foam::wordList& valid,
    const bool symmetric
)
{
    using namespace Foam;

    if (valid.found(name))
    {
        return;
    }

    FatalIOErrorInFunction(dict)
        << "Unknown " << key << " '" << name << "' for the "
        << (symmetric ? "symmetric" : "asymmetric") << " matrix of "
        << dict.name() << " (did you mean '"
        << sediment::nearestKey(name, valid) << "'?)" << nl
        << "    valid: " << flatOutput(valid) << nl
        << exit(FatalIOError);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::sediment::checkLinearSolver
(
    const dictionary& dict,
    const bool symmetric
)
{
    requireEntry(dict, "solver", "the name of a linear solver, e.g. PBiCGStab");

    const word solverName(dict.get<word>("solver"));
    wordList solvers
    (
        symmetric
      ? lduMatrix::solver::symMatrixConstructorTablePtr_->sortedToc()
      : lduMatrix::solver::asymMatrixConstructorTablePtr_->sortedToc()
    );
    solvers.append("diagonal");
    checkName(dict, "solver", solverName, solvers, symmetric);

    if (const entry* e = dict.findEntry("preconditioner", keyType::LITERAL))
    {
        const word name
        (
            e->isDict()
          ? e->dict().get<word>("preconditioner")
          : dict.get<word>("preconditioner")
        );
        checkName
        (
            dict,
            "preconditioner",
            name,
            symmetric
          ? lduMatrix::preconditioner::symMatrixConstructorTablePtr_
                ->sortedToc()
          : lduMatrix::preconditioner::asymMatrixConstructorTablePtr_
                ->sortedToc(),
            symmetric
        );
    }

    if (dict.found("smoother"))
    {
        checkName
        (
            dict,
            "smoother",
            dict.get<word>("smoother"),
            symmetric
          ? lduMatrix::smoother::symMatrixConstructorTablePtr_->sortedToc()
          : lduMatrix::smoother::asymMatrixConstructorTablePtr_->sortedToc(),
            symmetric
        );
    }
}


// ************************************************************************* //
