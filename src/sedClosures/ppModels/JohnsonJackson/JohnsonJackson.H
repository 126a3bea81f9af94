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
    Foam::sediment::ppModels::JohnsonJackson

Description
    Contact pressure of enduring contacts, paper Eq. 9 (Johnson and Jackson
    1987 form):

        p_c = Fr (alpha - alpha_rlp)^eta0 / (alpha_rcp - alpha)^eta1
                                                  for alpha >= alpha_rlp
            = 0                                   for alpha <  alpha_rlp

    with the paper's values eta0 = 3, eta1 = 5, Fr = E = 0.1 Pa,
    alpha_rlp = 0.56, alpha_rcp = 0.625.  The distance to close packing
    alpha_rcp - alpha is floored at alphaGapMin = 1e-4, so that the
    pressure stays finite (but very large) at alpha_rcp.

Usage
    In constant/ppProperties:
    \verbatim
    ppModel             JohnsonJackson;
    alphaMax            0.625;
    alphaMinFriction    0.56;
    Fr                  0.1;
    eta0                3;
    eta1                5;
    packingLimiter      on;
    \endverbatim

    \table
        Property         | Description                         | Required | Default
        alphaMax         | alpha_rcp, in (0, 1)                | yes      |
        alphaMinFriction | alpha_rlp, in (0, alphaMax)         | yes      |
        Fr               | Elastic modulus E [Pa], >= 0        | yes      |
        eta0             | Exponent of alpha - alpha_rlp, > 0  | no       | 3
        eta1             | Exponent of alpha_rcp - alpha, >= 0 | no       | 5
        packingLimiter   | see ppModel                         | no       | on
    \endtable

SourceFiles
    JohnsonJackson.C

\*---------------------------------------------------------------------------*/

#ifndef sediment_ppModels_JohnsonJackson_H
#define sediment_ppModels_JohnsonJackson_H

#include "ppModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sediment
{
namespace ppModels
{

/*---------------------------------------------------------------------------*\
                        Class JohnsonJackson Declaration
\*---------------------------------------------------------------------------*/

class JohnsonJackson
:
    public ppModel
{
    // Private Data

        //- Random loose packing alpha_rlp
        scalar alphaMinFriction_;

        //- Elastic modulus E
        dimensionedScalar Fr_;

        scalar eta0_;

        scalar eta1_;


    // Private Member Functions

        //- max(alpha - alpha_rlp, 0)
        tmp<volScalarField> excess(const volScalarField& alpha) const;

        //- max(alpha_rcp - alpha, alphaGapMin)
        tmp<volScalarField> gap(const volScalarField& alpha) const;


public:

    //- Runtime type information
    TypeName("JohnsonJackson");

    //- Floor of alpha_rcp - alpha
    static const scalar alphaGapMin;


    // Constructors

        explicit JohnsonJackson(const dictionary& dict);


    //- Destructor
    virtual ~JohnsonJackson() = default;


    // Member Functions

        virtual wordList keywords() const
        {
            wordList keys(ppModel::keywords());
            keys.append(wordList({"alphaMinFriction", "Fr", "eta0", "eta1"}));
            return keys;
        }

        virtual tmp<volScalarField> pff(const volScalarField& alpha) const;

        virtual tmp<volScalarField> pffPrime(const volScalarField& alpha) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace ppModels
} // End namespace sediment
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
