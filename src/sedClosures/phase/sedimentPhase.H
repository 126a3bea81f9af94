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
    Foam::sediment::phase

Description
    Material properties of one phase of the two-phase sediment model, read
    from the sub-dictionary \c phasea (sediment) or \c phaseb (fluid) of
    constant/transportProperties.  An unknown keyword is a FatalIOError
    with the nearest valid one; sedFoam's d_l, aE and bE are accepted and
    listed in the log as ignored.

Usage
    \verbatim
    phasea
    {
        rho     2650;       // density [kg/m3]
        nu      1e-6;       // molecular kinematic viscosity [m2/s]
        d       10e-3;      // grain (or droplet) diameter [m]
        sF      1;          // shape factor: drag uses the diameter sF*d
        hExp    2.65;       // hindrance exponent of the dilute drag law
    }
    \endverbatim

    \table
        Property | Description                          | Required | Default
        rho      | Density [kg/m3], > 0                 | yes      |
        nu       | Kinematic viscosity [m2/s], >= 0 (phase a), > 0 (phase b) | yes |
        d        | Diameter [m], > 0                    | yes      |
        sF       | Shape factor, > 0                    | no       | 1
        hExp     | Hindrance exponent, >= 0             | no       | 2.65
    \endtable

SourceFiles
    sedimentPhase.C

\*---------------------------------------------------------------------------*/

#ifndef sedimentPhase_H
#define sedimentPhase_H

#include "dictionary.H"
#include "dimensionedScalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{

/*---------------------------------------------------------------------------*\
                           Class phase Declaration
\*---------------------------------------------------------------------------*/

class phase
{
    // Private Data

        //- Short name: "a" (sediment) or "b" (fluid)
        word name_;

        dimensionedScalar rho_;
        dimensionedScalar nu_;
        dimensionedScalar d_;
        scalar sF_;
        scalar hExp_;


public:

    // Constructors

        //- Read sub-dictionary "phase<name>" of transportProperties.
        //  A zero viscosity is accepted only when allowZeroViscosity is set
        phase
        (
            const dictionary& transportProperties,
            const word& name,
            const bool allowZeroViscosity
        );


    // Member Functions

        const word& name() const { return name_; }

        //- Density [kg/m3]
        const dimensionedScalar& rho() const { return rho_; }

        //- Kinematic viscosity [m2/s]
        const dimensionedScalar& nu() const { return nu_; }

        //- Diameter [m]
        const dimensionedScalar& d() const { return d_; }

        //- Shape factor (drag uses sF*d)
        scalar sF() const { return sF_; }

        //- Hindrance exponent of the dilute drag law
        scalar hExp() const { return hExp_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
