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

Namespace
    Foam::sediment::acceptedKeywords

Description
    The keywords that each material dictionary may give besides those that
    the selected models read: the keywords of the models not selected, and
    those of sedFoam's cases and solver (SedFoam/sedfoam, tutorials and
    tutorialsDyM) that this solver does not use.  They are accepted and
    listed once in the log as ignored (sediment::checkKeywords); any other
    keyword is an error that names the file, the keyword and the nearest
    valid one.

    sedFoam keywords that are ignored here, and why:
    \table
        Dictionary        | Keywords                | Reason
        transportProperties | transportModel nu     | not read by sedFoam either
        transportProperties | Dsmall                | read from granularRheologyProperties (older sedFoam's place)
        transportProperties | nuMaxExp bidispersity alphaAlpha Cvm Cl | models this solver does not have
        phasea, phaseb    | d_l aE bE               | bidisperse and Engelund drag, not implemented
        ppProperties      | eta p eta0_ eta1_       | older sedFoam spellings, ignored there too
        granularRheologyProperties | n BulkFactor alpha_c K_dila PaMin tau_inv_min DilatancyModel granularCohesion | models this solver does not have (dilatancy is relaxPa's Eq. 12)
    \endtable

SourceFiles
    acceptedKeywords.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_acceptedKeywords_H
#define sediment_acceptedKeywords_H

#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace acceptedKeywords
{

//- Top level of constant/transportProperties
extern const wordList transportProperties;

//- Sub-dictionaries phasea and phaseb of constant/transportProperties
extern const wordList phase;

//- constant/interfacialProperties
extern const wordList interfacialProperties;

//- constant/ppProperties
extern const wordList ppProperties;

//- constant/granularRheologyProperties
extern const wordList granularRheologyProperties;

} // End namespace acceptedKeywords
} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
