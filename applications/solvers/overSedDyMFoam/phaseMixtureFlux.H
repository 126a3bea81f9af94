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
    Foam::phaseMixtureFlux

Description
    The mixture flux of Eq. 30 (relative to the mesh motion),

        phi = alphaf phi_a + (1 - alphaf) phi_b,

    from the two phase fluxes it refers to: one expression for the pressure
    equation, the mesh motion, the flux correction after it and the
    start-up, so that the flux rebuilt from the written fields at a restart
    is the flux of the run that wrote them to the last digit.  No
    dictionary.

SourceFiles
    (header only, part of overSedDyMFoam)

\*---------------------------------------------------------------------------*/

#ifndef phaseMixtureFlux_H
#define phaseMixtureFlux_H

#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class phaseMixtureFlux
{
    // Private Data

        //- Sediment flux
        const surfaceScalarField& phia_;

        //- Fluid flux
        const surfaceScalarField& phib_;


public:

    // Constructors

        phaseMixtureFlux
        (
            const surfaceScalarField& phia,
            const surfaceScalarField& phib
        )
        :
            phia_(phia),
            phib_(phib)
        {}


    // Member Operators

        //- alphaf phi_a + (1 - alphaf) phi_b with the face fraction alphaf
        tmp<surfaceScalarField> operator()
        (
            const surfaceScalarField& alphaf
        ) const
        {
            return tmp<surfaceScalarField>
            (
                alphaf*phia_ + (scalar(1) - alphaf)*phib_
            );
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
