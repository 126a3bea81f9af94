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
    The range check of a coefficient of the two-phase RAS models: a
    FatalIOError naming the coefficients dictionary (file and sub-dictionary),
    the keyword, its value and the valid range, when the value is not
    finite, negative, or zero where it must be positive.  No dictionary of
    its own.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef coefficientRange_H
#define coefficientRange_H

#include "dictionary.H"
#include "dimensionedScalar.H"
#include "error.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{

enum class coefficientRange
{
    positive,       //!< > 0
    nonNegative     //!< >= 0
};

inline void checkCoefficient
(
    const dictionary& coeffDict,
    const dimensionedScalar& coeff,
    const coefficientRange range
)
{
    const scalar value = coeff.value();
    const bool positive = (range == coefficientRange::positive);
    if (!std::isfinite(value) || value < 0 || (positive && value == 0))
    {
        FatalIOErrorInFunction(coeffDict)
            << "Keyword " << coeff.name() << " " << value << " of "
            << coeffDict.name() << ": valid " << coeff.name()
            << (positive ? " > 0" : " >= 0")
            << exit(FatalIOError);
    }
}

} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
