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
    Foam::sediment::dragModels::Ergun

Description
    Ergun (1952) drag for dense packings, in the interphase-coefficient form
    of Gidaspow:

        alphaD alphaC K = 150 alphaD^2 rho_c nu_c/(alphaC D^2)
                        + 1.75 alphaD rho_c |U_r|/D

    with D = sF d, i.e.

        K = 150 alphaD rho_c nu_c/(alphaC^2 D^2) + 1.75 rho_c |U_r|/(alphaC D)

Usage
    In constant/interfacialProperties:
    \verbatim
    dragModela      Ergun;
    \endverbatim
    The model has no keys of its own; it uses d and sF of the dispersed
    phase and rho and nu of the continuous phase (transportProperties).

SourceFiles
    Ergun.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_dragModels_Ergun_H
#define sediment_dragModels_Ergun_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class Ergun Declaration
\*---------------------------------------------------------------------------*/

class Ergun
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("Ergun");


    // Constructors

        Ergun
        (
            const dictionary& dict,
            const phase& dispersed,
            const phase& continuous
        );


    //- Destructor
    virtual ~Ergun() = default;


    // Member Functions

        virtual tmp<volScalarField> K
        (
            const volScalarField& alphaD,
            const volScalarField& magUr
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
