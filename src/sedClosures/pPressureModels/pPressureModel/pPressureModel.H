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
    Foam::sediment::pPressureModel

Description
    Base class of the stationary shear-induced particle pressure p_inf^s of
    Eqs. 10-11, selected by the keyword PPressureModel of
    constant/granularRheologyProperties.  The shear-induced pressure p_s^s
    (field pa) either equals p_inf^s or relaxes towards it by Eq. 12; see
    granularRheology.

SourceFiles
    pPressureModel.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_pPressureModel_H
#define sediment_pPressureModel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "sedimentPhase.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{

/*---------------------------------------------------------------------------*\
                       Class pPressureModel Declaration
\*---------------------------------------------------------------------------*/

class pPressureModel
{
protected:

    // Protected Data

        const phase& phasea_;

        const phase& phaseb_;


public:

    //- Runtime type information
    TypeName("pPressureModel");

    //- Floor of alphaMaxG - alpha
    static const scalar alphaGapMin;


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            pPressureModel,
            dictionary,
            (
                const dictionary& dict,
                const phase& phasea,
                const phase& phaseb
            ),
            (dict, phasea, phaseb)
        );


    // Constructors

        pPressureModel
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    // Selectors

        //- Select by the keyword PPressureModel
        static autoPtr<pPressureModel> New
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    //- Destructor
    virtual ~pPressureModel() = default;


    // Member Functions

        //- The keywords of constant/granularRheologyProperties that the model reads
        virtual wordList keywords() const
        {
            return wordList();
        }

        //- False when there is no shear-induced pressure
        virtual bool active() const
        {
            return true;
        }

        //- Stationary shear-induced pressure p_inf^s [Pa]
        virtual tmp<volScalarField> pInf
        (
            const volScalarField& alpha,
            const volScalarField& magS
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
