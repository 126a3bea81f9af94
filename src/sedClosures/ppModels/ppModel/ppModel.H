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
    Foam::sediment::ppModel

Description
    Base class of the contact (enduring-contact) particle pressure p_c^s of
    Eq. 8, read from constant/ppProperties.  Besides the pressure it returns
    its derivative dp_c/dalpha, which the solver uses for the implicit
    treatment of the particle-pressure flux in the alpha equation.

    The dictionary is strict (New checks it): a keyword that neither the
    model selected (keywords()) nor acceptedKeywords::ppProperties know is
    a FatalIOError with the nearest valid one.

    The keys common to every model are the packing limit alphaMax
    (alpha_rcp), which bounds the volume fraction in the solver, and the
    switch packingLimiter.

Usage
    \verbatim
    ppModel             JohnsonJackson;
    alphaMax            0.625;
    packingLimiter      on;
    \endverbatim

    \table
        Property       | Description                               | Required | Default
        ppModel        | none or JohnsonJackson                    | yes      |
        alphaMax       | Random close packing alpha_rcp, in (0, 1) | yes      |
        packingLimiter | Clip alpha to alphaMax*(1 - 1e-6) after the alpha equation | no | on
    \endtable

SourceFiles
    ppModel.C
    ppModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_ppModel_H
#define sediment_ppModel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{

/*---------------------------------------------------------------------------*\
                           Class ppModel Declaration
\*---------------------------------------------------------------------------*/

class ppModel
{
protected:

    // Protected Data

        //- Random close packing alpha_rcp
        scalar alphaMax_;

        //- Clip alpha below alphaMax after the alpha equation
        bool packingLimiter_;


public:

    //- Runtime type information
    TypeName("ppModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            ppModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        explicit ppModel(const dictionary& dict);


    // Selectors

        static autoPtr<ppModel> New(const dictionary& dict);


    //- Destructor
    virtual ~ppModel() = default;


    // Member Functions

        //- The keywords of constant/ppProperties that the model reads
        virtual wordList keywords() const
        {
            return wordList({"alphaMax", "packingLimiter"});
        }

        //- False when the contact pressure is switched off
        virtual bool active() const
        {
            return true;
        }

        //- Random close packing alpha_rcp
        scalar alphaMax() const
        {
            return alphaMax_;
        }

        bool packingLimiter() const
        {
            return packingLimiter_;
        }

        //- Contact pressure p_c^s [Pa]
        virtual tmp<volScalarField> pff(const volScalarField& alpha) const = 0;

        //- Its derivative dp_c^s/dalpha [Pa]
        virtual tmp<volScalarField> pffPrime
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
