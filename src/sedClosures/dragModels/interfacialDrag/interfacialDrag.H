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
    Foam::sediment::interfacialDrag

Description
    The drag between the sediment (a) and the fluid (b), read from
    constant/interfacialProperties.  An unknown keyword is a FatalIOError
    with the nearest valid one; the drag model of a phase that dragPhase
    does not use is listed in the log as ignored.

    dragModela describes grains of phase a dispersed in b, dragModelb
    droplets of b dispersed in a; dragPhase chooses which one is used:

        a       : K = K_a(alpha)
        b       : K = K_b(1 - alpha)
        blended : K = (1 - alpha) K_a(alpha) + alpha K_b(1 - alpha)

    In all cases the force per unit volume on the sediment is
    alpha (1 - alpha) K (U_b - U_a).

Usage
    \verbatim
    dragModela      GidaspowSchillerNaumann;
    dragModelb      GidaspowSchillerNaumann;
    dragPhase       a;
    \endverbatim

    \table
        Property   | Description                            | Required | Default
        dragModela | Drag law of grains a in fluid b        | yes      |
        dragModelb | Drag law of b dispersed in a           | when dragPhase is b or blended |
        dragPhase  | Dispersed phase: a, b or blended       | no       | a
    \endtable

SourceFiles
    interfacialDrag.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_interfacialDrag_H
#define sediment_interfacialDrag_H

#include "dragModel.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{

/*---------------------------------------------------------------------------*\
                       Class interfacialDrag Declaration
\*---------------------------------------------------------------------------*/

class interfacialDrag
{
public:

    //- Which phase is dispersed
    enum class dispersedPhase { a, b, blended };

    static const Enum<dispersedPhase> dispersedPhaseNames;


private:

    // Private Data

        dispersedPhase dragPhase_;

        //- Grains a dispersed in b (unless dragPhase is b)
        autoPtr<dragModel> dragModela_;

        //- b dispersed in a (unless dragPhase is a)
        autoPtr<dragModel> dragModelb_;


public:

    // Constructors

        interfacialDrag
        (
            const dictionary& interfacialProperties,
            const phase& phasea,
            const phase& phaseb
        );


    // Member Functions

        //- Coefficient K [kg/m3/s] of f_a = alpha beta K (U_b - U_a)
        tmp<volScalarField> K
        (
            const volScalarField& alpha,
            const volScalarField& magUr
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
