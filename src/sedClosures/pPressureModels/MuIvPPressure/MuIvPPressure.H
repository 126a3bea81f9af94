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
    Foam::sediment::pPressureModels::MuIvPPressure

Description
    Stationary shear-induced pressure of the viscous regime, Eq. 11:

        p_inf = rho_b nu_b |S| (alpha/(alphaMaxG - alpha))^2

    alphaMaxG - alpha is floored at 1e-4.

Usage
    In constant/granularRheologyProperties:
    \verbatim
    PPressureModel  MuIvPPressure;
    alphaMaxG       0.625;
    \endverbatim

    \table
        Property  | Description                 | Required | Default
        alphaMaxG | Maximum packing, in (0, 1)  | no       | 0.625
    \endtable

SourceFiles
    MuIvPPressure.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_pPressureModels_MuIvPPressure_H
#define sediment_pPressureModels_MuIvPPressure_H

#include "pPressureModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace pPressureModels
{

/*---------------------------------------------------------------------------*\
                        Class MuIvPPressure Declaration
\*---------------------------------------------------------------------------*/

class MuIvPPressure
:
    public pPressureModel
{
    // Private Data

        scalar alphaMaxG_;

public:

    //- Runtime type information
    TypeName("MuIvPPressure");


    // Constructors

        MuIvPPressure
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    //- Destructor
    virtual ~MuIvPPressure() = default;


    // Member Functions

        virtual wordList keywords() const
        {
            return wordList({"alphaMaxG"});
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
