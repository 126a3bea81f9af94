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
    Foam::sediment::dragModel

Description
    Base class of the interphase drag laws (paper Eqs. 3-4).

    A drag model describes a dispersed phase (volume fraction alphaD, grain
    diameter d, shape factor sF, hindrance exponent hExp) in a continuous
    phase (density rho_c, viscosity nu_c) and returns the coefficient K of

        f_drag = alphaD*alphaC*K*(U_c - U_d)        [N/m3]

    the force per unit mixture volume on the dispersed phase.  K is finite
    in both limits alphaD -> 0 and alphaD -> alphaMax.  The permeability of
    Eqs. 3-4, f = (1 - alpha) rho^f nu^f/K_perm (u^f - u^s), follows as
    K_perm = rho_c nu_c/(alphaD K).

    The continuous fraction is floored at residualAlpha = 1e-6 so that a
    model also stays finite where the dispersed phase fills a cell.

SourceFiles
    dragModel.C
    dragModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_dragModel_H
#define sediment_dragModel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "sedimentPhase.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{

/*---------------------------------------------------------------------------*\
                          Class dragModel Declaration
\*---------------------------------------------------------------------------*/

class dragModel
{
protected:

    // Protected Data

        //- Dispersed phase
        const phase& dispersed_;

        //- Continuous phase
        const phase& continuous_;


    // Protected Member Functions

        //- Continuous-phase fraction 1 - alphaD, floored at residualAlpha
        static tmp<volScalarField> alphaContinuous
        (
            const volScalarField& alphaD
        );

        //- Drag diameter sF*d of the dispersed phase
        dimensionedScalar dragDiameter() const;


public:

    //- Runtime type information
    TypeName("dragModel");

    //- Floor of the continuous-phase fraction
    static const scalar residualAlpha;


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            dragModel,
            dictionary,
            (
                const dictionary& dict,
                const phase& dispersed,
                const phase& continuous
            ),
            (dict, dispersed, continuous)
        );


    // Constructors

        dragModel
        (
            const dictionary& dict,
            const phase& dispersed,
            const phase& continuous
        );


    // Selectors

        //- Select the model named by keyword modelKey of dict
        static autoPtr<dragModel> New
        (
            const dictionary& dict,
            const word& modelKey,
            const phase& dispersed,
            const phase& continuous
        );


    //- Destructor
    virtual ~dragModel() = default;


    // Member Functions

        //- Drag coefficient K [kg/m3/s] for dispersed fraction alphaD and
        //- relative speed magUr = |U_d - U_c|
        virtual tmp<volScalarField> K
        (
            const volScalarField& alphaD,
            const volScalarField& magUr
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
