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
    Foam::sediment::dragModels::GidaspowSchillerNaumann

Description
    Dilute drag of Gidaspow (Wen and Yu form) with the Schiller-Naumann
    drag coefficient of a single sphere, hindered by the continuous fraction
    to the power -hExp:

        K  = 0.75 Cd rho_c |U_r| alphaC^(-hExp)/D
        Cd = 24/Re (1 + 0.15 Re^0.687)   Re < 1000
           = 0.44                         Re >= 1000
        Re = alphaC |U_r| D/nu_c,   D = sF d

    Cd|U_r| is evaluated as 24 nu_c/(alphaC D)(1 + 0.15 Re^0.687), which
    stays finite as |U_r| -> 0.  In the Stokes limit the force on one
    isolated grain is 3 pi rho_c nu_c D |U_r|.

Usage
    In constant/interfacialProperties:
    \verbatim
    dragModela      GidaspowSchillerNaumann;
    \endverbatim
    The model has no keys of its own; it uses d, sF and hExp of the
    dispersed phase and rho and nu of the continuous phase.

SourceFiles
    GidaspowSchillerNaumann.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_dragModels_GidaspowSchillerNaumann_H
#define sediment_dragModels_GidaspowSchillerNaumann_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                   Class GidaspowSchillerNaumann Declaration
\*---------------------------------------------------------------------------*/

class GidaspowSchillerNaumann
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("GidaspowSchillerNaumann");


    // Constructors

        GidaspowSchillerNaumann
        (
            const dictionary& dict,
            const phase& dispersed,
            const phase& continuous
        );


    //- Destructor
    virtual ~GidaspowSchillerNaumann() = default;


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
