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

Class
    Foam::sediment::granularRheology

Description
    The dense-granular closures of constant/granularRheologyProperties:
    the mu(I) friction (Eqs. 13-16), the shear-induced particle pressure
    (Eqs. 10-12) and the effective fluid viscosity (Eq. 7).

    With granularRheology off all three are 'none' and their keys are not
    read.  With granularDilatancy on, the shear-induced pressure pa relaxes
    towards p_inf^s by the transport equation Eq. 12 with K2 = relaxPa;
    otherwise pa = p_inf^s.

    The dictionary is strict: a keyword that neither the selected models
    (their keywords()) nor acceptedKeywords::granularRheologyProperties
    know is a FatalIOError with the nearest valid one; the accepted ones
    that the selected models do not read are listed once in the log.

Usage
    \verbatim
    granularRheology    on;
    granularDilatancy   off;
    FrictionModel       MuI;            // none, MuI, MuIv
    PPressureModel      MuIPPressure;   // none, MuIPPressure, MuIvPPressure
    FluidViscosityModel BoyerEtAl;      // none, Einstein, BoyerEtAl
    alphaMaxG           0.625;
    mus                 0.4;
    mu2                 0.7;
    I0                  0.3;
    Bphi                0.31;
    Dsmall              1e-6;
    relaxPa             1;
    \endverbatim

    \table
        Property            | Description                        | Required | Default
        granularRheology    | Switch the three closures on       | yes      |
        granularDilatancy   | Solve Eq. 12 for pa                | no       | off
        relaxPa             | K2 of Eq. 12, > 0                  | no       | 1
        FrictionModel       | see frictionModel                  | if granularRheology |
        PPressureModel      | see pPressureModel                 | if granularRheology |
        FluidViscosityModel | see fluidViscosityModel            | if granularRheology |
    \endtable
    The keys of the selected models are described in their headers.

SourceFiles
    granularRheology.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_granularRheology_H
#define sediment_granularRheology_H

#include "frictionModel.H"
#include "pPressureModel.H"
#include "fluidViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{

/*---------------------------------------------------------------------------*\
                      Class granularRheology Declaration
\*---------------------------------------------------------------------------*/

class granularRheology
{
    // Private Data

        bool on_;

        bool dilatancy_;

        //- K2 of Eq. 12
        scalar relaxPa_;

        autoPtr<frictionModel> friction_;

        autoPtr<pPressureModel> pPressure_;

        autoPtr<fluidViscosityModel> fluidViscosity_;


public:

    // Constructors

        granularRheology
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    // Member Functions

        bool on() const { return on_; }

        //- Solve Eq. 12 for pa (else pa = p_inf)
        bool dilatancy() const { return dilatancy_; }

        //- K2 of Eq. 12
        scalar relaxPa() const { return relaxPa_; }

        const frictionModel& friction() const { return *friction_; }

        const pPressureModel& pPressure() const { return *pPressure_; }

        const fluidViscosityModel& fluidViscosity() const
        {
            return *fluidViscosity_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
