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
    Check of one linear-solver entry of system/fvSolution (solvers/\<field\>)
    before the first solve: the names of solver, preconditioner (a word, or
    a dictionary with the keyword preconditioner) and smoother must be in
    OpenFOAM's tables for the kind of matrix (symmetric: a Laplacian such as
    the pressure equation; asymmetric: with convection).  OpenFOAM's own
    message would come at the first solve without the field or the file;
    here a FatalIOError names the file and entry, the keyword, the nearest
    valid name and the valid ones:
    \verbatim
        Unknown preconditioner 'DILU' for the symmetric matrix of
        "<case>/system/fvSolution.solvers.p_rbgh" (did you mean 'DIC'?)
            valid: 4(DIC FDIC GAMG none)
    \endverbatim

SourceFiles
    linearSolverChecks.C

\*---------------------------------------------------------------------------*/

#ifndef linearSolverChecks_H
#define linearSolverChecks_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{

//- FatalIOError for an unknown solver, preconditioner or smoother name of
//- the linear-solver dictionary dict of a symmetric or asymmetric matrix
void checkLinearSolver(const dictionary& dict, const bool symmetric);

} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
