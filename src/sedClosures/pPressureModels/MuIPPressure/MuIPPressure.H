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
    Foam::sediment::pPressureModels::MuIPPressure

Description
    Stationary shear-induced pressure of the grain-inertia regime, Eq. 10:

        p_inf = rho_a (Bphi d |S| alpha/(alphaMaxG - alpha))^2

    Eq. 10 as printed carries rho^f; the grain density is used here, as the
    inertial number I = d|S|/sqrt(p/rho_a) that Eq. 10 inverts requires
    (with the dilatancy law alpha = alphaMaxG/(1 + I/Bphi)).
    alphaMaxG - alpha is floored at 1e-4.

Usage
    In constant/granularRheologyProperties:
    \verbatim
    PPressureModel  MuIPPressure;
    alphaMaxG       0.625;
    Bphi            0.31;
    \endverbatim

    \table
        Property  | Description                          | Required | Default
        alphaMaxG | Maximum packing, in (0, 1)           | no       | 0.625
        Bphi      | Dilatancy constant of Eq. 10, > 0    | no       | 0.31
    \endtable

SourceFiles
    MuIPPressure.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_pPressureModels_MuIPPressure_H
#define sediment_pPressureModels_MuIPPressure_H

#include "pPressureModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace pPressureModels
{

/*---------------------------------------------------------------------------*\
                         Class MuIPPressure Declaration
\*---------------------------------------------------------------------------*/

class MuIPPressure
:
    public pPressureModel
{
    // Private Data

        scalar alphaMaxG_;

        scalar Bphi_;

public:

    //- Runtime type information
    TypeName("MuIPPressure");


    // Constructors

        MuIPPressure
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    //- Destructor
    virtual ~MuIPPressure() = default;


    // Member Functions

        virtual wordList keywords() const
        {
            return wordList({"alphaMaxG", "Bphi"});
        }

        virtual tmp<volScalarField> pInf
        (
            const volScalarField& alpha,
            const volScalarField& magS
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace pPressureModels
} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
