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
    Foam::sediment::fluidViscosityModel

Description
    Base class of the effective fluid viscosity nu^eff of Eq. 5, selected by
    the keyword FluidViscosityModel of
    constant/granularRheologyProperties.

SourceFiles
    fluidViscosityModel.C
    fluidViscosityModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_fluidViscosityModel_H
#define sediment_fluidViscosityModel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "sedimentPhase.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{

/*---------------------------------------------------------------------------*\
                     Class fluidViscosityModel Declaration
\*---------------------------------------------------------------------------*/

class fluidViscosityModel
{
protected:

    // Protected Data

        //- The fluid phase
        const phase& phaseb_;


public:

    //- Runtime type information
    TypeName("fluidViscosityModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            fluidViscosityModel,
            dictionary,
            (
                const dictionary& dict,
                const phase& phasea,
                const phase& phaseb
            ),
            (dict, phasea, phaseb)
        );


    // Constructors

        fluidViscosityModel
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    // Selectors

        //- Select by the keyword FluidViscosityModel
        static autoPtr<fluidViscosityModel> New
        (
            const dictionary& dict,
            const phase& phasea,
            const phase& phaseb
        );


    //- Destructor
    virtual ~fluidViscosityModel() = default;


    // Member Functions

        //- The keywords of constant/granularRheologyProperties that the model reads
        virtual wordList keywords() const
        {
            return wordList();
        }

        //- False when nu^eff is the constant fluid viscosity nu_b
        virtual bool active() const
        {
            return true;
        }

        //- Effective fluid kinematic viscosity nu^eff [m2/s]
        virtual tmp<volScalarField> nuEff
        (
            const volScalarField& alpha
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
